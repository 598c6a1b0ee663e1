#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sim/scene_check.h>
#include <sim/scene_json.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

using nlohmann::ordered_json;
using ::testing::HasSubstr;

std::string Describe(const SceneProblems& problems) { return FormatProblems(problems, "scene"); }

// The paper's S1 after `mutate`, parsed.
SceneParse ParseMutated(const std::function<void(ordered_json&)>& mutate) {
  ordered_json doc = ordered_json::parse(testing::ReadFile(testing::PaperScenePath(1)));
  mutate(doc);
  return ParseSceneJson(doc.dump(2));
}

// Expects a problem at exactly `path` whose message contains `text`.
void ExpectProblem(const SceneParse& parse, const std::string& path, const std::string& text) {
  EXPECT_FALSE(parse.scene.has_value());
  bool found = false;
  for (const SceneProblem& p : parse.problems)
    found = found || (p.path == path && p.message.find(text) != std::string::npos);
  EXPECT_TRUE(found) << "wanted " << path << ": ..." << text << "...; got:\n"
                     << Describe(parse.problems);
}

TEST(SceneJsonTest, EveryPaperSceneIsValid) {
  for (int i = 1; i <= 10; ++i) {
    const SceneParse parse = ReadSceneFile(testing::PaperScenePath(i));
    ASSERT_TRUE(parse.scene.has_value()) << Describe(parse.problems);
    EXPECT_EQ(parse.scene->objects.size(), 10u);
    EXPECT_EQ(parse.scene->shelf.open_side, core::ShelfSide::kXMin);
    EXPECT_EQ(parse.scene->name, "paper-s" + std::to_string(i));
  }
}

TEST(SceneJsonTest, ParsesEveryFieldOfAnObject) {
  const SceneParse parse = ReadSceneFile(testing::PaperScenePath(1));
  ASSERT_TRUE(parse.scene);
  const core::SceneObject& o3 = parse.scene->objects[2];
  EXPECT_EQ(o3.name, "o3");
  EXPECT_TRUE(o3.goal);
  EXPECT_DOUBLE_EQ(o3.radius, 0.03);
  EXPECT_DOUBLE_EQ(o3.pose.x, 1.75508);
  EXPECT_DOUBLE_EQ(o3.pose.yaw, 1.93408);
  EXPECT_FALSE(o3.friction.has_value());
  EXPECT_DOUBLE_EQ(parse.scene->shelf.surface_z, 0.4282);
}

TEST(SceneJsonTest, WriteThenReadGivesTheSameSceneAndBytes) {
  core::Scene scene = testing::PaperScene(4);
  scene.objects[1].friction = 0.7;
  scene.objects[2].shape = core::ObjectShape::kBox;
  scene.objects[2].size_x = 0.04;
  scene.objects[2].size_y = 0.05;
  const std::string text = WriteSceneJson(scene);
  const SceneParse parse = ParseSceneJson(text);
  ASSERT_TRUE(parse.scene) << Describe(parse.problems);
  EXPECT_EQ(WriteSceneJson(*parse.scene), text);
  EXPECT_EQ(parse.scene->objects[1].friction, 0.7);
  EXPECT_EQ(parse.scene->objects[2].shape, core::ObjectShape::kBox);
}

TEST(SceneJsonTest, UnparseableJsonGivesLineAndColumn) {
  const SceneParse parse = ParseSceneJson("{\n  \"name\": \"x\",\n  \"shelf\": {,\n}");
  ASSERT_EQ(parse.problems.size(), 1u);
  EXPECT_EQ(parse.problems[0].path, "$.shelf");
  EXPECT_THAT(parse.problems[0].message, HasSubstr("invalid JSON at line 3, column 13"));
}

TEST(SceneJsonTest, EmptyAndNonObjectDocuments) {
  ExpectProblem(ParseSceneJson(""), "$", "invalid JSON at line 1, column 1");
  ExpectProblem(ParseSceneJson("[1, 2]"), "$", "expected a JSON object");
}

TEST(SceneJsonTest, MissingFieldsAreNamed) {
  ExpectProblem(ParseMutated([](auto& d) { d["shelf"].erase("wall_height"); }),
                "$.shelf.wall_height", "missing; expected a positive number (metres)");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][3].erase("radius"); }),
                "$.objects[3].radius", "missing");
  ExpectProblem(ParseMutated([](auto& d) { d.erase("robot"); }), "$.robot", "missing");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][0].erase("goal"); }), "$.objects[0].goal",
                "missing; expected true or false");
}

TEST(SceneJsonTest, MistypedFieldsSayWhatWasExpectedAndWhatCame) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][1]["x"] = "1.5"; }), "$.objects[1].x",
                "expected a number (metres), got a string");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][1]["goal"] = 1; }), "$.objects[1].goal",
                "expected true or false, got a number");
  ExpectProblem(ParseMutated([](auto& d) { d["shelf"] = 3; }), "$.shelf", "expected an object");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"] = ordered_json::object(); }), "$.objects",
                "expected a list of objects");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][2] = "o3"; }), "$.objects[2]",
                "expected an object");
  ExpectProblem(ParseMutated([](auto& d) { d["shelf"]["open_side"] = "front"; }),
                "$.shelf.open_side",
                "expected one of \"x_min\", \"x_max\", \"y_min\", \"y_max\", got \"front\"");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][0]["shape"] = "sphere"; }),
                "$.objects[0].shape", "expected \"cylinder\" or \"box\", got \"sphere\"");
}

