// The figures of Papallas & Dogar, ICRA 2020, that `guidefleet report --paper` sets ours beside
// (../shared/docs/paper.md has them with their context). The paper's runs: its own randomized
// scenes S1-S10 (10 runs each) and 20 more for Table II, a 300 s wall-clock T_overall, an Intel
// i7-4790, and a person at the terminal.
#pragma once

#include <string_view>

namespace gf::reports::paper {

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
};

// Fig. 6: success over S1-S10, 100 runs a method.
struct Success {
  std::string_view method;  // the paper's name
  int successes = 0;
  int runs = 0;
};
inline constexpr Success kFig6[] = {
    {"GRTC-HITL", 72, 100}, {"KPIECE", 28, 100},   {"GRTC-Heuristic", 14, 100},
    {"RRT", 11, 100},       {"GRTC-NAMO", 0, 100},  // "failed in every case"; the paper gives no
                                                    // run count for it
};

// Table I: guidance per run, mean (sd).
struct Guidance {
  std::string_view method;
  MeanSd proposed, successful, guidance_s;
};
inline constexpr Guidance kTable1[] = {
    {"GRTC-HITL", {4.9, 3.3}, {3.1, 1.0}, {13.6, 10.0}},
    {"GRTC-Heuristic", {88.4, 58.2}, {3.0, 1.4}, {124.3, 81.7}},
};

// Table II: one operator guiding four robots at once (10 runs of four: 40 robot runs) against
// the same 20 scenes guided one at a time (40 runs); success 60% and 70%.
struct Parallel {
  MeanSd guidance_s, planning_s, idle_s;
  int successes = 0;
  int runs = 0;
};
inline constexpr Parallel kTable2Parallel{{21.1, 28.0}, {139.7, 117.9}, {14.8, 9.4}, 24, 40};
inline constexpr Parallel kTable2Individual{{13.0, 14.4}, {122.8, 120.0}, {0.0, 0.0}, 28, 40};
inline constexpr int kTable2Robots = 4;

}  // namespace gf::reports::paper
