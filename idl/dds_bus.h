// DdsBus: the Bus (idl/bus.h) over Cyclone DDS - one participant, a writer for every topic,
// readers for the topics it subscribes to, and one receive thread that hands validated samples to
// handlers. The only DDS code of the fleet's wire is behind this header (idl/dds_bus.cc).
//
// Loopback only by default: the domain is created with a built-in configuration that pins every
// participant to the loopback interface with multicast off (LoopbackConfigXml). A fleet that spans
// machines passes its own Cyclone DDS configuration file instead (DdsOptions::config_file).
//
// Receiving: handlers run on the receive thread. Samples that are malformed (no robot id,
// non-finite numbers), stale or duplicate (sequence number not above the last one seen from that
// robot on that topic), or sent by a writer that does not speak for the robot the sample names
// (not in its partition, idl/wire_roles.h) are dropped, counted and logged, never handed on. A
// handler that throws is logged and the sample dropped. "Worker lost" fires when a worker's
// announcement writer loses liveliness (lease 1 s) or disappears. Time stamps are
// core::UnixTimeNs().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <core/dds_security_files.h>
#include <core/status.h>
#include <idl/bus.h>
#include <idl/wire_roles.h>

namespace gf::idl {

// DDS Security (Cyclone DDS's built-in plugins): the files of one participant, as `guidefleet
// security init` lays them out (security/keystore.h). All empty: an unsecured participant.
using DdsSecurity = core::DdsSecurityFiles;

struct DdsOptions {
  uint32_t domain_id = 0;
  std::string config_file;    // empty: the built-in loopback-only configuration
  DdsSecurity security = {};  // off unless its files are given
};

// The built-in configuration: loopback interface, no multicast, unicast discovery to 127.0.0.1,
// up to 120 participants on the host, each announced every 5 s (Cyclone's default is 30 s: one lost
// announcement could keep a new participant from an existing one that long).
std::string LoopbackConfigXml();

class DdsBus final : public Bus {
 public:
  // A participant on `options`' domain speaking as `sender_id` in `role`, not yet started. It has
  // writers for the topics its role writes (idl/wire_roles.h), in its role's partition; Publish on
  // another topic is refused. A robot's sender id must be a robot id (RobotIdOk).
  static core::Result<std::unique_ptr<Bus>> Create(const DdsOptions& options, WireRole role,
                                                   std::string sender_id);
  // Writers only, for robot `sender_id`, on `host`'s participant (a robot's own DdsBus): it
  // publishes and retires as `sender_id`, its writers in that robot's partition, and reads
  // nothing (its subscriptions are ignored, with an error logged; Start does nothing). Destroying
  // it deletes its writers, as a worker's exit would (its announcement goes NOT_ALIVE). `host`
  // must outlive it. Many robots behind one participant: idl/dds_robot_group.h.
  static core::Result<std::unique_ptr<Bus>> CreateSharing(const Bus& host, std::string sender_id);
  ~DdsBus() override;
  DdsBus(const DdsBus&) = delete;
  DdsBus& operator=(const DdsBus&) = delete;

  const std::string& sender_id() const override;

  void Subscribe(Handler<WorkerAnnouncement> handler) override;
  void Subscribe(Handler<JobAssignment> handler) override;
  void Subscribe(Handler<JobCancel> handler) override;
  void Subscribe(Handler<RobotStatus> handler) override;
  void Subscribe(Handler<GuidanceRequest> handler) override;
  void Subscribe(Handler<GuidanceAnswer> handler) override;
  void Subscribe(Handler<RequestWithdrawal> handler) override;
  void Subscribe(Handler<ActionReport> handler) override;
  void Subscribe(Handler<JobResult> handler) override;
  void Subscribe(Handler<PoseSample> handler) override;
  void OnWorkerLost(std::function<void(const std::string& robot_id)> handler) override;

  core::Status Start() override;
  void Stop() override;

  core::Status Publish(WorkerAnnouncement m) override;
  core::Status Publish(JobAssignment m) override;
  core::Status Publish(JobCancel m) override;
  core::Status Publish(RobotStatus m) override;
  core::Status Publish(GuidanceRequest m) override;
  core::Status Publish(GuidanceAnswer m) override;
  core::Status Publish(RequestWithdrawal m) override;
  core::Status Publish(ActionReport m) override;
  core::Status Publish(JobResult m) override;
  core::Status Publish(PoseSample m) override;

  void Retire(const std::string& request_id) override;
  void RetireFor(const std::string& robot_id) override;
  size_t UnretiredRequests() const override;

  int MatchedReaders(Topic topic) const override;
  bool WaitForReaders(Topic topic, int count, double timeout_s) const override;

  BusStats stats() const override;

  struct Impl;

 private:
  explicit DdsBus(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gf::idl
