// The jobs file `guidefleet submit --jobs FILE` reads: a JSON list of jobs,
//   [{"scene": "FILE or builtin:NAME", "guidance": "operator", "planner": "rrt",
//     "time_limit_s": 300, "push_time_limit_s": 10, "budget_clock": "wall", "physics": "fast",
//     "seed": 1}, ...]
// Fields other than "scene" default to the command line's. Relative scenes resolve against the
// file's folder. Anything else (not a list, a job without a scene, a name not in its table, a time
// limit that is not a positive finite number, a field of the wrong type) is refused with where
// and why; nothing is submitted from a file with one bad job.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <core/status.h>
#include <orchestrator/job_order.h>

namespace gf::orchestrator {

// One job to submit: a scene (a file or builtin:NAME) and what to run it with.
struct Submission {
  std::string scene;
  JobSettings settings;
  uint64_t seed = 1;
};

// `origin` names the text in messages (the file's path).
core::Result<std::vector<Submission>> ParseJobsFile(const std::string& text,
                                                    const std::string& origin,
                                                    const std::filesystem::path& base_dir,
                                                    const Submission& defaults);
core::Result<std::vector<Submission>> ReadJobsFile(const std::string& path,
                                                   const Submission& defaults);

}  // namespace gf::orchestrator
