// HeapUsage: what the process's allocator holds, for health reports - to tell memory in use
// (which grows with what the program keeps) from memory freed but held (which grows with
// fragmentation across glibc's arenas). Read from glibc's mallinfo2 over every arena; under a
// sanitizer, whose allocator replaces glibc's, it reports glibc's idle arenas only.
#pragma once

#include <cstddef>

namespace gf::core {

struct HeapUsage {
  size_t in_use_bytes = 0;       // allocated and not freed (arenas and mmapped blocks)
  size_t free_held_bytes = 0;    // freed, but still held from the system by the arenas
  size_t from_system_bytes = 0;  // what the arenas and mmapped blocks took from the system
};

// Takes each arena's lock in turn: for a health report every few seconds, not a hot loop.
HeapUsage ReadHeapUsage();

}  // namespace gf::core
