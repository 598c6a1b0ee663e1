// RenderSceneSvg: a top-down picture of a scene - walls, surface, objects with their names (the
// goal in green), the gripper - as a self-contained SVG document. The view is turned so that the
// open side is at the bottom and the robot reaches up into the shelf, as the operator terminal
// shows it. Optional overlays show a state other than the scene's own (current object and robot
// poses), where objects were before (dashed), and the end-effector's path.
// WritePng rasterises such an SVG (librsvg).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <core/scene.h>
#include <core/status.h>

namespace gf::sim {

struct RenderOptions {
  int width_px = 720;                     // the height follows from the shelf's proportions
  std::string title;                      // defaults to the scene's name
  std::vector<core::Pose2> object_poses;  // if set (one per object), drawn instead of the scene's
  std::optional<core::Pose2> robot;       // if set, drawn instead of the scene's start
  std::vector<core::Pose2> before_poses;  // if set, each moved object's earlier pose, dashed
  std::vector<core::Vec2> robot_path;     // end-effector path, drawn as a line
};

std::string RenderSceneSvg(const core::Scene& scene, const RenderOptions& options = {});

// Rasterises `svg` at its own size into a PNG file.
core::Status WritePng(const std::string& svg, const std::filesystem::path& path);

// Writes the scene as SVG or PNG, chosen by the extension of `path` (.svg or .png).
core::Status WriteSceneImage(const core::Scene& scene, const RenderOptions& options,
                             const std::filesystem::path& path);

}  // namespace gf::sim
