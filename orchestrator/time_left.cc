#include <algorithm>
#include <cmath>

#include <orchestrator/time_left.h>

namespace gf::orchestrator {

double EstimateTimeLeft(const std::vector<RunningJob>& running, int waiting, int finished,
                        int workers, double elapsed_s, double time_limit_s) {
  double running_left = 0.0;
  for (const RunningJob& j : running) running_left = std::max(running_left, j.budget_s - j.used_s);
  if (waiting <= 0) return running_left;
  const int lanes = std::max(workers, 1);
  const double per_job =
      finished > 0 ? std::min(elapsed_s * lanes / finished, time_limit_s) : time_limit_s;
  const double waves = std::ceil(static_cast<double>(waiting) / lanes);
  return running_left + waves * per_job;
}

}  // namespace gf::orchestrator
