// The guidefleet binary as a user runs it: exit codes, messages and files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "../support/scene_mutator.h"

namespace gf {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gf_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs guidefleet with `args` (already shell-quoted where needed), bounded by a timeout that
  // only catches hangs: the slowest call takes ~20 s on an idle machine, 120 s on a loaded one.
  Outcome Guidefleet(const std::string& args) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string command = "cd '" + dir_.string() + "' && timeout 400 '" + GUIDEFLEET_BINARY +
                                "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    Outcome run;
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.out = Slurp(out);
    run.err = Slurp(err);
    return run;
  }

  std::string Paper(int n) const {
    return std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/paper/paper-s" + std::to_string(n) +
           ".json";
  }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

TEST_F(CliTest, VersionAndHelpOnEveryCommand) {
  const Outcome version = Guidefleet("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_THAT(version.out, HasSubstr("guidefleet 0.1.0"));
  for (const char* command : {"", "scene", "scene check", "scene generate", "scene render", "sim",
                              "sim push", "sim fidelity", "capacity"}) {
    const Outcome help = Guidefleet(std::string(command) + " --help");
    EXPECT_EQ(help.code, 0) << command;
    EXPECT_THAT(help.out, HasSubstr("Usage:")) << command;
  }
}

TEST_F(CliTest, BadUsageExitsTwoWithAReason) {
  const Outcome none = Guidefleet("");
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.err, HasSubstr("subcommand is required"));
  const Outcome bad_level = Guidefleet("--log-level loud scene check x");
  EXPECT_EQ(bad_level.code, 2);
  EXPECT_THAT(bad_level.err, HasSubstr("--log-level"));
  const Outcome bad_count = Guidefleet("scene generate --seed 1 --objects 0");
  EXPECT_EQ(bad_count.code, 2);
  EXPECT_THAT(bad_count.err, HasSubstr("--objects"));
  const Outcome bad_scenes = Guidefleet("bench planners --scenes nowhere");
  EXPECT_EQ(bad_scenes.code, 2);
  EXPECT_THAT(bad_scenes.err,
              HasSubstr("nowhere is neither a directory nor a built-in set (paper, hard"));
  const Outcome bad_option = Guidefleet("bench planners --planners synthetic+rrt+reach-first=x");
  EXPECT_EQ(bad_option.code, 2);
  EXPECT_THAT(bad_option.err, HasSubstr("is not reach-first=SECONDS"));
}

TEST_F(CliTest, SecurityInitMakesTheParticipantsAndRefusesNamesItCannotUse) {
  const Outcome made = Guidefleet("security init ks --robots r1,r2 --ros-robots r2:arm2");
  ASSERT_EQ(made.code, 0) << made.err;
  for (const char* name : {"orchestrator", "r1", "r2", "ros-arm2", "estop"}) {
    EXPECT_THAT(made.out, HasSubstr(std::string("  ") + name + ": ")) << name;
    EXPECT_TRUE(fs::exists(dir_ / "ks" / "participants" / name / "permissions.p7s")) << name;
  }
  EXPECT_THAT(made.out, HasSubstr("made the identity and permissions authorities"));
  EXPECT_THAT(Guidefleet("security init ks --robots r3").out, HasSubstr("used the identity"));
  for (const char* bad :
       {"--robots estop", "--robots ros-x", "--robots orchestrator", "--robots '../r1'",
        "--robots 'r*'", "--robots r1 --ros-robots r9", "--robots r1 --ros-robots 'r1:/bad'"}) {
    const Outcome refused = Guidefleet(std::string("security init ks2 ") + bad);
    EXPECT_EQ(refused.code, 2) << bad;
    EXPECT_THAT(refused.err, HasSubstr("guidefleet security init: ")) << bad;
  }
  const Outcome missing = Guidefleet("worker --robot-id r9 --security ks --domain 200");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.err, HasSubstr("has no participant 'r9': add it with"));
}

