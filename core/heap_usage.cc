#include <cstdint>

#include <dlfcn.h>
#include <malloc.h>

#include <core/heap_usage.h>

namespace gf::core {

namespace {

// jemalloc's control interface, when the process has jemalloc (its symbol, looked up at run time
// so that nothing here depends on jemalloc being linked).
using Mallctl = int (*)(const char* name, void* old_value, size_t* old_size, void* new_value,
                        size_t new_size);

Mallctl FindMallctl() {
  static const Mallctl found = reinterpret_cast<Mallctl>(dlsym(RTLD_DEFAULT, "mallctl"));
  return found;
}

size_t JemallocStat(Mallctl mallctl, const char* name) {
  size_t value = 0, size = sizeof(value);
  return mallctl(name, &value, &size, nullptr, 0) == 0 ? value : 0;
}

}  // namespace

bool HeapIsJemalloc() { return FindMallctl() != nullptr; }

HeapUsage ReadHeapUsage() {
  HeapUsage u;
  if (const Mallctl mallctl = FindMallctl(); mallctl != nullptr) {
    // The statistics are a snapshot taken when the epoch advances.
    uint64_t epoch = 1;
    size_t size = sizeof(epoch);
    mallctl("epoch", &epoch, &size, &epoch, size);
    u.allocator = "jemalloc";
    u.in_use_bytes = JemallocStat(mallctl, "stats.allocated");
    u.from_system_bytes = JemallocStat(mallctl, "stats.resident");
    u.free_held_bytes =
        u.from_system_bytes > u.in_use_bytes ? u.from_system_bytes - u.in_use_bytes : 0;
    return u;
  }
  const struct mallinfo2 m = mallinfo2();
  u.allocator = "glibc";
  u.in_use_bytes = m.uordblks + m.hblkhd;
  u.free_held_bytes = m.fordblks;
  u.from_system_bytes = m.arena + m.hblkhd;
  return u;
}

}  // namespace gf::core
