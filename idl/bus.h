// Bus: a process's place on the fleet's wire, as a seam. It publishes the wire messages
// (idl/messages.h) and hands received ones to handlers. The real one is DdsBus (idl/dds_bus.h,
// Cyclone DDS); tests of fleet logic use an in-process fake (tests/support/fake_bus.h), so that
// routing, expiry and recording can be tested without DDS or sleeps.
//
// Contract, for every implementation:
// - Handlers are registered before Start(); they run one at a time, in arrival order, on a thread
//   the bus chooses (the DDS bus: its receive thread; the fake: the publisher's), and must not
//   block for long. Only validated samples reach them; what a bus drops it counts in stats().
// - The "worker lost" handler fires when a worker's announcement stops being live (it died, or
//   its host went away). It requires a WorkerAnnouncement subscription.
// - Publish is thread-safe; it fills in the sequence number and time stamp and, when empty, the
//   robot id with this bus's sender id.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <core/status.h>
#include <idl/messages.h>

namespace gf::idl {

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
  uint64_t ahead = 0;          // sequence number implausibly far ahead, or one sender too many
  uint64_t misattributed = 0;  // from a writer that does not speak for the robot it names
};

class Bus {
 public:
  template <typename T>
  using Handler = std::function<void(const T&)>;

  virtual ~Bus() = default;

  virtual const std::string& sender_id() const = 0;

  virtual void Subscribe(Handler<WorkerAnnouncement> handler) = 0;
  virtual void Subscribe(Handler<JobAssignment> handler) = 0;
  virtual void Subscribe(Handler<JobCancel> handler) = 0;
  virtual void Subscribe(Handler<RobotStatus> handler) = 0;
  virtual void Subscribe(Handler<GuidanceRequest> handler) = 0;
  virtual void Subscribe(Handler<GuidanceAnswer> handler) = 0;
  virtual void Subscribe(Handler<RequestWithdrawal> handler) = 0;
  virtual void Subscribe(Handler<ActionReport> handler) = 0;
  virtual void Subscribe(Handler<JobResult> handler) = 0;
  virtual void Subscribe(Handler<PoseSample> handler) = 0;
  virtual void OnWorkerLost(std::function<void(const std::string& robot_id)> handler) = 0;

  virtual core::Status Start() = 0;
  // Stops delivering: once it returns no handler runs, or will (it waits for one that is
  // running), while the bus itself, and Publish and Retire on it, stay usable until it is
  // destroyed. For an owner whose handlers use the bus and its other members: it stops the bus
  // before anything goes. Must not be called from a handler. Destroying a bus stops it.
  virtual void Stop() = 0;

  virtual core::Status Publish(WorkerAnnouncement m) = 0;
  virtual core::Status Publish(JobAssignment m) = 0;
  virtual core::Status Publish(JobCancel m) = 0;
  virtual core::Status Publish(RobotStatus m) = 0;
  virtual core::Status Publish(GuidanceRequest m) = 0;
  virtual core::Status Publish(GuidanceAnswer m) = 0;
  virtual core::Status Publish(RequestWithdrawal m) = 0;
  virtual core::Status Publish(ActionReport m) = 0;
  virtual core::Status Publish(JobResult m) = 0;
  virtual core::Status Publish(PoseSample m) = 0;

  // Requests, answers and withdrawals are about one request each: each open request is an
  // instance of its own (keyed by its robot and a slot the writing bus lends it, docs/wire.md),
  // which the writer's history keeps for readers that match later (a restarted orchestrator) and
  // readers keep too, until the writer unregisters it. Retire(id) unregisters
  // the instances this bus wrote for request `id`; RetireFor(robot) those of every request about
  // `robot`. What was written before is still delivered to the readers matched now; a reader
  // matched later no longer receives it. Ids this bus did not write, or retired already, are
  // ignored. The owner retires a request once its other side has it (docs/wire.md, "Instances").
  virtual void Retire(const std::string& request_id) = 0;
  virtual void RetireFor(const std::string& robot_id) = 0;
  // Requests this bus wrote on and has not retired (bounded by what its owner leaves open).
  virtual size_t UnretiredRequests() const = 0;

  // Readers matched by this process's writer for `topic` (discovery progress).
  virtual int MatchedReaders(Topic topic) const = 0;
  // Waits until the writer for `topic` has at least `count` matched readers; false on timeout.
  virtual bool WaitForReaders(Topic topic, int count, double timeout_s) const = 0;

  virtual BusStats stats() const = 0;
};

}  // namespace gf::idl
