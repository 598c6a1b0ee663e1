// Scenes compiled into the binary (scenes/paper/*.json), so that every command has a default that
// needs no files: `builtin:paper-s1` ... `builtin:paper-s10`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <core/scene.h>
#include <core/status.h>

namespace gf::sim {

struct BuiltinScene {
  std::string_view name;  // e.g. "paper-s1"
  std::string_view json;
};

// In natural order of their names (paper-s1, paper-s2, ..., paper-s10).
const std::vector<BuiltinScene>& BuiltinScenes();

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// Loads "builtin:NAME" from the compiled-in scenes, anything else as a file path. Errors list
// every problem, or the built-in names when NAME is unknown.
core::Result<core::Scene> LoadSceneSpec(const std::string& spec);

}  // namespace gf::sim
