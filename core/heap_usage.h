// HeapUsage: what the process's allocator holds, for health reports - to tell memory in use
// (which grows with what the program keeps) from memory freed but held (which grows with
// fragmentation). The allocator is found at run time: jemalloc when the process has it (preloaded,
// as a large fleet's `serve` is, docs/deployment.md, or linked), read through its statistics
// (mallctl); otherwise glibc's, read from mallinfo2 over every arena. Under a sanitizer, whose
// allocator replaces both, it reports glibc's idle arenas only.
#pragma once

#include <cstddef>
#include <string>

namespace gf::core {

struct HeapUsage {
  std::string allocator;         // "jemalloc" or "glibc"
  size_t in_use_bytes = 0;       // allocated and not freed
  size_t free_held_bytes = 0;    // freed, but still held from the system (resident)
  size_t from_system_bytes = 0;  // what the allocator holds resident from the system
};

// Takes the allocator's locks (each arena's in turn): for a health report every few seconds, not
// a hot loop.
HeapUsage ReadHeapUsage();

// Whether the process allocates with jemalloc (cheap: one symbol lookup, made once).
bool HeapIsJemalloc();

}  // namespace gf::core
