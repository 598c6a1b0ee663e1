// FakeWire and FakeBus: an in-process stand-in for the fleet's wire, behind the same idl::Bus
// interface as the DDS bus, for deterministic tests of fleet logic (no DDS, no discovery, no
// sleeps). Every bus joined to one FakeWire hears what the others publish.
//
// Delivery is synchronous: Publish hands the message to every other started bus's handler for its
// type before it returns, one delivery at a time for the whole wire (a handler that publishes
// delivers its message at once, nested). Received samples pass the same checks as on the real wire
// (idl/message_checks.h): malformed and stale ones are dropped and counted. Time stamps come from
// the clock the wire was made with. Lose(robot_id) plays a worker's announcement losing liveliness.
// It records the request-keyed instances it wrote and retires them as the DDS bus does
// (idl/written_requests.h), so that tests see what the owner leaves unretired; nothing is kept for
// a bus that joins later (there is no history).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <core/clock.h>
#include <idl/bus.h>
#include <idl/message_checks.h>
#include <idl/written_requests.h>

namespace gf::testing {

class FakeBus;

class FakeWire {
 public:
  explicit FakeWire(const core::Clock& clock) : clock_(clock) {}
  // A new, not yet started bus speaking as `sender_id`; it must not outlive the wire.
  std::unique_ptr<FakeBus> Join(std::string sender_id);
  // Every started bus with a lost-worker handler hears that `robot_id` is gone.
  void Lose(const std::string& robot_id);

 private:
  friend class FakeBus;
  template <typename T>
  void Deliver(const FakeBus& from, const T& m);
  void Leave(const FakeBus* bus);

  const core::Clock& clock_;
  std::recursive_mutex mutex_;  // held for a whole delivery; handlers may publish
  std::vector<FakeBus*> buses_;
  uint64_t writers_ = 0;  // buses ever joined: each is a writer of its own, as on DDS
};

class FakeBus final : public idl::Bus {
 public:
  ~FakeBus() override { wire_.Leave(this); }

  const std::string& sender_id() const override { return sender_; }
  // This bus's samples are stamped `offset_ns` off the wire's clock: a host whose clock is wrong.
  void SkewClock(int64_t offset_ns) { clock_skew_ns_ = offset_ns; }
  // Delivers `m` with the header it carries - its sequence number and stamp too - as a forger on
  // the wire could send it: what fuzzers and hostile tests send that Publish never would.
  template <typename T>
  void Forge(const T& m) {
    std::lock_guard<std::recursive_mutex> lock(wire_.mutex_);
    wire_.Deliver(*this, m);
  }

  void Subscribe(Handler<idl::WorkerAnnouncement> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::JobAssignment> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::JobCancel> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::RobotStatus> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::GuidanceRequest> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::GuidanceAnswer> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::RequestWithdrawal> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::ActionReport> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::JobResult> h) override { Set(std::move(h)); }
  void Subscribe(Handler<idl::PoseSample> h) override { Set(std::move(h)); }
  void OnWorkerLost(std::function<void(const std::string&)> h) override { on_lost_ = std::move(h); }

  void Stop() override {
    std::lock_guard<std::recursive_mutex> lock(wire_.mutex_);  // held for a whole delivery
    started_ = false;
  }
  core::Status Start() override {
    started_ = true;
    return core::Status::Ok();
  }

  core::Status Publish(idl::WorkerAnnouncement m) override { return Send(std::move(m)); }
  core::Status Publish(idl::JobAssignment m) override { return Send(std::move(m)); }
  core::Status Publish(idl::JobCancel m) override { return Send(std::move(m)); }
  core::Status Publish(idl::RobotStatus m) override { return Send(std::move(m)); }
  core::Status Publish(idl::GuidanceRequest m) override { return Send(std::move(m)); }
  core::Status Publish(idl::GuidanceAnswer m) override { return Send(std::move(m)); }
  core::Status Publish(idl::RequestWithdrawal m) override { return Send(std::move(m)); }
  core::Status Publish(idl::ActionReport m) override { return Send(std::move(m)); }
  core::Status Publish(idl::JobResult m) override { return Send(std::move(m)); }
  core::Status Publish(idl::PoseSample m) override { return Send(std::move(m)); }

  void Retire(const std::string& request_id) override { (void)written_.Take(request_id); }
  void RetireFor(const std::string& robot_id) override { (void)written_.TakeFor(robot_id); }
  size_t UnretiredRequests() const override { return written_.size(); }

