#include <algorithm>
#include <system_error>

#include <core/natural_order.h>
#include <sim/scene_files.h>

namespace gf::sim {

core::Result<std::vector<std::string>> SceneFilesIn(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::directory_iterator it(directory, ec);
  if (ec) return core::Status::Error("cannot read " + directory.string() + ": " + ec.message());
  std::vector<std::string> files;
  for (const std::filesystem::directory_entry& entry : it) {
    std::error_code file_ec;
    if (entry.path().extension() == ".json" && entry.is_regular_file(file_ec))
      files.push_back(entry.path().string());
  }
  if (files.empty()) return core::Status::Error("no .json scene files in " + directory.string());
  std::sort(files.begin(), files.end(),
            [](const std::string& a, const std::string& b) { return core::NaturalLess(a, b); });
  return files;
}

}  // namespace gf::sim
