// Scene files: JSON text <-> core::Scene (docs/scene-format.md).
//
// Reading reports every structural problem (unparseable JSON with line and column, missing,
// mistyped, unknown or duplicate fields, NaN/inf, non-positive sizes and masses); once the
// structure is right it runs CheckScene (scene_check.h) for the geometry. It never throws and
// never crashes on any input. Writing is deterministic: the same Scene gives the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <core/scene.h>
#include <core/status.h>
#include <sim/scene_problem.h>

namespace gf::sim {

// Files larger than this are refused without being read (scene files are a few kilobytes).
inline constexpr std::uintmax_t kMaxSceneFileBytes = 8u << 20;

struct SceneParse {
  std::optional<core::Scene> scene;  // set exactly when `problems` is empty
  SceneProblems problems;
};

SceneParse ParseSceneJson(std::string_view text);

// Reads and parses a file; unreadable, non-regular and oversized files are problems at "$".
SceneParse ReadSceneFile(const std::filesystem::path& path);

// ReadSceneFile for callers that only need the scene: the error lists every problem as
// "FILE: path: message", one per line.
core::Result<core::Scene> LoadScene(const std::filesystem::path& path);

// Two-space indented JSON with the fields in the documented order, ending in a newline.
std::string WriteSceneJson(const core::Scene& scene);

}  // namespace gf::sim
