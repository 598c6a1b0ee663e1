#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <orchestrator/jobs_file.h>

namespace gf::orchestrator {
namespace {

using ::testing::HasSubstr;

Submission Defaults() {
  Submission d;
  d.settings.time_limit_s = 300.0;
  d.settings.push_time_limit_s = 10.0;
  return d;
}

TEST(JobsFileTest, JobsTakeTheirFieldsOrTheDefaultsAndScenesResolveAgainstTheFile) {
  auto jobs = ParseJobsFile(
      R"([{"scene": "builtin:paper-s1"},
          {"scene": "s2.json", "planner": "kpiece", "time_limit_s": 60, "seed": 7}])",
      "jobs.json", "/lab/jobs", Defaults());
  ASSERT_TRUE(jobs.ok()) << jobs.message();
  ASSERT_EQ(jobs->size(), 2u);
  EXPECT_EQ((*jobs)[0].scene, "builtin:paper-s1");
  EXPECT_EQ((*jobs)[0].settings.time_limit_s, 300.0);
  EXPECT_EQ((*jobs)[1].scene, "/lab/jobs/s2.json");
  EXPECT_EQ((*jobs)[1].settings.planner, core::PlannerKind::kKpiece);
  EXPECT_EQ((*jobs)[1].settings.time_limit_s, 60.0);
  EXPECT_EQ((*jobs)[1].seed, 7u);
}

TEST(JobsFileTest, BadJobsAreRefusedWithWhereAndWhy) {
  auto error = [](const std::string& text) {
    auto r = ParseJobsFile(text, "jobs.json", "/lab", Defaults());
    return r.ok() ? std::string("accepted") : r.message();
  };
  EXPECT_THAT(error("{}"), HasSubstr("expected a JSON list of jobs"));
  EXPECT_THAT(error("[1]"), HasSubstr("jobs.json: [0]: expected an object with \"scene\""));
  EXPECT_THAT(error(R"([{"scene": "a"}, {"scene": "b", "planner": "magic"}])"),
              HasSubstr("jobs.json: [1]: planner: \"magic\" is not one of"));
  EXPECT_THAT(error(R"([{"scene": "a", "time_limit_s": "long"}])"), HasSubstr("[0]"));
  EXPECT_THAT(error(R"([{"scene": "a", "time_limit_s": -5}])"),
              HasSubstr("time_limit_s must be a positive number"));
  EXPECT_THAT(error(R"([{"scene": "a", "push_time_limit_s": 0}])"),
              HasSubstr("push_time_limit_s must be a positive number"));
  EXPECT_NE(error(R"([{"scene": "a", "push_time_limit_s": 1e999}])"), "accepted");
  EXPECT_THAT(error(R"([{"scene": "a", "seed": -1}])"),
              HasSubstr("[0]: seed must be a whole number"));
}

}  // namespace
}  // namespace gf::orchestrator
