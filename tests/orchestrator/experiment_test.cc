#include <filesystem>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <orchestrator/experiment.h>
#include <orchestrator/ledger.h>

namespace gf::orchestrator {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExperiments =
    std::filesystem::path(GUIDEFLEET_SOURCE_DIR) / "experiments";

TEST(ExperimentTest, EveryShippedExperimentLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExperiments)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    auto x = LoadExperiment(entry.path());
    ASSERT_TRUE(x.ok()) << entry.path() << ": " << x.message();
    EXPECT_FALSE(x->conditions.empty()) << entry.path();
  }
  EXPECT_GE(files, 8);  // quick, paper-parallel, paper-planners, zero-idle(-targets), ...
  const auto quick = LoadExperiment(kExperiments / "quick.toml");
  ASSERT_EQ(quick->conditions.size(), 2u);
  EXPECT_EQ(quick->conditions[1].robots, 2);
  EXPECT_EQ(quick->conditions[1].scenes.size(), 2u);                 // relative to the file
  EXPECT_EQ(quick->conditions[1].planner, core::PlannerKind::kRrt);  // inherited
}

TEST(ExperimentTest, OverlapOptionsAreReadPerConditionAndInherited) {
  const auto x = LoadExperiment(kExperiments / "zero-idle.toml");
  ASSERT_TRUE(x.ok()) << x.message();
  std::map<std::string, const Condition*> by_name;
  for (const Condition& c : x->conditions) by_name[c.name] = &c;
  ASSERT_TRUE(by_name.count("baseline-4") && by_name.count("everything-8"));
  const Condition& baseline = *by_name["baseline-4"];
  EXPECT_FALSE(baseline.lookahead || baseline.speculate || baseline.suggest);
  const Condition& all = *by_name["everything-8"];
  EXPECT_TRUE(all.lookahead && all.speculate && all.suggest);
  EXPECT_EQ(all.robots, 8);
  EXPECT_EQ(all.budget_clock, core::BudgetClock::kCpu);  // inherited

  const auto inherited = ParseExperiment(
      "name = \"x\"\nspeculate = true\n[[condition]]\nname = \"a\"\nscenes = "
      "\"builtin:paper-s1\"\n[[condition]]\nname = \"b\"\nscenes = \"builtin:paper-s1\"\n"
      "speculate = false\nlookahead = true\nreach_first_s = 5\n",
      "x.toml", "/tmp");
  ASSERT_TRUE(inherited.ok()) << inherited.message();
  EXPECT_TRUE(inherited->conditions[0].speculate);
  EXPECT_FALSE(inherited->conditions[1].speculate);
  EXPECT_TRUE(inherited->conditions[1].lookahead);
  EXPECT_EQ(inherited->conditions[0].reach_first_s, 0.0);
  EXPECT_EQ(inherited->conditions[1].reach_first_s, 5.0);
  const auto negative = ParseExperiment(
      "name = \"x\"\n[[condition]]\nname = \"a\"\nscenes = \"builtin:paper-s1\"\n"
      "reach_first_s = -1\n",
      "negative.toml", "/tmp");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.message().find("condition[0].reach_first_s: must be 0 (off) or a positive"),
            std::string::npos)
      << negative.message();
  const auto bad = ParseExperiment(
      "name = \"x\"\n[[condition]]\nname = \"a\"\nscenes = \"builtin:paper-s1\"\n"
      "lookahead = \"yes\"\n",
      "bad.toml", "/tmp");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("condition[0].lookahead"), std::string::npos) << bad.message();
}

// `robot_cores`: a scale model of robots with that many cores each (scale_model.h); off unless
// given, refused when not a positive number of cores or beside ros2 robots.
TEST(ExperimentTest, RobotCoresAskForAScaleModelOfSimulatedRobots) {
  const std::string conditions = "[[condition]]\nname = \"a\"\nscenes = \"builtin:paper-s1\"\n";
  const auto off = ParseExperiment("name = \"x\"\n" + conditions, "x.toml", "/tmp");
  ASSERT_TRUE(off.ok()) << off.message();
  EXPECT_EQ(off->robot_cores, 0.0);
  const auto one =
      ParseExperiment("name = \"x\"\nrobot_cores = 1\n" + conditions, "x.toml", "/tmp");
  ASSERT_TRUE(one.ok()) << one.message();
  EXPECT_EQ(one->robot_cores, 1.0);
  for (const char* bad : {"0", "-1", "65", "\"one\""}) {
    const auto refused = ParseExperiment(
        "name = \"x\"\nrobot_cores = " + std::string(bad) + "\n" + conditions, "x.toml", "/tmp");
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_THAT(refused.message(), HasSubstr("robot_cores")) << bad;
  }
  const auto ros2 =
      ParseExperiment("name = \"x\"\nrobot_cores = 1\n" + conditions +
                          "[[robot]]\nid = \"r1\"\nbackend = \"ros2\"\nnamespace = \"h1\"\n",
                      "x.toml", "/tmp");
  ASSERT_FALSE(ros2.ok());
  EXPECT_THAT(ros2.message(), HasSubstr("a scale model is for simulated robots")) << ros2.message();
}

