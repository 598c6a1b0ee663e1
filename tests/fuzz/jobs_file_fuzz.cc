// libFuzzer: the jobs file of `guidefleet submit --jobs` (orchestrator/jobs_file.h) on any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include <orchestrator/jobs_file.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gf::orchestrator::Submission defaults;
  defaults.settings.time_limit_s = 300.0;
  defaults.settings.push_time_limit_s = 10.0;
  (void)gf::orchestrator::ParseJobsFile(text, "fuzz.json", "/nonexistent-gf-fuzz", defaults);
  return 0;
}
