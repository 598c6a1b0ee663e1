#include <map>
#include <mutex>
#include <set>
#include <string_view>
#include <tuple>
#include <utility>

#include <spdlog/spdlog.h>

#include <idl/dds_robot_group.h>
#include <idl/wire_roles.h>

namespace gf::idl {
namespace {

// The participant (a robot-role DdsBus of its own, "group-of-" the first robot: it holds the
// shared readers; its writers write nothing, so it is no robot) and, per topic the orchestrator
// writes, each member's handler by robot id.
class Shared {
 public:
  explicit Shared(std::unique_ptr<Bus> host) : host_(std::move(host)) {}

  Bus& host() { return *host_; }

  core::Status Start() {
    host_->Subscribe([this](const JobAssignment& m) { Dispatch(m); });
    host_->Subscribe([this](const JobCancel& m) { Dispatch(m); });
    host_->Subscribe([this](const GuidanceAnswer& m) { Dispatch(m); });
    return host_->Start();
  }

  template <typename T>
  void Set(const std::string& robot_id, Bus::Handler<T> handler) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::get<Table<T>>(tables_)[robot_id] = std::move(handler);
  }

  // A member leaves: none of its handlers runs after this returns.
  void Forget(const std::string& robot_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::apply([&](auto&... table) { (table.erase(robot_id), ...); }, tables_);
  }

  // Handlers run under the lock, so that Forget waits for a running one; they must not call
  // Set or Forget (the Bus contract: handlers do not block for long).
  template <typename T>
  void Dispatch(const T& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Table<T>& table = std::get<Table<T>>(tables_);
    if (auto it = table.find(m.header.robot_id); it != table.end() && it->second) it->second(m);
  }

  ~Shared() { host_.reset(); }  // its thread runs Dispatch: joined before the tables go

 private:
  template <typename T>
  using Table = std::map<std::string, Bus::Handler<T>>;
  std::unique_ptr<Bus> host_;
  std::mutex mutex_;
  std::tuple<Table<JobAssignment>, Table<JobCancel>, Table<GuidanceAnswer>> tables_;
};

// A robot of the group: it writes through its own writers on the group's participant and reads
// through the group's readers. Destroying it deletes its writers: the robot leaves, alone.
class Member final : public Bus {
 public:
  Member(std::shared_ptr<Shared> shared, std::string id, std::unique_ptr<Bus> own)
      : shared_(std::move(shared)), id_(std::move(id)), own_(std::move(own)) {}
  ~Member() override {
    shared_->Forget(id_);
    own_.reset();  // its writers go before the participant can
  }

  const std::string& sender_id() const override { return id_; }

  void Subscribe(Handler<JobAssignment> h) override { shared_->Set(id_, std::move(h)); }
  void Subscribe(Handler<JobCancel> h) override { shared_->Set(id_, std::move(h)); }
  void Subscribe(Handler<GuidanceAnswer> h) override { shared_->Set(id_, std::move(h)); }
  void Subscribe(Handler<WorkerAnnouncement>) override {
    Refuse(TopicName(Topic::kWorkerAnnouncement));
  }
  void Subscribe(Handler<RobotStatus>) override { Refuse(TopicName(Topic::kRobotStatus)); }
  void Subscribe(Handler<GuidanceRequest>) override { Refuse(TopicName(Topic::kGuidanceRequest)); }
  void Subscribe(Handler<RequestWithdrawal>) override {
    Refuse(TopicName(Topic::kRequestWithdrawal));
  }
  void Subscribe(Handler<ActionReport>) override { Refuse(TopicName(Topic::kActionReport)); }
  void Subscribe(Handler<JobResult>) override { Refuse(TopicName(Topic::kJobResult)); }
  void Subscribe(Handler<PoseSample>) override { Refuse(TopicName(Topic::kPoseSample)); }
  void OnWorkerLost(std::function<void(const std::string&)>) override { Refuse("worker losses"); }
  core::Status Start() override { return core::Status::Ok(); }
  void Stop() override { shared_->Forget(id_); }  // its handlers only: the group reads on

  core::Status Publish(WorkerAnnouncement m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(JobAssignment m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(JobCancel m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(RobotStatus m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(GuidanceRequest m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(GuidanceAnswer m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(RequestWithdrawal m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(ActionReport m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(JobResult m) override { return writer().Publish(std::move(m)); }
  core::Status Publish(PoseSample m) override { return writer().Publish(std::move(m)); }

  void Retire(const std::string& request_id) override { writer().Retire(request_id); }
  void RetireFor(const std::string& robot_id) override { writer().RetireFor(robot_id); }
  size_t UnretiredRequests() const override { return writer().UnretiredRequests(); }

  int MatchedReaders(Topic topic) const override { return writer().MatchedReaders(topic); }
  bool WaitForReaders(Topic topic, int count, double timeout_s) const override {
    return writer().WaitForReaders(topic, count, timeout_s);
  }
  BusStats stats() const override { return shared_->host().stats(); }

 private:
  Bus& writer() const { return *own_; }
  void Refuse(std::string_view what) const {
    spdlog::error(
        "robot {} of a robot group reads only what the orchestrator writes: its "
        "subscription to {} is ignored",
        id_, what);
  }

  std::shared_ptr<Shared> shared_;
  std::string id_;
  std::unique_ptr<Bus> own_;
};

}  // namespace

core::Result<std::vector<std::unique_ptr<Bus>>> CreateRobotGroup(
    const DdsOptions& options, const std::vector<std::string>& robot_ids) {
  if (robot_ids.empty()) return core::Status::Error("a robot group needs at least one robot");
  if (std::set<std::string>(robot_ids.begin(), robot_ids.end()).size() != robot_ids.size())
    return core::Status::Error("a robot group names a robot twice");
  auto host = DdsBus::Create(options, WireRole::kRobot, "group-of-" + robot_ids.front());
  if (!host.ok()) return host.status();
  auto shared = std::make_shared<Shared>(std::move(host).value());
  if (core::Status s = shared->Start(); !s.ok()) return s;
  std::vector<std::unique_ptr<Bus>> members;
  for (size_t i = 0; i < robot_ids.size(); ++i) {
    auto own = DdsBus::CreateSharing(shared->host(), robot_ids[i]);
    if (!own.ok()) return own.status();
    members.push_back(std::make_unique<Member>(shared, robot_ids[i], std::move(own).value()));
  }
  return members;
}

}  // namespace gf::idl
