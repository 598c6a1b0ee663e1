// Scene: the value type of one reaching-through-clutter problem, as read from a scene file
// (docs/scene-format.md): the shelf, the robot's start (its end-effector pose) and hand, and the
// objects.
// Plus the derived geometry every module agrees on: the shelf interior, its walls, each object's
// footprint and the direction that faces into the shelf. Units: metres, radians, kilograms.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <core/geometry2d.h>
#include <core/pose2.h>
#include <core/robot_geometry.h>

namespace gf::core {

// Sliding friction of an object against the shelf surface when the scene does not say (paper).
inline constexpr double kDefaultObjectFriction = 0.5;

enum class ShelfSide { kXMin, kXMax, kYMin, kYMax };

// "x_min", "x_max", "y_min" or "y_max".
std::string_view SideName(ShelfSide side);
std::optional<ShelfSide> ParseSide(std::string_view name);

// The shelf: an interior rectangle on a surface at height surface_z, closed by walls of the given
// thickness on three sides (outside the interior) and open on `open_side`.
struct Shelf {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  double wall_height = 0.0;
  double wall_thickness = 0.0;
  ShelfSide open_side = ShelfSide::kXMin;
  double surface_z = 0.0;
};

enum class ObjectShape { kCylinder, kBox };

struct SceneObject {
  std::string name;
  ObjectShape shape = ObjectShape::kCylinder;
  double radius = 0.0;  // cylinders
  double size_x = 0.0;  // boxes: full extent along the object's own x axis
  double size_y = 0.0;  // boxes: full extent along the object's own y axis
  double height = 0.0;
  double mass = 0.0;
  Pose2 pose;
  bool goal = false;
  std::optional<double> friction;  // against the shelf surface; kDefaultObjectFriction if unset

  double surface_friction() const { return friction.value_or(kDefaultObjectFriction); }
};

struct Scene {
  std::string name;
  std::string source;  // optional provenance; empty when absent
  Shelf shelf;
  Pose2 robot;                           // the end-effector pose at the start
  HandKind hand = HandKind::kPrototype;  // the robot's gripper (core/robot_geometry.h)
  std::vector<SceneObject> objects;
};

// One wall of the shelf, outside the interior on `side`, covering the corners it shares.
struct Wall {
  ShelfSide side;
  OrientedBox box;
};

AxisBox Interior(const Shelf& shelf);
// The interior extended by `room_m` past the open side: where the end-effector may be.
AxisBox InteriorWithRoomInFront(const Shelf& shelf, double room_m);
std::vector<Wall> Walls(const Shelf& shelf);

// The yaw of a hand pointing from the open side into the shelf (0 when the open side is x_min).
double InwardYaw(const Shelf& shelf);

// The object's footprint at `pose` (or at its own pose).
Shape2 FootprintAt(const SceneObject& object, const Pose2& pose);
inline Shape2 Footprint(const SceneObject& object) { return FootprintAt(object, object.pose); }

// Radius of the object's minimum enclosing circle about its centre.
double EnclosingRadius(const SceneObject& object);

// Index of the first goal object, or nullopt when there is none.
std::optional<size_t> GoalIndex(const Scene& scene);

// Index of the object with this name, or nullopt.
std::optional<size_t> FindObject(const Scene& scene, std::string_view name);

}  // namespace gf::core
