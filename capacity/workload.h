// Workload: what a fleet's robots and operators do, as the samples the capacity simulation draws
// from (docs/capacity.md). A robot's run is a script: it works (plans and executes) for work_s[0],
// asks its operator, waits for the answer, works for work_s[1], ... and after the last answer works
// for work_s.back() and ends, successfully or not. An operator's answer takes a decision time
// (claim to answer) after a pickup time (from the moment an operator was free and a request was
// waiting to the claim: noticing it, switching to it).
//
// From a database, every finished run of the selection gives one script, with the instants the
// robot recorded (docs/schema.md):
//   work before request 1  = request 1 created - job assigned
//   work before request i  = request i created - request i-1 delivered (else answered)
//   work after the last    = job finished - last request delivered
// and every answered request gives a decision time (answered - claimed) and a pickup time (claimed
// - the later of its creation and its operator's previous answer). Requests that ended without an
// answer (withdrawn, expired) are not guidance: their wait is counted as work. Look-ahead requests
// overlap the robot's work; the model does not: it is the paper's ask-and-wait Guided-RTC.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <analytics/run_reader.h>
#include <core/status.h>

namespace gf::capacity {

struct RunScript {
  std::vector<double> work_s;  // one more than the requests the run makes; never empty
  bool success = false;
};

struct Workload {
  std::string source;  // where the samples come from, for every printout
  std::vector<RunScript> runs;
  std::vector<double> decision_s;
  std::vector<double> pickup_s;
  int unanswered_requests = 0;  // withdrawn or expired: folded into the work
};

// The figures of Olsen & Wood (CHI 2004) over a workload: neglect time (what a robot does without
// its operator, per interaction), interaction time (the operator's time per request: pickup and
// decision) and their fan-out (NT + IT) / IT, the number of such robots one operator could keep
// busy if requests never collided.
struct WorkloadSummary {
  int runs = 0;
  double requests_per_run = 0.0;
  double work_per_run_s = 0.0;
  double neglect_s = 0.0;
  double interaction_s = 0.0;
  double fan_out = 0.0;
  double success_rate = 0.0;
};

WorkloadSummary Summarize(const Workload& workload);

// The scripts and operator times of `runs` (each with its job's requests among `requests`). Refuses
// a selection with no usable run.
core::Result<Workload> WorkloadFromRecords(
    const std::vector<analytics::RunRecord>& runs,
    const std::vector<analytics::RequestTimesRecord>& requests, std::string source);

// The stated model, for a fleet with no recorded runs yet, from the paper's individually guided
// runs (Papallas & Dogar 2020, Tables I and II): 4.9 proposed actions a run, 122.8 s of planning a
// run, 2.8 s a decision (13.6 s of guidance over 4.9 actions), 70% success. Assumptions, not
// measurements: the number of requests is 1 + Poisson(3.9); the work between requests is
// exponential with mean 122.8 / 5.9 s; decisions are log-normal (mean 2.8 s, sd 2.0 s, the
// synthetic operator's); pickup is 0.5 s. `seed` draws `runs` scripts and as many decisions.
Workload StatedWorkload(uint64_t seed, int runs = 400);

}  // namespace gf::capacity
