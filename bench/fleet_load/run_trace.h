// RunTrace: one recorded run as a robot lived it - the states it went through, each with its phase
// and duration, and the result record it sent - for the load generator to replay
// (bench/fleet-load). Traces are extracted from a database's robot_states and job_results
// (`bench/fleet-load
// --extract DB`) into a JSON file: {"source": "...", "runs": [{"scene": "paper-s1",
// "segments": [["waiting", "guidance", 3.2], ["planning", "approach", 4.1], ...],
// "result": {...}}, ...]}. A "waiting" segment is a request: its recorded length is not replayed,
// the robot waits for a real answer.
#pragma once

#include <string>
#include <vector>

#include <core/robot_state.h>
#include <core/status.h>

namespace gf::bench {

struct TraceSegment {
  core::RobotState state = core::RobotState::kPlanning;
  std::string phase;
  double seconds = 0.0;
};

struct RunTrace {
  std::string scene;
  std::vector<TraceSegment> segments;
  std::string result_json;
};

struct TraceFile {
  std::string source;
  std::vector<RunTrace> runs;
};

// Refuses (with the reason) a file that cannot be read, is not such a document, or has no run.
core::Result<TraceFile> LoadTraces(const std::string& path);

}  // namespace gf::bench
