// The typed stores over a real SQLite file: what SqliteFleetLog writes, what JobStore keeps and
// refuses, and what RunReader reads back, field by field.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <analytics/database.h>
#include <analytics/job_store.h>
#include <analytics/recorder.h>
#include <analytics/run_reader.h>
#include <analytics/sqlite_fleet_log.h>

#include "../support/scratch_dir.h"

namespace gf::analytics {
namespace {

namespace fs = std::filesystem;

class StoresTest : public ::testing::Test {
 protected:
  fs::path db() const { return dir_ / "fleet.db"; }

  // An experiment with one condition and one job "j1", in the JobStore.
  int64_t OneJob(JobStore& store) {
    auto e = store.AddExperiment({"exp", "x.toml", "text", 7, 1000});
    EXPECT_TRUE(e.ok()) << e.message();
    auto c = store.AddCondition(
        {*e, "cond", 2, "operator", "kpiece", 300.0, 10.0, "cpu", "synthetic", "fifo"});
    EXPECT_TRUE(c.ok()) << c.message();
    EXPECT_TRUE(store.AddJob({"j1", *e, *c, 0, 0, "paper-s1", "{}", 3}).ok());
    return *e;
  }

  gf::testing::ScratchDir dir_{"gf_stores"};
};

TEST_F(StoresTest, TheFleetLogWritesARequestsWholeLifecycle) {
  {
    auto recorder = Recorder::Open(db());
    ASSERT_TRUE(recorder.ok()) << recorder.message();
    SqliteFleetLog log(**recorder);
    log.RequestCreated({"q1", "j1", "r1", 12.5, 2, 100});
    log.RequestCreated({"q1", "j1", "r1", 99.0, 9, 999});  // a repeat keeps the first
    log.RequestShown("q1", 110);
    log.RequestDrawn("q1", 120);  // shown stays 110
    log.RequestClaimed("q1", "alice", 130);
    log.RequestAnswered("q1", R"({"reach":true})", 140);
    log.RequestDelivered("q1", 150);
    log.Action({"j1", "r1", "q1", R"({"outcome":"pushed"})", "pushed", 1.5, 160});
    log.RobotStateEntered({"r1", "j1", "planning", "reach", 100});
    log.RobotStateEntered({"r1", "j1", "executing", "execute", 200});
    log.WorkerLeft("r1", 300);
    (*recorder)->Flush();
    EXPECT_EQ((*recorder)->failures(), 0u);
  }
  auto read = Database::Open(db());
  ASSERT_TRUE(read.ok());
  auto rows = (*read)->Query(
      "SELECT time_left_s, actions_so_far, created_ns, shown_ns, drawn_ns, claimed_ns, "
      "operator_id, answered_ns, answer_json, delivered_ns, resolved_ns, outcome "
      "FROM guidance_requests WHERE request_id = 'q1'");
  ASSERT_TRUE(rows.ok() && rows->size() == 1);
  const Row& r = (*rows)[0];
  EXPECT_DOUBLE_EQ(AsDouble(r[0]), 12.5);
  EXPECT_EQ(AsInt(r[1]), 2);
  EXPECT_EQ(AsInt(r[2]), 100);
  EXPECT_EQ(AsInt(r[3]), 110);
  EXPECT_EQ(AsInt(r[4]), 120);
  EXPECT_EQ(AsInt(r[5]), 130);
  EXPECT_EQ(AsText(r[6]), "alice");
  EXPECT_EQ(AsInt(r[7]), 140);
  EXPECT_EQ(AsText(r[8]), R"({"reach":true})");
  EXPECT_EQ(AsInt(r[9]), 150);
  EXPECT_EQ(AsInt(r[10]), 160);
  EXPECT_EQ(AsText(r[11]), "pushed");
  auto states = (*read)->Query("SELECT state, start_ns, end_ns FROM robot_states ORDER BY id");
  ASSERT_TRUE(states.ok() && states->size() == 2);
  EXPECT_EQ(AsInt((*states)[0][2]), 200);  // the next state ends the previous
  EXPECT_EQ(AsInt((*states)[1][2]), 300);  // leaving ends the last
}

TEST_F(StoresTest, AResultIsSavedWithItsStatusAndReadBackAsARun) {
  auto store = JobStore::Open(db());
  ASSERT_TRUE(store.ok()) << store.message();
  const int64_t experiment = OneJob(**store);
  ASSERT_TRUE((*store)->MarkJobRunning("j1", "r1", 1, 2000).ok());
  JobResultRecord result;
  result.job_id = "j1";
  result.attempt = 1;
  result.robot_id = "r1";
  result.success = true;
  result.guidance_time_s = 4.0;
  result.planning_time_s = 20.0;
  result.result_json = "{}";
  result.recorded_ns = 3000;
  ASSERT_TRUE((*store)->SaveResult(result, {{"reach", "kpiece", 2.0, "exact"}}).ok());
  auto states = (*store)->JobStates(experiment);
  ASSERT_TRUE(states.ok() && states->size() == 1);
  EXPECT_EQ((*states)[0].status, "done");
  EXPECT_EQ((*states)[0].attempts, 1);
  auto results = (*store)->ConditionResults(experiment);
  ASSERT_TRUE(results.ok() && results->size() == 1);
  EXPECT_EQ((*results)[0].condition, "cond");
  EXPECT_DOUBLE_EQ((*results)[0].guidance_time_s, 4.0);
  // The same attempt saved again replaces its record: one run, the new figures.
  result.guidance_time_s = 5.0;
  ASSERT_TRUE((*store)->SaveResult(result, {}).ok());
  results = (*store)->ConditionResults(experiment);
  ASSERT_TRUE(results.ok() && results->size() == 1);
  EXPECT_DOUBLE_EQ((*results)[0].guidance_time_s, 5.0);
  auto run = RunReader(**Database::Open(db())).Runs({"exp", ""});
  ASSERT_TRUE(run.ok());
  ASSERT_EQ(run->size(), 1u);
  EXPECT_EQ((*run)[0].planner, "kpiece");
  EXPECT_EQ((*run)[0].backend, "sim");
}

TEST_F(StoresTest, ASubmissionBecomesAJobOnce) {
  auto store = JobStore::Open(db());
  ASSERT_TRUE(store.ok());
  const int64_t experiment = OneJob(**store);
  SubmissionRecord s;
  s.submitted_ns = 5;
  s.scene_name = "paper-s2";
  s.scene_json = "{}";
  s.guidance = "none";
  s.planner = "rrt";
  s.time_limit_s = 60.0;
  s.push_time_limit_s = 10.0;
  s.budget_clock = "wall";
  s.seed = 11;
  ASSERT_TRUE((*store)->Submit(s).ok());
  EXPECT_TRUE((*store)->QueuedSubmissions(0)->empty());
  auto queued = (*store)->QueuedSubmissions(10);
  ASSERT_TRUE(queued.ok() && queued->size() == 1);
  EXPECT_EQ((*queued)[0].scene_name, "paper-s2");
  EXPECT_EQ((*queued)[0].seed, 11u);
  ASSERT_TRUE(
      (*store)
          ->TakeSubmission((*queued)[0].id, {"j2", experiment, 1, 0, 0, "paper-s2", "{}", 11})
          .ok());
  EXPECT_TRUE((*store)->QueuedSubmissions(10)->empty());
  // Taken again under a job id already used: refused, and the submission stays taken.
  EXPECT_FALSE(
      (*store)->TakeSubmission((*queued)[0].id, {"j2", experiment, 1, 0, 0, "x", "{}", 1}).ok());
  EXPECT_EQ((*store)->JobStates(experiment)->size(), 2u);
}

TEST_F(StoresTest, QueuedSubmissionsComeOldestFirstAtMostAsManyAsAskedThroughTheirIndex) {
  auto store = JobStore::Open(db());
  ASSERT_TRUE(store.ok());
  const int64_t experiment = OneJob(**store);
  SubmissionRecord s;
  s.scene_json = "{}";
  s.guidance = "none";
  s.planner = "rrt";
  s.budget_clock = "wall";
  for (int i = 0; i < 5; ++i) {
    s.scene_name = "s" + std::to_string(i);
    ASSERT_TRUE((*store)->Submit(s).ok());
  }
  auto first = (*store)->QueuedSubmissions(2);
  ASSERT_TRUE(first.ok()) << first.message();
  ASSERT_EQ(first->size(), 2u);
  EXPECT_EQ((*first)[0].scene_name, "s0");
  EXPECT_EQ((*first)[1].scene_name, "s1");
  ASSERT_TRUE(
      (*store)->TakeSubmission((*first)[0].id, {"j-s0", experiment, 1, 0, 0, "s0", "{}", 0}).ok());
  auto next = (*store)->QueuedSubmissions(3);
  ASSERT_TRUE(next.ok());
  ASSERT_EQ(next->size(), 3u);
  EXPECT_EQ((*next)[0].scene_name, "s1");
  EXPECT_EQ((*next)[2].scene_name, "s3");
  // The read visits the queued submissions only, not every one ever made with its scene.
  auto plan = (*Database::Open(db()))
                  ->Query(
                      "EXPLAIN QUERY PLAN SELECT id FROM submissions WHERE status = 'queued' "
                      "ORDER BY id LIMIT 3");
  ASSERT_TRUE(plan.ok()) << plan.message();
  ASSERT_FALSE(plan->empty());
  EXPECT_THAT(AsText(plan->back().back()), ::testing::HasSubstr("submissions_queued"));
}

}  // namespace
}  // namespace gf::analytics
