// Which allocator `guidefleet serve` runs on. A large fleet's orchestrator needs jemalloc (at 1000
// robots glibc's per-thread arenas kept memory freed in pieces and grew; docs/benchmarks.md,
// "jemalloc"), but guidefleet cannot link it (libfaketime, which the clock-skew test runs workers
// under, cannot start a process linked with jemalloc). So serve restarts itself, once, with
// jemalloc preloaded: the same program, arguments and process id, before any thread starts.
//
//   auto     (the default) jemalloc when it is installed and nothing else is preloaded (a preload
//            someone chose, libfaketime for one, is left alone); otherwise glibc, silently.
//   jemalloc jemalloc or a refusal: not installed, or the restart failed.
//   glibc    as started.
//
// The restarted process puts LD_PRELOAD back as it was (RestorePreloadAfterRestart), so that the
// processes it starts, local workers, run on what they would have run on without the restart.
#pragma once

#include <string>

#include <core/enum_names.h>
#include <core/status.h>

namespace gf::cli {

enum class AllocatorChoice { kAuto, kJemalloc, kGlibc };
inline constexpr core::EnumNames<AllocatorChoice, 3> kAllocatorChoiceNames{
    {{{AllocatorChoice::kAuto, "auto"},
      {AllocatorChoice::kJemalloc, "jemalloc"},
      {AllocatorChoice::kGlibc, "glibc"}}}};

// Returns when the process goes on as it is: already on jemalloc, glibc chosen, or (under auto)
// jemalloc not installed or another preload set. Otherwise replaces the process with itself
// (/proc/self/exe, the same `argv`) preloaded with jemalloc and does not return; if that fails,
// auto returns OK on glibc after a warning and jemalloc returns the failure.
core::Status RestartOnJemallocIfChosen(AllocatorChoice choice, char** argv);

// First thing in main: in a process that RestartOnJemallocIfChosen started, sets LD_PRELOAD back to
// what it was before the restart (jemalloc stays loaded in this process). Does nothing otherwise.
void RestorePreloadAfterRestart();

// Where jemalloc's shared library is on this machine ("" when it is not installed).
std::string JemallocLibrary();

}  // namespace gf::cli