TEST_F(CliTest, CapacityPlansFromTheStatedModelAndRefusesWhatItCannotUse) {
  const Outcome plan = Guidefleet("capacity --robots 1,4,8 --operators 1-2 --policy fifo");
  ASSERT_EQ(plan.code, 0) << plan.err;
  EXPECT_THAT(plan.out, HasSubstr("Capacity plan from stated model"));
  EXPECT_THAT(plan.out, HasSubstr("fan-out"));
  EXPECT_THAT(plan.out, HasSubstr("Operators needed"));
  EXPECT_THAT(plan.err, HasSubstr("simulations in"));
  // The same seed, the same plan.
  EXPECT_EQ(Guidefleet("capacity --robots 1,4,8 --operators 1-2 --policy fifo").out, plan.out);

  const Outcome html = Guidefleet(
      "capacity --robots 1,2,4 --operators 1 --policy robot-rr --format html --out cap.html");
  ASSERT_EQ(html.code, 0) << html.err;
  const std::string page = Slurp(dir_ / "cap.html");
  EXPECT_THAT(page, HasSubstr("<svg"));
  EXPECT_THAT(page, HasSubstr("policy robot-rr"));
  const Outcome csv = Guidefleet("capacity --robots 2 --operators 1 --policy fifo --format csv");
  EXPECT_THAT(csv.out, HasSubstr("robots,operators,policy,"));
  EXPECT_THAT(csv.out, HasSubstr("\n2,1,fifo,"));

  for (const char* bad : {"--robots 0", "--robots 4-2", "--robots x", "--operators 1,,2",
                          "--policy fastest", "--validate"}) {
    const Outcome refused = Guidefleet(std::string("capacity ") + bad);
    EXPECT_EQ(refused.code, 2) << bad;
    EXPECT_THAT(refused.err, HasSubstr("guidefleet capacity")) << bad;
  }
  const Outcome missing = Guidefleet("capacity missing.db");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.err, HasSubstr("missing.db: no such database file"));
  Write("not-a.db", "this is not SQLite");
  const Outcome garbage = Guidefleet("capacity not-a.db");
  EXPECT_EQ(garbage.code, 1);
}

TEST_F(CliTest, SceneCheckAcceptsThePaperScenes) {
  std::string files;
  for (int i = 1; i <= 10; ++i) files += " '" + Paper(i) + "'";
  const Outcome run = Guidefleet("scene check" + files);
  EXPECT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("paper-s7.json: ok (10 objects)"));
  EXPECT_THAT(run.out, HasSubstr("10 of 10 files valid"));
}

TEST_F(CliTest, SceneCheckPrintsEveryProblemWithFileAndPath) {
  std::string text = Slurp(Paper(1));
  text.replace(text.find("\"radius\": 0.03"), 14, "\"radius\": -1");  // first object
  text.replace(text.find("\"mass\": 10.0"), 12, "\"mass\": \"heavy\"");
  const fs::path bad = Write("bad.json", text);
  const fs::path broken = Write("broken.json", "{\"name\": \"x\",\n \"shelf\": [}\n");
  const Outcome run = Guidefleet("scene check bad.json broken.json '" + Paper(2) + "'");
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.out,
              HasSubstr("bad.json: $.objects[0].radius: must be positive (metres), got -1"));
  EXPECT_THAT(
      run.out,
      HasSubstr(
          "bad.json: $.objects[0].mass: expected a positive number (kilograms), got a string"));
  EXPECT_THAT(run.out, HasSubstr("broken.json: $.shelf[0]: invalid JSON at line 2, column 12"));
  EXPECT_THAT(run.out, HasSubstr("paper-s2.json: ok"));
  EXPECT_THAT(run.out, HasSubstr("1 of 3 files valid"));
  const Outcome quiet = Guidefleet("scene check --quiet '" + Paper(2) + "'");
  EXPECT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.out, "");
  const Outcome missing = Guidefleet("scene check nowhere.json");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.out, HasSubstr("nowhere.json: $: cannot read: no such file"));
}

TEST_F(CliTest, ReportRefusesWhatItCannotReadWithTheReason) {
  const Outcome missing = Guidefleet("report nowhere.db");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.err, HasSubstr("nowhere.db: no such database file"));
  ASSERT_EQ(Guidefleet("submit builtin:paper-s1 --db empty.db").code, 0);  // a schema, no runs
  const Outcome empty = Guidefleet("report empty.db");
  EXPECT_EQ(empty.code, 1);
  EXPECT_THAT(empty.err, HasSubstr("the database has no experiments yet"));
  const Outcome compare = Guidefleet("report empty.db --compare parallel");
  EXPECT_EQ(compare.code, 2);
  EXPECT_THAT(compare.err, HasSubstr("--compare takes two condition names, A,B"));
  const Outcome format = Guidefleet("report empty.db --format pdf");
  EXPECT_EQ(format.code, 2);
  const Outcome paper = Guidefleet("report empty.db --paper --format html");
  EXPECT_EQ(paper.code, 2);
  EXPECT_THAT(paper.err, HasSubstr("--paper is written as text or csv, not html"));
}