TEST(ExperimentTest, ParallelScenesAreDealtIntoGroupsOfFour) {
  const auto x = LoadExperiment(kExperiments / "paper-parallel.toml");
  ASSERT_TRUE(x.ok()) << x.message();
  const auto jobs = ExpandJobs(*x);
  ASSERT_EQ(jobs.size(), 40u);  // 20 scenes individually and 20 in parallel
  int max_group = 0;
  for (const JobSpec& j : jobs) {
    if (x->conditions[j.condition].name == "parallel") max_group = std::max(max_group, j.group);
  }
  EXPECT_EQ(max_group, 4);  // five groups of four
  EXPECT_NE(jobs[0].seed, jobs[1].seed);
}

TEST(ExperimentTest, ErrorsNameTheFileLineAndKey) {
  const std::string text = R"(name = "bad"
time_limit_s = "long"
colour = 3

[operator]
kind = "robot"

[[condition]]
name = "c"
scenes = "nowhere"
robots = 0
guidance = "telepathy"
)";
  const auto x = ParseExperiment(text, "bad.toml", "/tmp");
  ASSERT_FALSE(x.ok());
  EXPECT_THAT(x.message(), HasSubstr("bad.toml:2: time_limit_s: expected a number of seconds"));
  EXPECT_THAT(x.message(), HasSubstr("bad.toml:3: colour: unknown key"));
  EXPECT_THAT(x.message(),
              HasSubstr("bad.toml:6: operator.kind: \"robot\" is not one of synthetic, human"));
  EXPECT_THAT(x.message(), HasSubstr("bad.toml:11: condition[0].robots: must be at least 1"));
  EXPECT_THAT(x.message(),
              HasSubstr("condition[0].guidance: \"telepathy\" is not one of operator"));
  EXPECT_THAT(x.message(), HasSubstr("condition[0].scenes: /tmp/nowhere does not exist"));
  const auto broken = ParseExperiment("name = \n", "broken.toml", "/tmp");
  ASSERT_FALSE(broken.ok());
  EXPECT_THAT(broken.message(), HasSubstr("broken.toml:1: invalid TOML"));
}

TEST(ExperimentTest, OperatorsPolicyAndCount) {
  const std::string base = R"(name = "ops"
[[condition]]
name = "c"
scenes = "builtin:paper-s1"
guidance = "operator"
[operator]
)";
  const auto good =
      ParseExperiment(base + "policy = \"robot-rr\"\ncount = 3\n", "ops.toml", "/tmp");
  ASSERT_TRUE(good.ok()) << good.message();
  EXPECT_EQ(good->policy, "robot-rr");
  EXPECT_EQ(good->operator_count, 3);
  const auto bad = ParseExperiment(base + "policy = \"lifo\"\ncount = 0\n", "ops.toml", "/tmp");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(), HasSubstr("operator.policy: \"lifo\" is not one of fifo, least-slack, "
                                       "shortest-service, robot-rr"));
  EXPECT_THAT(bad.message(), HasSubstr("operator.count: must be 1 to 256 synthetic operators"));
}

TEST(ExperimentTest, PhysicsIsInheritedOverriddenAndChecked) {
  const std::string text = R"(name = "physics"
physics = "authors"
[[condition]]
name = "inherits"
scenes = "builtin:paper-s1"
[[condition]]
name = "fast"
scenes = "builtin:paper-s1"
physics = "fast"
)";
  const auto x = ParseExperiment(text, "p.toml", "/tmp");
  ASSERT_TRUE(x.ok()) << x.message();
  EXPECT_EQ(x->conditions[0].physics, core::PhysicsKind::kAuthors);
  EXPECT_EQ(x->conditions[1].physics, core::PhysicsKind::kFast);
  const auto bad = ParseExperiment(
      "name = \"b\"\nphysics = \"cartoon\"\n[[condition]]\nname = "
      "\"c\"\nscenes = \"builtin:paper-s1\"\n",
      "b.toml", "/tmp");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(),
              HasSubstr("b.toml:2: physics: \"cartoon\" is not one of fast, authors"));
}

TEST(ExperimentTest, TheBuiltInDefaultIsFourRobotsOnFourPaperScenes) {
  const Experiment x = DefaultExperiment();
  ASSERT_EQ(x.conditions.size(), 1u);
  EXPECT_EQ(x.conditions[0].robots, 4);
  EXPECT_EQ(x.conditions[0].scenes.size(), 4u);
  EXPECT_EQ(x.conditions[0].guidance, core::JobGuidance::kOperator);
  EXPECT_EQ(x.operator_kind, core::OperatorKind::kSynthetic);
}

}  // namespace
}  // namespace gf::orchestrator
