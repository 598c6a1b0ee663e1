#include <spdlog/spdlog.h>

#include <orchestrator/dispatcher.h>

namespace gf::orchestrator {

void Dispatcher::Step(double timeout_s) {
  for (const std::string& robot : fleet_.IdleWorkers()) {
    if (pending_.empty()) break;
    if (running_.count(robot) != 0) continue;
    Dispatch d = std::move(pending_.front());
    pending_.pop_front();
    if (core::Status s = fleet_.Assign(d.order, robot); !s.ok()) {
      spdlog::warn("cannot assign {} to {}: {}", d.job.id, robot, s.message());
      pending_.push_front(std::move(d));
      continue;
    }
    ++d.job.attempts;
    d.job.status = "running";
    ledger_.MarkRunning(d.job, robot);
    progress_("started " + d.job.id + " on " + robot);
    running_.emplace(robot, std::move(d));
  }
  const auto event = fleet_.NextEvent(timeout_s);
  if (!event) return;
  if (const auto* finished = std::get_if<JobFinished>(&*event)) {
    auto it = running_.find(finished->robot_id);
    if (it == running_.end() || it->second.job.id != finished->job_id) return;
    Dispatch& d = it->second;
    // Operator-guided jobs count the operators' claim-to-answer time as their guidance time.
    const bool by_operator = d.order.settings.guidance == core::JobGuidance::kOperator;
    if (core::Status s = ledger_.MarkDone(
            d.job, finished->robot_id, finished->result_json,
            by_operator ? std::optional<double>(finished->operator_time_s) : std::nullopt);
        !s.ok()) {
      // A result that cannot be recorded (malformed, or the database refused it): the job is
      // interrupted with the reason, so that the ledger stays true and --resume runs it again.
      spdlog::error("{}", s.message());
      d.job.status = "interrupted";
      ledger_.MarkInterrupted(d.job, finished->robot_id, s.message());
      ++interrupted_;
      running_.erase(it);
      return;
    }
    ++done_;
    progress_("finished " + d.job.id + " on " + finished->robot_id);
    running_.erase(it);
  } else if (const auto* lost = std::get_if<WorkerLost>(&*event)) {
    auto it = running_.find(lost->robot_id);
    if (it == running_.end()) return;
    Dispatch d = std::move(it->second);
    running_.erase(it);
    d.job.status = rerun_on_loss_ ? "pending" : "interrupted";
    ledger_.MarkInterrupted(d.job, lost->robot_id, "worker " + lost->robot_id + " lost");
    ++interrupted_;
    progress_("worker " + lost->robot_id + " lost while running " + d.job.id +
              (rerun_on_loss_ ? "; it will run again" : ""));
    if (rerun_on_loss_) pending_.push_front(std::move(d));
  } else if (const auto* returned = std::get_if<JobReturned>(&*event)) {
    auto it = running_.find(returned->robot_id);
    if (it == running_.end() || it->second.job.id != returned->job_id) return;
    Dispatch d = std::move(it->second);
    running_.erase(it);
    // Never started, so never interrupted: recorded with the reason, and first to run again.
    d.job.status = "pending";
    ledger_.MarkInterrupted(d.job, returned->robot_id, returned->reason);
    progress_(d.job.id + " back to the jobs to run: " + returned->reason);
    pending_.push_front(std::move(d));
  }
}

void Dispatcher::CancelAll(const std::string& reason) {
  for (auto& [robot, d] : running_) {
    fleet_.Cancel(d.job.id, robot, reason);
    d.job.status = "interrupted";
    ledger_.MarkInterrupted(d.job, robot, reason);
    ++interrupted_;
  }
  running_.clear();
}

}  // namespace gf::orchestrator
