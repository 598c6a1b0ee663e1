// libFuzzer: the scene JSON reader (sim/scene_json.h) and its checker on any text. A scene it
// accepts is written back and must read again as the same scene.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <sim/scene_check.h>
#include <sim/scene_json.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  gf::sim::SceneParse parse = gf::sim::ParseSceneJson(text);
  if (!parse.scene) return 0;
  (void)gf::sim::CheckScene(*parse.scene);
  const std::string written = gf::sim::WriteSceneJson(*parse.scene);
  gf::sim::SceneParse again = gf::sim::ParseSceneJson(written);
  if (!again.scene || gf::sim::WriteSceneJson(*again.scene) != written) std::abort();
  return 0;
}
