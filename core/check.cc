#include <cstdio>
#include <cstdlib>

#include <core/check.h>

namespace gf::core {

void CheckFailed(std::string_view condition, std::string_view file, int line,
                 std::string_view message) {
  std::fprintf(stderr, "guidefleet: internal check failed at %.*s:%d: %.*s: %.*s\n",
               static_cast<int>(file.size()), file.data(), line, static_cast<int>(condition.size()),
               condition.data(), static_cast<int>(message.size()), message.data());
  std::abort();
}

}  // namespace gf::core
