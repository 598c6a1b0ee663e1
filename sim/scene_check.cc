#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include <core/format.h>
#include <core/geometry2d.h>
#include <core/robot_geometry.h>
#include <sim/scene_check.h>

namespace gf::sim {
namespace {

// Beyond this many objects the pairwise checks would be slow and no scene is meant to be this big.
constexpr size_t kMaxObjects = 2000;

std::string ObjectPath(size_t i) { return "$.objects[" + std::to_string(i) + "]"; }

std::string Named(const core::Scene& scene, size_t i) {
  return ObjectPath(i) + " (\"" + scene.objects[i].name + "\")";
}

std::string Length(double metres) {
  const double mm = std::abs(metres) * 1000.0;
  return mm < 10.0 ? fmt::format("{:.1f} mm", mm) : fmt::format("{:.1f} cm", mm / 10.0);
}

std::string Number(double v) { return core::FormatNumber(v, 4); }

std::string InteriorText(const core::Shelf& s) {
  return "x in [" + Number(s.x_min) + ", " + Number(s.x_max) + "], y in [" + Number(s.y_min) +
         ", " + Number(s.y_max) + "]";
}

void CheckShelf(const core::Shelf& shelf, SceneProblems& problems) {
  if (!(shelf.x_min < shelf.x_max)) {
    problems.push_back({"$.shelf.x_max", "must be greater than x_min (" + Number(shelf.x_min) +
                                             "), got " + Number(shelf.x_max)});
  }
  if (!(shelf.y_min < shelf.y_max)) {
    problems.push_back({"$.shelf.y_max", "must be greater than y_min (" + Number(shelf.y_min) +
                                             "), got " + Number(shelf.y_max)});
  }
}

void CheckGoalsAndNames(const core::Scene& scene, SceneProblems& problems) {
  std::optional<size_t> first_goal;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].goal) continue;
    if (!first_goal) {
      first_goal = i;
    } else {
      problems.push_back({ObjectPath(i) + ".goal",
                          "a second goal object (the first is " + Named(scene, *first_goal) +
                              "); exactly one object may have \"goal\": true"});
    }
  }
  if (!first_goal && !scene.objects.empty()) {
    problems.push_back(
        {"$.objects", "no object has \"goal\": true; exactly one goal object is expected"});
  }
  std::map<std::string, size_t> first_use;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    auto [it, inserted] = first_use.emplace(scene.objects[i].name, i);
    if (!inserted) {
      problems.push_back({ObjectPath(i) + ".name",
                          "duplicate name \"" + scene.objects[i].name + "\", already used by " +
                              ObjectPath(it->second) + "; object names must be unique"});
    }
  }
}

// How far `bounds` reaches past each side of the interior (positive = past it).
double Overshoot(const core::AxisBox& bounds, const core::Shelf& s, core::ShelfSide side) {
  switch (side) {
    case core::ShelfSide::kXMin:
      return s.x_min - bounds.min.x();
    case core::ShelfSide::kXMax:
      return bounds.max.x() - s.x_max;
    case core::ShelfSide::kYMin:
      return s.y_min - bounds.min.y();
    case core::ShelfSide::kYMax:
      return bounds.max.y() - s.y_max;
  }
  return 0.0;
}