  // Every other bus on the wire counts as a matched reader: there is no discovery.
  int MatchedReaders(idl::Topic) const override { return 1; }
  bool WaitForReaders(idl::Topic, int, double) const override { return true; }

  idl::BusStats stats() const override {
    std::lock_guard<std::recursive_mutex> lock(wire_.mutex_);  // counted during deliveries
    return stats_;
  }

 private:
  friend class FakeWire;
  FakeBus(FakeWire& wire, std::string sender) : wire_(wire), sender_(std::move(sender)) {}

  template <typename T>
  struct Slot {
    Handler<T> handler;
    idl::SequenceFilter sequence;
  };
  template <typename T>
  Slot<T>& slot() {
    return std::get<Slot<T>>(slots_);
  }
  template <typename T>
  void Set(Handler<T> h) {
    slot<T>().handler = std::move(h);
  }

  // Thread-safe, as the Bus contract says: the sequence number is drawn and the sample delivered
  // under the wire's lock, so two threads publishing at once (two automatic operators) neither
  // race on it nor deliver a lower number after a higher one (which would be dropped as stale).
  template <typename T>
  core::Status Send(T m) {
    std::lock_guard<std::recursive_mutex> lock(wire_.mutex_);
    if (m.header.robot_id.empty()) m.header.robot_id = sender_;
    m.header.seq = ++next_seq_;
    m.header.stamp_ns = wire_.clock_.NowNs() + clock_skew_ns_;
    if constexpr (idl::kKeyedByRequest<T>) written_.Add(m.request_id, m.header.robot_id, 0u);
    wire_.Deliver(*this, m);
    return core::Status::Ok();
  }

  // Called by the wire with its mutex held; `from` stands for the sample's writer.
  template <typename T>
  void Receive(const FakeBus& from, const T& m) {
    Slot<T>& s = slot<T>();
    if (!started_ || !s.handler) return;
    if (!idl::WellFormed(m)) {
      ++stats_.malformed;
      return;
    }
    const uint64_t now_us = static_cast<uint64_t>(wire_.clock_.NowNs() / 1000);
    const uint64_t stamp_us =
        m.header.stamp_ns > 0 ? static_cast<uint64_t>(m.header.stamp_ns / 1000) : 0;
    switch (s.sequence.Check(m.header.robot_id, from.writer_, m.header.seq, stamp_us, now_us)) {
      case idl::SequenceCheck::kAccepted:
        break;
      case idl::SequenceCheck::kStale:
        ++stats_.stale;
        return;
      default:
        ++stats_.ahead;
        return;
    }
    try {
      s.handler(m);
      ++stats_.delivered;
    } catch (...) {
      ++stats_.handler_errors;
    }
  }

  FakeWire& wire_;
  std::string sender_;
  uint64_t writer_ = 0;  // which writer its samples come from (FakeWire::Join)
  bool started_ = false;
  uint64_t next_seq_ = 0;
  int64_t clock_skew_ns_ = 0;
  std::tuple<Slot<idl::WorkerAnnouncement>, Slot<idl::JobAssignment>, Slot<idl::JobCancel>,
             Slot<idl::RobotStatus>, Slot<idl::GuidanceRequest>, Slot<idl::GuidanceAnswer>,
             Slot<idl::RequestWithdrawal>, Slot<idl::ActionReport>, Slot<idl::JobResult>,
             Slot<idl::PoseSample>>
      slots_;
  std::function<void(const std::string&)> on_lost_;
  idl::BusStats stats_;
  idl::WrittenRequests written_;
};

inline std::unique_ptr<FakeBus> FakeWire::Join(std::string sender_id) {
  std::unique_ptr<FakeBus> bus(new FakeBus(*this, std::move(sender_id)));
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  bus->writer_ = ++writers_;
  // Like DdsBus's, which start at the process's start time: a bus joined later counts higher.
  bus->next_seq_ = bus->writer_ << 32;
  buses_.push_back(bus.get());
  return bus;
}

inline void FakeWire::Leave(const FakeBus* bus) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::erase(buses_, bus);
}

template <typename T>
void FakeWire::Deliver(const FakeBus& from, const T& m) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::vector<FakeBus*> targets = buses_;
  for (FakeBus* bus : targets) {
    if (bus != &from) bus->Receive(from, m);
  }
}

inline void FakeWire::Lose(const std::string& robot_id) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::vector<FakeBus*> targets = buses_;
  for (FakeBus* bus : targets) {
    if (bus->started_ && bus->on_lost_) bus->on_lost_(robot_id);
  }
}

}  // namespace gf::testing
