#include <filesystem>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <analytics/database.h>
#include <analytics/recorder.h>

namespace gf::analytics {
namespace {

namespace fs = std::filesystem;

class DatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gf_db_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(DatabaseTest, OpeningCreatesTheSchemaInWalModeAndReopens) {
  {
    auto db = Database::Open(dir_ / "fleet.db");
    ASSERT_TRUE(db.ok()) << db.message();
    auto mode = (*db)->Query("PRAGMA journal_mode");
    ASSERT_TRUE(mode.ok());
    EXPECT_EQ(AsText((*mode)[0][0]), "wal");
    auto version = (*db)->Query("SELECT value FROM meta WHERE key = 'schema_version'");
    EXPECT_EQ(AsText((*version)[0][0]), "6");
    ASSERT_TRUE((*db)
                    ->Execute("INSERT INTO events (at_ns, kind, detail) VALUES (?, ?, ?)",
                              {int64_t{5}, std::string("test"), nullptr})
                    .ok());
  }
  auto again = Database::Open(dir_ / "fleet.db");
  ASSERT_TRUE(again.ok());
  auto rows = (*again)->Query("SELECT at_ns, kind, detail FROM events");
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ(AsInt((*rows)[0][0]), 5);
  EXPECT_TRUE(std::holds_alternative<std::nullptr_t>((*rows)[0][2]));
  EXPECT_EQ((*again)->IntegrityCheck(), "ok");
}

TEST_F(DatabaseTest, AnotherSchemaVersionIsRefused) {
  {
    auto db = Database::Open(dir_ / "old.db");
    ASSERT_TRUE((*db)->Execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'").ok());
  }
  auto db = Database::Open(dir_ / "old.db");
  ASSERT_FALSE(db.ok());
  EXPECT_THAT(db.message(),
              ::testing::HasSubstr("schema version 99; this guidefleet reads version 6"));
  EXPECT_FALSE(Database::Open("/nonexistent/dir/x.db").ok());
}

TEST_F(DatabaseTest, AVersionOneFileIsUpgradedInPlaceStepByStepAndKeepsItsRows) {
  {
    auto db = Database::Open(dir_ / "v1.db");
    ASSERT_TRUE(db.ok()) << db.message();
    // What version 1 was: no drawn_ns, no physics.
    for (const char* sql :
         {"ALTER TABLE guidance_requests DROP COLUMN drawn_ns",
          "ALTER TABLE conditions DROP COLUMN physics",
          "ALTER TABLE submissions DROP COLUMN physics",
          "ALTER TABLE workers DROP COLUMN clock_offset_s", "DROP TABLE unanswered_claims",
          "UPDATE meta SET value = '1' WHERE key = 'schema_version'"}) {
      ASSERT_TRUE((*db)->Execute(sql).ok()) << sql;
    }
    ASSERT_TRUE((*db)
                    ->Execute("INSERT INTO guidance_requests (request_id, robot_id, created_ns) "
                              "VALUES ('q1', 'r1', 7)")
                    .ok());
    ASSERT_TRUE((*db)
                    ->Execute("INSERT INTO submissions (submitted_ns, scene_name, scene_json, "
                              "guidance, planner, time_limit_s, push_time_limit_s, budget_clock, "
                              "seed, status) VALUES (1, 's', '{}', 'none', 'rrt', 1, 1, 'wall', 1, "
                              "'queued')")
                    .ok());
  }
  auto db = Database::Open(dir_ / "v1.db");
  ASSERT_TRUE(db.ok()) << db.message();
  auto version = (*db)->Query("SELECT value FROM meta WHERE key = 'schema_version'");
  EXPECT_EQ(AsText((*version)[0][0]), "6");
  auto rows = (*db)->Query("SELECT request_id, created_ns, drawn_ns FROM guidance_requests");
  ASSERT_TRUE(rows.ok()) << rows.message();
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ(AsText((*rows)[0][0]), "q1");
  EXPECT_TRUE(std::holds_alternative<std::nullptr_t>((*rows)[0][2]));
  // A submission from before physics was recorded ran with the fast physics, the only one then.
  auto submitted = (*db)->Query("SELECT physics FROM submissions");
  ASSERT_TRUE(submitted.ok()) << submitted.message();
  ASSERT_EQ(submitted->size(), 1u);
  EXPECT_EQ(AsText((*submitted)[0][0]), "fast");
  auto workers = (*db)->Query("SELECT clock_offset_s FROM workers");
  EXPECT_TRUE(workers.ok()) << workers.message();
  auto claims = (*db)->Query("SELECT COUNT(*) FROM unanswered_claims");
  ASSERT_TRUE(claims.ok()) << claims.message();
  EXPECT_EQ(AsInt((*claims)[0][0]), 0);
}

TEST_F(DatabaseTest, RecorderBatchesFromManyThreadsAndFlushes) {
  auto recorder = Recorder::Open(dir_ / "fleet.db");
  ASSERT_TRUE(recorder.ok()) << recorder.message();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 1000; ++i) {
        (*recorder)->Execute("INSERT INTO events (at_ns, kind, robot_id) VALUES (?, 'tick', ?)",
                             {int64_t{i}, "r" + std::to_string(t)});
      }
    });
  }
  for (auto& t : threads) t.join();
  (*recorder)->Execute("INSERT INTO no_such_table VALUES (1)");
  (*recorder)->Flush();
  EXPECT_EQ((*recorder)->committed(), 4001u);
  EXPECT_EQ((*recorder)->failures(), 1u);
  // A second connection sees everything (WAL: readers never wait for the writer).
  auto reader = Database::Open(dir_ / "fleet.db");
  auto count = (*reader)->Query("SELECT COUNT(*) FROM events WHERE kind = 'tick'");
  EXPECT_EQ(AsInt((*count)[0][0]), 4000);
}

}  // namespace
}  // namespace gf::analytics