void CheckPlacement(const core::Scene& scene, SceneProblems& problems) {
  const core::Shelf& shelf = scene.shelf;
  const core::AxisBox interior = core::Interior(shelf);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const core::SceneObject& object = scene.objects[i];
    const core::Vec2 c = object.pose.position();
    if (!core::Contains(interior, c)) {
      problems.push_back({ObjectPath(i), "outside the shelf interior: its centre (" +
                                             Number(c.x()) + ", " + Number(c.y()) +
                                             ") must be within " + InteriorText(shelf)});
      continue;
    }
    const core::AxisBox bounds = core::Bounds(core::Footprint(object));
    for (core::ShelfSide side : {core::ShelfSide::kXMin, core::ShelfSide::kXMax,
                                 core::ShelfSide::kYMin, core::ShelfSide::kYMax}) {
      const double over = Overshoot(bounds, shelf, side);
      if (over <= kOverlapTolerance) continue;
      const std::string where(core::SideName(side));
      problems.push_back(
          {ObjectPath(i), side == shelf.open_side
                              ? "hangs " + Length(over) + " over the open side (" + where +
                                    "); the whole object must stand on the shelf, within " +
                                    InteriorText(shelf)
                              : "overlaps the " + where + " wall by " + Length(over) +
                                    "; objects must stay within " + InteriorText(shelf)});
    }
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const core::Shape2 a = core::Footprint(scene.objects[i]);
    const double ra = core::EnclosingRadius(scene.objects[i]);
    for (size_t j = i + 1; j < scene.objects.size(); ++j) {
      const double rb = core::EnclosingRadius(scene.objects[j]);
      if ((scene.objects[i].pose.position() - scene.objects[j].pose.position()).norm() >= ra + rb)
        continue;
      const double gap = core::Gap(a, core::Footprint(scene.objects[j]));
      if (gap < -kOverlapTolerance) {
        problems.push_back({ObjectPath(j), "overlaps " + Named(scene, i) + " by " + Length(gap) +
                                               "; objects must not intersect"});
      }
    }
  }
}

void CheckRobot(const core::Scene& scene, SceneProblems& problems) {
  const core::Shelf& shelf = scene.shelf;
  const core::Pose2& robot = scene.robot;
  const double inward = core::InwardYaw(shelf);
  const double turn = core::WrapAngle(robot.yaw - inward);
  if (std::abs(turn) > core::kRobotYawLimit + 1e-9) {
    problems.push_back({"$.robot.yaw", "the hand must face into the shelf, within +-" +
                                           Number(core::kRobotYawLimit) +
                                           " rad (45 degrees) of yaw " + Number(inward) + "; got " +
                                           Number(robot.yaw)});
  }
  const core::AxisBox interior = core::Interior(shelf);
  if (!core::Contains(interior, robot.position())) {
    problems.push_back({"$.robot", "the end-effector start (" + Number(robot.x) + ", " +
                                       Number(robot.y) + ") must be inside the shelf interior, " +
                                       InteriorText(shelf)});
  }
  const std::vector<core::OrientedBox> parts = core::RobotFootprint(scene.hand, robot);
  for (size_t p = 0; p < parts.size(); ++p) {
    const std::string part(core::Hand(scene.hand).parts[p].name);
    for (const core::Wall& wall : core::Walls(shelf)) {
      const double gap = core::Gap(parts[p], wall.box);
      if (gap < -kOverlapTolerance) {
        problems.push_back({"$.robot", "at the start the gripper's " + part + " intersects the " +
                                           std::string(core::SideName(wall.side)) + " wall by " +
                                           Length(gap)});
      }
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const double gap = core::Gap(parts[p], core::Footprint(scene.objects[i]));
      if (gap < -kOverlapTolerance) {
        problems.push_back({"$.robot", "at the start the gripper's " + part + " intersects " +
                                           Named(scene, i) + " by " + Length(gap)});
      }
    }
  }
}

}  // namespace

SceneProblems CheckScene(const core::Scene& scene) {
  SceneProblems problems;
  CheckShelf(scene.shelf, problems);
  if (!problems.empty()) return problems;  // nothing else is meaningful on a degenerate shelf
  if (scene.objects.empty()) {
    problems.push_back({"$.objects", "empty; expected the goal object and any others"});
  }
  if (scene.objects.size() > kMaxObjects) {
    problems.push_back({"$.objects", std::to_string(scene.objects.size()) + " objects; at most " +
                                         std::to_string(kMaxObjects) + " are supported"});
    return problems;
  }
  CheckGoalsAndNames(scene, problems);
  CheckPlacement(scene, problems);
  CheckRobot(scene, problems);
  return problems;
}

}  // namespace gf::sim
