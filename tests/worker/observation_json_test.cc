// The observation a robot sends its operators (worker/guidance/observation_json.h): it survives
// the trip, and a document that is not one - arriving over the wire, where anyone may write - is
// refused with the reason, never thrown or misread.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <worker/guidance/observation_json.h>

#include "worker_scenes.h"

namespace gf::worker::guidance {
namespace {

using ::testing::HasSubstr;

std::string Document(const core::Scene& scene) {
  Observation obs;
  obs.robot_id = "r1";
  obs.scene = &scene;
  obs.robot = scene.robot;
  for (const auto& o : scene.objects) obs.objects.push_back(o.pose);
  obs.actions_so_far = 2;
  obs.last_outcome = core::ActionOutcome::kPushFailed;
  obs.last_action = core::HighLevelAction::Push(1, {1.55, 0.2});
  obs.time_left_s = 250.0;
  return ObservationToJson(obs);
}

TEST(ObservationJsonTest, AnObservationSurvivesTheTrip) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.55, 0.0}});
  const auto parsed = ObservationFromJson(Document(scene));
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  const Observation& obs = parsed->observation;
  EXPECT_EQ(obs.robot_id, "r1");
  EXPECT_EQ(obs.objects.size(), 2u);
  EXPECT_EQ(obs.actions_so_far, 2u);
  EXPECT_EQ(obs.last_outcome, core::ActionOutcome::kPushFailed);
  ASSERT_TRUE(obs.last_action.has_value());
  EXPECT_EQ(obs.last_action->object, 1u);
  EXPECT_EQ(obs.time_left_s, 250.0);
}

TEST(ObservationJsonTest, WhatIsNotAnObservationIsRefusedWithTheReason) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.55, 0.0}});
  const nlohmann::json good = nlohmann::json::parse(Document(scene));
  auto with = [&](const char* key, nlohmann::json value) {
    nlohmann::json doc = good;
    doc[key] = std::move(value);
    return ObservationFromJson(doc.dump());
  };
  EXPECT_THAT(ObservationFromJson("[1, 2]").message(), HasSubstr("not a JSON object"));
  EXPECT_THAT(ObservationFromJson("{nope").message(), HasSubstr("not a JSON object"));
  // Counts that do not convert to one (1e300 was undefined behaviour), wrong types, unknown names.
  EXPECT_THAT(with("actions_so_far", 1e300).message(), HasSubstr("actions_so_far is not a count"));
  EXPECT_THAT(with("actions_so_far", -1).message(), HasSubstr("actions_so_far is not a count"));
  EXPECT_FALSE(with("robot", "here").ok());
  EXPECT_FALSE(with("objects", nlohmann::json::array()).ok());
  EXPECT_FALSE(with("time_left_s", "soon").ok());
  EXPECT_THAT(with("last_action", {{"object", "o9"}, {"x", 1.0}, {"y", 0.0}}).message(),
              HasSubstr("unknown object"));
  nlohmann::json no_scene = good;
  no_scene.erase("scene");
  EXPECT_FALSE(ObservationFromJson(no_scene.dump()).ok());
}

}  // namespace
}  // namespace gf::worker::guidance
