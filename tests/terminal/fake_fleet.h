// FakeFleet: the terminal's two seams (OperatorClient, FleetView) over a real OperatorQueue, for
// tests of the terminal without DDS or workers. Records what the terminal asked of it.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include <operator_queue/operator_queue.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/operator_client.h>
#include <orchestrator/robot_listing.h>

namespace gf::terminal {

class FakeFleet : public orchestrator::OperatorClient, public orchestrator::FleetView {
 public:
  int64_t now_ns = 1'000'000'000'000;

  void AddRequest(operator_queue::Request r) {
    std::lock_guard<std::mutex> lock(mutex_);
    (void)queue_.Add(std::move(r));
    Bump();
  }
  void SetRobots(std::vector<orchestrator::RobotView> robots) {
    std::lock_guard<std::mutex> lock(mutex_);
    robots_ = std::move(robots);
    ++version_.fleet;
    changed_.notify_all();
  }
  std::vector<std::string> drawn() {
    std::lock_guard<std::mutex> lock(mutex_);
    return drawn_;
  }
  std::vector<orchestrator::OperatorAnswer> answers() {
    std::lock_guard<std::mutex> lock(mutex_);
    return answers_;
  }
  // Who gave each of answers().
  std::vector<std::string> answered_by() {
    std::lock_guard<std::mutex> lock(mutex_);
    return answered_by_;
  }

  std::optional<operator_queue::Request> NextRequest(const std::string&, double) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.Head(now_ns);
  }
  operator_queue::QueueView Queue(const operator_queue::QueueQuery& query) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.View(now_ns, query);
  }
  void MarkDrawn(const std::string& id, const std::string&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    drawn_.push_back(id);
  }
  core::Status Claim(const std::string& id, const std::string& op) override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto r = queue_.Claim(id, op, now_ns);
    Bump();
    return r.status();
  }
  core::Status Defer(const std::string& id, const std::string& op) override {
    std::lock_guard<std::mutex> lock(mutex_);
    Bump();
    return queue_.Defer(id, op, now_ns);
  }
  core::Status GiveBack(const std::string& id, const std::string& op) override {
    std::lock_guard<std::mutex> lock(mutex_);
    Bump();
    return queue_.GiveBack(id, op, now_ns);
  }
  core::Status Answer(const std::string& id, const std::string& op,
                      const orchestrator::OperatorAnswer& a) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!a.reach && a.object == "goal") return core::Status::Error("'goal' is the goal");
    (void)queue_.Claim(id, op, now_ns);
    auto r = queue_.Answer(id, op, now_ns);
    if (r.ok()) {
      answers_.push_back(a);
      answered_by_.push_back(op);
    }
    Bump();
    return r.status();
  }
  bool IsOpen(const std::string& id) override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto r = queue_.Find(id);
    return r && r->open();
  }
  core::Status SetPolicy(const std::string& name) override {
    auto p = operator_queue::ParsePolicy(name);
    if (!p) return core::Status::Error("unknown queue policy '" + name + "'");
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.SetPolicy(*p);
    ++policy_changes_;
    Bump();
    return core::Status::Ok();
  }
  // How many times SetPolicy was carried out.
  int policy_changes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return policy_changes_;
  }
  std::string policy() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::string(operator_queue::PolicyName(queue_.policy()));
  }
  std::vector<orchestrator::RobotView> Robots() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return robots_;
  }
  // As the Fleet pages its robots (orchestrator/robot_listing.h), over the robots set here.
  orchestrator::RobotPage Page(const orchestrator::RobotQuery& query) override {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<orchestrator::WorkerInfo> workers;
    for (const auto& r : robots_) workers.push_back(r.worker);
    const orchestrator::ListedPage listed = orchestrator::ListPage(workers, query);
    orchestrator::RobotPage page{listed.summary, listed.matching, listed.first, {}};
    for (size_t i : listed.robots) page.robots.push_back(robots_[i]);
    ++pages_;
    return page;
  }
  // How many pages the terminal asked for.
  int pages() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pages_;
  }
  orchestrator::FleetVersion WaitForChange(const orchestrator::FleetVersion& seen,
                                           double timeout_s) override {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                      [&] { return !(version_ == seen); });
    return version_;
  }

 private:
  void Bump() {
    ++version_.queue;
    changed_.notify_all();
  }
  std::mutex mutex_;
  std::condition_variable changed_;
  operator_queue::OperatorQueue queue_;
  std::vector<orchestrator::RobotView> robots_;
  std::vector<std::string> drawn_;
  std::vector<orchestrator::OperatorAnswer> answers_;
  std::vector<std::string> answered_by_;
  int policy_changes_ = 0;
  int pages_ = 0;
  orchestrator::FleetVersion version_;
};

inline operator_queue::Request MakeRequest(const std::string& id, const std::string& robot,
                                           int64_t created_ns) {
  operator_queue::Request r;
  r.request_id = id;
  r.robot_id = robot;
  r.job_id = "job-" + robot;
  r.created_ns = created_ns;
  r.time_left_s = 100.0;
  r.observation_json = R"({"scene": {"name": "s"}, "objects": []})";
  return r;
}

}  // namespace gf::terminal
