// Ctrl-C and SIGTERM for long-running commands: after CatchStopSignals() either signal sets the
// flag StopFlag() returns, which the command polls to stop cleanly.
#pragma once

#include <atomic>

namespace gf::cli {

void CatchStopSignals();
const std::atomic<bool>& StopFlag();

}  // namespace gf::cli
