// RobotState: what a robot is doing, as its worker reports it (docs/wire.md, RobotStatus) and the
// database records it (robot_states.state). One table of names (core/enum_names.h).
#pragma once

#include <core/enum_names.h>

namespace gf::core {

enum class RobotState {
  kIdle,         // no job
  kPlanning,     // computing (an approach, a push, the reach)
  kWaiting,      // waiting for an operator's answer, with nothing to compute
  kSpeculating,  // waiting for an operator's answer while planning the reach (grtc.h)
  kExecuting,    // carrying out a plan
  kDone,         // the job ended; its result is being sent
  kPaused,       // a real robot's fault (stale motion capture): it holds still
  kHalted,       // the emergency stop is pressed
};
inline constexpr EnumNames<RobotState, 8> kRobotStateNames{
    {{{RobotState::kIdle, "idle"},
      {RobotState::kPlanning, "planning"},
      {RobotState::kWaiting, "waiting"},
      {RobotState::kSpeculating, "speculating"},
      {RobotState::kExecuting, "executing"},
      {RobotState::kDone, "done"},
      {RobotState::kPaused, "paused"},
      {RobotState::kHalted, "halted"}}}};

}  // namespace gf::core
