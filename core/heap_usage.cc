#include <malloc.h>

#include <core/heap_usage.h>

namespace gf::core {

HeapUsage ReadHeapUsage() {
  const struct mallinfo2 m = mallinfo2();
  HeapUsage u;
  u.in_use_bytes = m.uordblks + m.hblkhd;
  u.free_held_bytes = m.fordblks;
  u.from_system_bytes = m.arena + m.hblkhd;
  return u;
}

}  // namespace gf::core