TEST_F(CliTest, SceneCheckSurvivesHundredsOfMutatedFiles) {
  constexpr int kFiles = 300;
  std::string files;
  for (int i = 0; i < kFiles; ++i) {
    const std::string name = "m" + std::to_string(i) + ".json";
    Write(name, testing::MutateScene(Slurp(Paper(1 + i % 10)), 1000 + static_cast<uint64_t>(i)));
    files += " " + name;
  }
  const Outcome run = Guidefleet("scene check --quiet" + files);
  ASSERT_EQ(run.code, 1) << "crashed or hung? stderr: " << run.err;
  // Every reported line names its file and a JSON path.
  std::istringstream lines(run.out);
  std::string line;
  int reported = 0;
  while (std::getline(lines, line)) {
    EXPECT_THAT(line, ::testing::MatchesRegex("m[0-9]+\\.json: \\$.*: .+")) << line;
    ++reported;
  }
  EXPECT_GE(reported, kFiles / 2);
}

TEST_F(CliTest, SceneGenerateIsRepeatableAndValid) {
  const Outcome a = Guidefleet("scene generate --seed 12");
  const Outcome b = Guidefleet("scene generate --seed 12");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_THAT(a.out, HasSubstr("\"name\": \"generated-seed-12\""));
  const Outcome to_file =
      Guidefleet("scene generate --seed 12 --objects 12 --boxes 3 --out g.json");
  ASSERT_EQ(to_file.code, 0) << to_file.err;
  EXPECT_THAT(to_file.err, HasSubstr("wrote g.json: 12 objects (3 boxes), seed 12"));
  const Outcome check = Guidefleet("scene check g.json");
  EXPECT_EQ(check.code, 0) << check.out;
  const Outcome full = Guidefleet("scene generate --seed 1 --objects 200");
  EXPECT_EQ(full.code, 1);
  EXPECT_THAT(full.err, HasSubstr("could not place object"));
}

TEST_F(CliTest, SceneRenderWritesAPicture) {
  const Outcome run = Guidefleet("scene render builtin:paper-s3 --out s3.png");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_GT(fs::file_size(dir_ / "s3.png"), 10000u);
  const Outcome svg = Guidefleet("scene render '" + Paper(4) + "'");
  ASSERT_EQ(svg.code, 0) << svg.err;
  EXPECT_THAT(Slurp(dir_ / "paper-s4.svg"), HasSubstr(">o10</text>"));
  const Outcome unknown = Guidefleet("scene render builtin:paper-s99");
  EXPECT_EQ(unknown.code, 1);
  EXPECT_THAT(unknown.err,
              HasSubstr("no such built-in scene; built-in scenes are paper-s1, paper-s2"));
}

TEST_F(CliTest, SimPushSaysWhatMovedAndDrawsIt) {
  const Outcome run = Guidefleet("sim push --out push.svg");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("scene builtin:paper-s1 (paper-s1): 10 objects, goal o3"));
  EXPECT_THAT(run.out, HasSubstr("what moved"));
  EXPECT_THAT(run.out,
              ::testing::ContainsRegex("\n  o4 +\\(1\\.4780, 0\\.0384\\) +\\(1\\.5[0-9]+"));
  EXPECT_THAT(run.out, HasSubstr("every state stayed valid"));
  EXPECT_THAT(Slurp(dir_ / "push.svg"), HasSubstr("<polyline"));
  const Outcome bad = Guidefleet("sim push --object o42");
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("paper-s1 has no object 'o42'; its objects are o1, o2"));
  const Outcome authors =
      Guidefleet("sim push builtin:paper-s2 --object o5 --physics authors --out p.png");
  EXPECT_EQ(authors.code, 0) << authors.err;
  EXPECT_THAT(authors.out, HasSubstr("physics: dt 0.001 s"));
}

// The easy three-object scene of the planning tests, as a file.
constexpr const char* kEasyScene = R"({"name": "easy",
  "shelf": {"x_min": 1.193, "x_max": 1.787, "y_min": -0.339, "y_max": 0.245, "wall_height": 0.26,
            "wall_thickness": 0.01, "open_side": "x_min", "surface_z": 0.4282},
  "robot": {"x": 1.268, "y": -0.179, "yaw": -0.07},
  "objects": [
    {"name": "goal", "shape": "cylinder", "radius": 0.03, "height": 0.1, "mass": 10, "x": 1.70, "y": 0.0, "yaw": 0, "goal": true},
    {"name": "o1", "shape": "cylinder", "radius": 0.03, "height": 0.1, "mass": 10, "x": 1.55, "y": 0.06, "yaw": 0, "goal": false},
    {"name": "o2", "shape": "cylinder", "radius": 0.03, "height": 0.1, "mass": 10, "x": 1.60, "y": -0.16, "yaw": 0, "goal": false},
    {"name": "o3", "shape": "cylinder", "radius": 0.03, "height": 0.1, "mass": 10, "x": 1.50, "y": 0.15, "yaw": 0, "goal": false}]})";

