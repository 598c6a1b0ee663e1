// Scenes compiled into the binary, so that every command has a default that needs no files: the
// paper's (scenes/paper/, `builtin:paper-s1` ... `builtin:paper-s10`) and the hard benchmark's
// (scenes/hard/, `builtin:hard-01` ... `builtin:hard-20`).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <core/scene.h>
#include <core/status.h>

namespace gf::sim {

struct BuiltinScene {
  std::string_view name;  // e.g. "paper-s1"
  std::string_view set;   // the directory it came from: "paper" or "hard"
  std::string_view json;
};

// Every set, each in natural order of its names (paper-s1, paper-s2, ..., paper-s10, hard-01, ...).
const std::vector<BuiltinScene>& BuiltinScenes();

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// "builtin:NAME" for every scene of `set`, in order; empty when there is no such set.
std::vector<std::string> BuiltinSceneSpecs(std::string_view set);

// The sets' names, in order ("paper", "hard").
std::vector<std::string> BuiltinSceneSets();

// Loads "builtin:NAME" from the compiled-in scenes, anything else as a file path. Errors list
// every problem, or the built-in names when NAME is unknown.
core::Result<core::Scene> LoadSceneSpec(const std::string& spec);

}  // namespace gf::sim
