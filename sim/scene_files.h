// The scene files of a directory: every *.json in it (not below it), in natural order of their
// paths (paper-s2 before paper-s10, core/natural_order.h), as `bench planners --scenes DIR` and
// an experiment's `scenes = "DIR"` take them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <core/status.h>

namespace gf::sim {

// The paths; an error naming `directory` when it cannot be read or holds no .json file.
core::Result<std::vector<std::string>> SceneFilesIn(const std::filesystem::path& directory);

}  // namespace gf::sim