TEST_F(CliTest, PlanPrintsAResultRecordAsJson) {
  Write("easy.json", kEasyScene);
  const Outcome run = Guidefleet(
      "plan easy.json --guidance none --planner kpiece --iterations 3000 --seed 1 --json "
      "--budget-clock cpu --svg easy.svg");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["budget_clock"], "cpu");
  // The world it ran in and what its search did are in the record.
  EXPECT_EQ(j["hand"], "prototype");
  EXPECT_THAT(j["physics"].get<std::string>(), HasSubstr("dt 0.00625 s"));
  EXPECT_GT(j["propagation"]["propagations"].get<int>(), 0);
  const Outcome other = Guidefleet(
      "plan easy.json --guidance none --planner kpiece --iterations 20 --json --hand compact "
      "--physics authors");
  ASSERT_EQ(other.code, 0) << other.err;
  const nlohmann::json k = nlohmann::json::parse(other.out);
  EXPECT_EQ(k["hand"], "compact");
  EXPECT_THAT(k["physics"].get<std::string>(), HasSubstr("dt 0.001 s, exact cylinder contacts"));
  EXPECT_NE(Guidefleet("plan easy.json --hand robotiq").code, 0);
  for (const char* key :
       {"failure", "planning_time_s", "guidance_time_s", "actions_proposed", "actions_succeeded"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_THAT(run.err, HasSubstr("reach: planning the reach"));  // live progress on stderr
  EXPECT_THAT(Slurp(dir_ / "easy.svg"), HasSubstr("<polyline"));
  const Outcome text =
      Guidefleet("plan easy.json --guidance synthetic --iterations 2500 --budget-clock cpu");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("easy: SUCCESS"));
  EXPECT_THAT(text.out, HasSubstr("reach"));
}

TEST_F(CliTest, PlanRefusesBadInputWithAReason) {
  Write("easy.json", kEasyScene);
  const Outcome missing = Guidefleet("plan nowhere.json");
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.err, HasSubstr("nowhere.json: $: cannot read: no such file"));
  const Outcome planner = Guidefleet("plan easy.json --planner prm");
  EXPECT_EQ(planner.code, 2);
  EXPECT_THAT(planner.err, HasSubstr("--planner"));
  const Outcome guidance = Guidefleet("plan easy.json --guidance oracle");
  EXPECT_EQ(guidance.code, 2);
  EXPECT_THAT(guidance.err, HasSubstr("unknown guidance 'oracle'"));
  const Outcome limit = Guidefleet("plan easy.json --time-limit 0");
  EXPECT_EQ(limit.code, 2);
  EXPECT_THAT(limit.err, HasSubstr("--time-limit: must be a positive number, got 0"));
  const Outcome push = Guidefleet("plan easy.json --push-time-limit -3");
  EXPECT_EQ(push.code, 2);
  EXPECT_THAT(push.err, HasSubstr("--push-time-limit: must be a positive number, got -3"));
  const Outcome clock = Guidefleet("plan easy.json --budget-clock sundial");
  EXPECT_EQ(clock.code, 2);
}

TEST_F(CliTest, RunRefusesABadExperimentFileNamingLineAndKey) {
  Write("bad.toml",
        "name = \"bad\"\nrepetitions = \"many\"\n\n[[condition]]\nname = \"c\"\nscenes = "
        "\"nowhere\"\n");
  const Outcome run = Guidefleet("run bad.toml --db bad.db");
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, HasSubstr("bad.toml:2: repetitions: expected a positive integer"));
  EXPECT_THAT(run.err, HasSubstr("condition[0].scenes:"));
  EXPECT_FALSE(fs::exists(dir_ / "bad.db"));  // nothing started, nothing recorded
  const Outcome submit = Guidefleet("submit --db x.db");
  EXPECT_EQ(submit.code, 2);
  EXPECT_THAT(submit.err, HasSubstr("give scenes or --jobs FILE"));
  // A resumed run keeps the seeds it began with.
  const Outcome reseeded = Guidefleet("run --seed 3 --resume --db reseeded.db");
  EXPECT_EQ(reseeded.code, 2);
  EXPECT_THAT(reseeded.err, HasSubstr("--resume goes on with the seeds the run began with"));
  EXPECT_FALSE(fs::exists(dir_ / "reseeded.db"));
}

}  // namespace
}  // namespace gf
