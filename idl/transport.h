// Bus: this process's place on the fleet's DDS domain - one participant, a writer for every topic,
// readers for the topics it subscribes to, and one receive thread that hands validated samples to
// handlers. The only DDS code in guidefleet is behind this header (idl/transport.cc).
//
// Loopback only by default: the domain is created with a built-in configuration that pins every
// participant to the loopback interface with multicast off (LoopbackConfigXml). A fleet that spans
// machines passes its own Cyclone DDS configuration file instead (DdsOptions::config_file).
//
// Receiving: handlers run on the receive thread, one at a time, in arrival order; they must not
// block for long. Samples that are malformed (no robot id, non-finite numbers), stale or duplicate
// (sequence number not above the last one seen from that robot on that topic) are dropped, counted
// and logged, never handed on. A handler that throws is logged and the sample dropped. The
// "worker lost" handler fires when a worker's announcement writer loses liveliness (lease 1 s) or
// disappears: that is how a dead worker is noticed.
//
// Publishing is thread-safe; Publish fills in the sequence number and timestamp and, when empty,
// the robot id with this Bus's sender id.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <core/status.h>
#include <idl/messages.h>

namespace gf::idl {

struct DdsOptions {
  uint32_t domain_id = 0;
  std::string config_file;  // empty: the built-in loopback-only configuration
};

// The built-in configuration: loopback interface, no multicast, unicast discovery to 127.0.0.1,
// up to 120 participants on the host.
std::string LoopbackConfigXml();

enum class Topic {
  kWorkerAnnouncement,
  kJobAssignment,
  kJobCancel,
  kRobotStatus,
  kGuidanceRequest,
  kGuidanceAnswer,
  kRequestWithdrawal,
  kActionReport,
  kJobResult,
  kPoseSample,
};

struct BusStats {
  uint64_t delivered = 0;
  uint64_t stale = 0;      // sequence number not above the last seen
  uint64_t malformed = 0;  // failed validation
  uint64_t handler_errors = 0;
};

class Bus {
 public:
  template <typename T>
  using Handler = std::function<void(const T&)>;

  static core::Result<std::unique_ptr<Bus>> Create(const DdsOptions& options,
                                                   std::string sender_id);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& sender_id() const;

  // Register handlers before Start(); each creates a reader for its topic.
  void Subscribe(Handler<WorkerAnnouncement> handler);
  void Subscribe(Handler<JobAssignment> handler);
  void Subscribe(Handler<JobCancel> handler);
  void Subscribe(Handler<RobotStatus> handler);
  void Subscribe(Handler<GuidanceRequest> handler);
  void Subscribe(Handler<GuidanceAnswer> handler);
  void Subscribe(Handler<RequestWithdrawal> handler);
  void Subscribe(Handler<ActionReport> handler);
  void Subscribe(Handler<JobResult> handler);
  void Subscribe(Handler<PoseSample> handler);
  // Requires a WorkerAnnouncement subscription.
  void OnWorkerLost(std::function<void(const std::string& robot_id)> handler);

  core::Status Start();

  core::Status Publish(WorkerAnnouncement m);
  core::Status Publish(JobAssignment m);
  core::Status Publish(JobCancel m);
  core::Status Publish(RobotStatus m);
  core::Status Publish(GuidanceRequest m);
  core::Status Publish(GuidanceAnswer m);
  core::Status Publish(RequestWithdrawal m);
  core::Status Publish(ActionReport m);
  core::Status Publish(JobResult m);
  core::Status Publish(PoseSample m);

  // Readers matched by this process's writer for `topic` (discovery progress).
  int MatchedReaders(Topic topic) const;
  // Waits until the writer for `topic` has at least `count` matched readers; false on timeout.
  bool WaitForReaders(Topic topic, int count, double timeout_s) const;

  BusStats stats() const;

  struct Impl;

 private:
  explicit Bus(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Nanoseconds since the Unix epoch.
int64_t NowNs();

}  // namespace gf::idl
