#include <cmath>
#include <numbers>

#include <core/scene.h>

namespace gf::core {

std::string_view SideName(ShelfSide side) {
  switch (side) {
    case ShelfSide::kXMin:
      return "x_min";
    case ShelfSide::kXMax:
      return "x_max";
    case ShelfSide::kYMin:
      return "y_min";
    case ShelfSide::kYMax:
      return "y_max";
  }
  return "?";
}

std::optional<ShelfSide> ParseSide(std::string_view name) {
  for (ShelfSide side : {ShelfSide::kXMin, ShelfSide::kXMax, ShelfSide::kYMin, ShelfSide::kYMax}) {
    if (SideName(side) == name) return side;
  }
  return std::nullopt;
}

AxisBox Interior(const Shelf& shelf) {
  return {{shelf.x_min, shelf.y_min}, {shelf.x_max, shelf.y_max}};
}

AxisBox InteriorWithRoomInFront(const Shelf& shelf, double room_m) {
  AxisBox box = Interior(shelf);
  switch (shelf.open_side) {
    case ShelfSide::kXMin:
      box.min.x() -= room_m;
      break;
    case ShelfSide::kXMax:
      box.max.x() += room_m;
      break;
    case ShelfSide::kYMin:
      box.min.y() -= room_m;
      break;
    case ShelfSide::kYMax:
      box.max.y() += room_m;
      break;
  }
  return box;
}

std::vector<Wall> Walls(const Shelf& shelf) {
  const double t = shelf.wall_thickness;
  const bool open_x_min = shelf.open_side == ShelfSide::kXMin;
  const bool open_x_max = shelf.open_side == ShelfSide::kXMax;
  const bool open_y_min = shelf.open_side == ShelfSide::kYMin;
  const bool open_y_max = shelf.open_side == ShelfSide::kYMax;
  // Each wall runs the length of its side and over the corners it shares with a closed side, so
  // the corners are closed whichever side is open and nothing sticks out past the open side.
  const double x_lo = shelf.x_min - (open_x_min ? 0.0 : t);
  const double x_hi = shelf.x_max + (open_x_max ? 0.0 : t);
  const double y_lo = shelf.y_min - (open_y_min ? 0.0 : t);
  const double y_hi = shelf.y_max + (open_y_max ? 0.0 : t);
  auto box = [](double x0, double x1, double y0, double y1) {
    return OrientedBox{{0.5 * (x0 + x1), 0.5 * (y0 + y1)}, 0.0, 0.5 * (x1 - x0), 0.5 * (y1 - y0)};
  };
  std::vector<Wall> walls;
  if (!open_x_min)
    walls.push_back({ShelfSide::kXMin, box(shelf.x_min - t, shelf.x_min, y_lo, y_hi)});
  if (!open_x_max)
    walls.push_back({ShelfSide::kXMax, box(shelf.x_max, shelf.x_max + t, y_lo, y_hi)});
  if (!open_y_min)
    walls.push_back({ShelfSide::kYMin, box(x_lo, x_hi, shelf.y_min - t, shelf.y_min)});
  if (!open_y_max)
    walls.push_back({ShelfSide::kYMax, box(x_lo, x_hi, shelf.y_max, shelf.y_max + t)});
  return walls;
}

double InwardYaw(const Shelf& shelf) {
  switch (shelf.open_side) {
    case ShelfSide::kXMin:
      return 0.0;
    case ShelfSide::kXMax:
      return std::numbers::pi;
    case ShelfSide::kYMin:
      return 0.5 * std::numbers::pi;
    case ShelfSide::kYMax:
      return -0.5 * std::numbers::pi;
  }
  return 0.0;
}

Shape2 FootprintAt(const SceneObject& object, const Pose2& pose) {
  if (object.shape == ObjectShape::kCylinder) return Circle{pose.position(), object.radius};
  return OrientedBox{pose.position(), pose.yaw, 0.5 * object.size_x, 0.5 * object.size_y};
}

double EnclosingRadius(const SceneObject& object) {
  if (object.shape == ObjectShape::kCylinder) return object.radius;
  return 0.5 * std::hypot(object.size_x, object.size_y);
}

std::optional<size_t> GoalIndex(const Scene& scene) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].goal) return i;
  }
  return std::nullopt;
}

std::optional<size_t> FindObject(const Scene& scene, std::string_view name) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace gf::core