TEST(SceneJsonTest, NonFiniteNumbersAreRefused) {
  std::string text = testing::ReadFile(testing::PaperScenePath(1));
  text.replace(text.find("1.57275"), 7, "1e999");
  ExpectProblem(ParseSceneJson(text), "$.objects[0].x",
                "expected a finite number, got one out of range");
  ExpectProblem(ParseSceneJson("{\"name\": NaN}"), "$.name", "invalid JSON at line 1, column 10");
}

TEST(SceneJsonTest, NonPositiveSizesAndMassesAreRefused) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][5]["radius"] = 0; }), "$.objects[5].radius",
                "must be positive (metres), got 0");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][5]["mass"] = -2.5; }), "$.objects[5].mass",
                "must be positive (kilograms), got -2.5");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][5]["height"] = 0.0; }),
                "$.objects[5].height", "must be positive");
  ExpectProblem(ParseMutated([](auto& d) { d["shelf"]["wall_thickness"] = -0.01; }),
                "$.shelf.wall_thickness", "must be positive");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][5]["friction"] = 0; }),
                "$.objects[5].friction", "must be positive");
}

TEST(SceneJsonTest, UnknownAndShapeForeignFieldsAreRefused) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][1]["fricton"] = 0.5; }),
                "$.objects[1].fricton", "unknown field for a cylinder");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][1]["size_x"] = 0.05; }),
                "$.objects[1].size_x",
                "unknown field for a cylinder (boxes take size_x and size_y)");
  ExpectProblem(ParseMutated([](auto& d) { d["colour"] = "red"; }), "$.colour", "unknown field");
}

TEST(SceneJsonTest, DuplicateKeysAreRefusedWhereTheyAre) {
  std::string text = testing::ReadFile(testing::PaperScenePath(1));
  text.replace(text.find("\"yaw\": 0.42935"), 0, "\"yaw\": 0.1, ");
  ExpectProblem(ParseSceneJson(text), "$.objects[0].yaw", "duplicate key \"yaw\"");
}

TEST(SceneJsonTest, DeepNestingIsRefusedNotRecursedInto) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  ExpectProblem(ParseSceneJson(deep), "$", "nested deeper than");
}

TEST(SceneJsonTest, NoGoalOrTwoGoals) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][2]["goal"] = false; }), "$.objects",
                "no object has \"goal\": true");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][7]["goal"] = true; }), "$.objects[7].goal",
                "a second goal object (the first is $.objects[2] (\"o3\"))");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"] = ordered_json::array(); }), "$.objects",
                "empty");
}

TEST(SceneJsonTest, DuplicateNames) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][6]["name"] = "o2"; }), "$.objects[6].name",
                "duplicate name \"o2\", already used by $.objects[1]");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][6]["name"] = ""; }), "$.objects[6].name",
                "must not be empty");
}

TEST(SceneJsonTest, OverlappingObjects) {
  // o8 (1.52012, 0.08764) moved onto o4 (1.47803, 0.03836).
  ExpectProblem(ParseMutated([](auto& d) {
                  d["objects"][7]["x"] = 1.49;
                  d["objects"][7]["y"] = 0.05;
                }),
                "$.objects[7]", "overlaps $.objects[3] (\"o4\") by");
}

TEST(SceneJsonTest, ObjectsAgainstWallsAndOffTheShelf) {
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][2]["x"] = 1.77; }), "$.objects[2]",
                "overlaps the x_max wall by 1.3 cm");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][1]["y"] = 0.23; }), "$.objects[1]",
                "overlaps the y_max wall");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][0]["x"] = 1.2; }), "$.objects[0]",
                "hangs 2.3 cm over the open side (x_min)");
  ExpectProblem(ParseMutated([](auto& d) { d["objects"][0]["x"] = 2.5; }), "$.objects[0]",
                "outside the shelf interior: its centre (2.5, -0.02725)");
}

TEST(SceneJsonTest, RobotStartMustTouchNothingAndFaceIn) {
  ExpectProblem(ParseMutated([](auto& d) {
                  d["robot"]["x"] = 1.50;
                  d["robot"]["y"] = 0.04;
                }),
                "$.robot", "palm intersects $.objects[3] (\"o4\")");
  ExpectProblem(ParseMutated([](auto& d) { d["robot"]["y"] = -0.31; }), "$.robot",
                "finger_right intersects the y_min wall");
  ExpectProblem(ParseMutated([](auto& d) { d["robot"]["yaw"] = 1.2; }), "$.robot.yaw",
                "must face into the shelf");
  ExpectProblem(ParseMutated([](auto& d) { d["robot"]["x"] = 1.0; }), "$.robot",
                "must be inside the shelf interior");
}

TEST(SceneJsonTest, DegenerateShelf) {
  ExpectProblem(ParseMutated([](auto& d) { d["shelf"]["x_max"] = 1.0; }), "$.shelf.x_max",
                "must be greater than x_min (1.193), got 1");
}

TEST(SceneJsonTest, ReportsEveryStructuralProblemAtOnce) {
  const SceneParse parse = ParseMutated([](auto& d) {
    d["objects"][0].erase("mass");
    d["objects"][4]["radius"] = "big";
    d["shelf"]["y_min"] = nullptr;
  });
  EXPECT_EQ(parse.problems.size(), 3u) << Describe(parse.problems);
}

TEST(SceneJsonTest, FilesThatCannotBeScenes) {
  ExpectProblem(ReadSceneFile("/nonexistent/scene.json"), "$", "no such file");
  ExpectProblem(ReadSceneFile("/"), "$", "not a regular file");
  ExpectProblem(ReadSceneFile("/dev/null"), "$", "not a regular file");
  const auto load = LoadScene("/nonexistent/scene.json");
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.message(), "/nonexistent/scene.json: $: cannot read: no such file");
}

}  // namespace
}  // namespace gf::sim
