// libFuzzer: the experiment file (orchestrator/experiment.h) on any text. Scene paths it names
// resolve under a folder that does not exist, so nothing outside is read.
#include <cstddef>
#include <cstdint>
#include <string>

#include <orchestrator/experiment.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto experiment = gf::orchestrator::ParseExperiment(text, "fuzz.toml", "/nonexistent-gf-fuzz");
  if (experiment.ok()) (void)experiment->MaxRobots();
  return 0;
}
