#include <cmath>
#include <numbers>

#include <core/random.h>
#include <sim/scene_check.h>
#include <sim/scene_generator.h>
#include <sim/scene_problem.h>

namespace gf::sim {
namespace {

constexpr int kAttemptsPerObject = 20000;

// Rounds to `decimals` places; dividing by the power of ten gives the double nearest the decimal
// value, so the written file shows e.g. 1.68671 rather than 1.6867100000000002.
double Round(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

// Rotates a point given in "shelf coordinates" (depth from the open side, lateral offset) into the
// world, so one sampler serves every open side.
struct ShelfFrame {
  core::Vec2 origin;   // the open side's midpoint
  core::Vec2 inward;   // unit vector into the shelf
  core::Vec2 lateral;  // unit vector along the open side
  double depth;        // interior depth
  double width;        // interior width

  explicit ShelfFrame(const core::Shelf& s) {
    const core::AxisBox in = core::Interior(s);
    const double yaw = core::InwardYaw(s);
    inward = {std::cos(yaw), std::sin(yaw)};
    lateral = {-inward.y(), inward.x()};
    const core::Vec2 size = in.max - in.min;
    const bool along_x = std::abs(inward.x()) > 0.5;
    depth = along_x ? size.x() : size.y();
    width = along_x ? size.y() : size.x();
    const core::Vec2 mid = 0.5 * (in.min + in.max);
    origin = mid - 0.5 * depth * inward;
  }
  core::Vec2 At(double d, double l) const { return origin + d * inward + l * lateral; }
};

bool Fits(const core::Scene& scene, const core::SceneObject& candidate, double gap) {
  const core::Shape2 shape = core::Footprint(candidate);
  const core::AxisBox bounds = core::Bounds(shape);
  const core::AxisBox interior = core::Interior(scene.shelf);
  const core::AxisBox shrunk{interior.min + core::Vec2(gap, gap),
                             interior.max - core::Vec2(gap, gap)};
  if (!core::Contains(shrunk, bounds)) return false;
  for (const core::SceneObject& other : scene.objects) {
    if (core::Gap(shape, core::Footprint(other)) < gap) return false;
  }
  return true;
}

}  // namespace

core::Shelf PaperShelf() {
  core::Shelf s;
  s.x_min = 1.193;
  s.x_max = 1.787;
  s.y_min = -0.339;
  s.y_max = 0.245;
  s.wall_height = 0.26;
  s.wall_thickness = 0.01;
  s.open_side = core::ShelfSide::kXMin;
  s.surface_z = 0.4282;
  return s;
}

core::Pose2 PaperRobotStart() { return {1.268, -0.179, -0.07}; }

core::Result<core::Scene> GenerateScene(const GeneratorOptions& o) {
  if (o.objects < 1) return core::Status::Error("--objects must be at least 1 (the goal)");
  if (o.boxes < 0 || o.boxes > o.objects - 1) {
    return core::Status::Error("--boxes must be between 0 and the number of non-goal objects (" +
                               std::to_string(o.objects - 1) + ")");
  }
  core::Rng rng(o.seed);
  core::Scene scene;
  scene.name = "generated-seed-" + std::to_string(o.seed);
  scene.source = "guidefleet scene generate --seed " + std::to_string(o.seed) + " --objects " +
                 std::to_string(o.objects) + " --boxes " + std::to_string(o.boxes);
  scene.shelf = o.shelf;
  scene.robot = o.robot;
  const ShelfFrame frame(o.shelf);
  const double r = o.cylinder_radius_m;
  const double depth = std::min(o.depth_m, frame.depth);

  for (int index = 0; index < o.objects; ++index) {
    core::SceneObject object;
    object.name = "o" + std::to_string(index + 1);
    object.goal = index == 0;
    object.height = o.height_m;
    object.mass = o.mass_kg;
    // The last `boxes` objects are boxes, so the goal is always a cylinder as in the paper.
    if (index >= o.objects - o.boxes) {
      object.shape = core::ObjectShape::kBox;
      object.size_x = Round(rng.Uniform(o.box_min_side_m, o.box_max_side_m), 3);
      object.size_y = Round(rng.Uniform(o.box_min_side_m, o.box_max_side_m), 3);
    } else {
      object.radius = r;
    }
    const double reach = core::EnclosingRadius(object);
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerObject && !placed; ++attempt) {
      const double from_back = object.goal
                                   ? rng.Uniform(o.goal_min_from_back_m, o.goal_max_from_back_m)
                                   : rng.Uniform(reach, depth - reach);
      const double lateral = rng.Uniform(-0.5 * frame.width + reach, 0.5 * frame.width - reach);
      const core::Vec2 p = frame.At(frame.depth - from_back, lateral);
      object.pose = {Round(p.x(), 5), Round(p.y(), 5),
                     Round(rng.Uniform(-std::numbers::pi, std::numbers::pi), 5)};
      placed = Fits(scene, object, o.min_gap_m);
    }
    if (!placed) {
      return core::Status::Error("could not place object " + std::to_string(index + 1) + " of " +
                                 std::to_string(o.objects) + " after " +
                                 std::to_string(kAttemptsPerObject) + " tries: the back " +
                                 std::to_string(depth) +
                                 " m of the shelf is full; use fewer objects or a larger --depth");
    }
    scene.objects.push_back(object);
  }
  const SceneProblems problems = CheckScene(scene);
  if (!problems.empty()) {
    return core::Status::Error("generated scene is invalid (a bug): " +
                               FormatProblems(problems, ""));
  }
  return scene;
}

}  // namespace gf::sim
