#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include <orchestrator/fleet.h>

#include "../support/dds_domain.h"

namespace gf::orchestrator {
namespace {

namespace fs = std::filesystem;

TEST(FleetTest, RequestsFromUnknownRobotsAreIgnored) {
  const fs::path db = fs::temp_directory_path() / ("gf_fleet_" + std::to_string(getpid()) + ".db");
  {
    auto recorder = analytics::Recorder::Open(db);
    ASSERT_TRUE(recorder.ok());
    const idl::DdsOptions dds{gf::testing::ExclusiveDomain(), ""};
    auto fleet = Fleet::Create(dds, **recorder);
    ASSERT_TRUE(fleet.ok()) << fleet.message();
    auto ghost = idl::Bus::Create(dds, "ghost");
    ASSERT_TRUE(ghost.ok());
    ASSERT_TRUE((*ghost)->Start().ok());
    ASSERT_TRUE((*ghost)->WaitForReaders(idl::Topic::kGuidanceRequest, 1, 10.0));
    idl::GuidanceRequest r;
    r.request_id = "ghost/1";
    r.job_id = "none";
    ASSERT_TRUE((*ghost)->Publish(r).ok());
    // A robot that never announced itself: nothing reaches the operators.
    EXPECT_FALSE((*fleet)->NextRequest("op", 1.0).has_value());
    EXPECT_TRUE((*fleet)->Workers().empty());
    EXPECT_FALSE((*fleet)->Claim("ghost/1", "op").ok());
  }
  fs::remove(db);
  fs::remove(db.string() + "-wal");
  fs::remove(db.string() + "-shm");
}

}  // namespace
}  // namespace gf::orchestrator
