// What makes a received wire message acceptable, shared by every Bus (idl/bus.h) so that the real
// DDS bus and the tests' fake drop the same samples.
// - WellFormed: the header has a robot id (RobotIdOk) and a sequence number; the JSON documents
//   it carries (a scene, an observation, an action, a result) are within JsonShapeOk's bounds;
//   ids the message carries are present and bounded (an optional id, when set, too); every other
//   string is valid UTF-8 (what arrives is shown in pages and written as JSON) and at most
//   kMaxTextLength bytes, a pose sample at most kMaxPoseObjects objects; its numbers are finite;
//   the fields that give it meaning are set (a job's time limits positive, an answer's object for a
//   push, pose pairs). Enums carried by name are checked by the bus that decodes them.
// - SequenceFilter: per robot and writer, a sample whose sequence number is not above the last
//   accepted one is stale or a duplicate; one implausibly far ahead of its sender's clock is
//   refused without being remembered.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <idl/messages.h>

namespace gf::idl {

inline constexpr size_t kMaxIdLength = 256;
// A short text on the wire (a backend, a phase, a fault, a reason, an object's name, ...): what
// every page is sent. The longest honest one is a reason of a few hundred bytes.
inline constexpr size_t kMaxTextLength = 1024;
// Objects in one pose sample: as many as a scene may have (sim/scene_check.cc).
inline constexpr size_t kMaxPoseObjects = 2000;

// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool ValidUtf8(std::string_view text);

// `text` (valid UTF-8) cut to at most `max_bytes` on a character's boundary, ending "..." when
// cut: how a sender fits a text it builds from many parts (a fault naming every stale object)
// into kMaxTextLength.
std::string Clipped(std::string_view text, size_t max_bytes = kMaxTextLength);

// `text` for a log line, whatever it holds: printable ASCII as it is, every other byte (and the
// backslash) as \xHH, at most about `max_bytes` long. For what a sample that failed the checks
// said about itself.
std::string Printable(std::string_view text, size_t max_bytes = 80);

// The bounds of a JSON document carried in a wire message (scene, observation, action, result):
// at most kMaxJsonBytes long and nested at most kMaxJsonDepth deep (arrays and objects, counted
// outside strings; the text is not otherwise parsed here). What the receivers do with such
// documents - parse, copy, dump into the terminal's snapshots - recurses per level: a sample 200 KB
// deep would exhaust a thread's stack.
inline constexpr size_t kMaxJsonBytes = 4u << 20;  // 4 MiB: a result record is tens of KB
inline constexpr int kMaxJsonDepth = 64;
bool JsonShapeOk(std::string_view text);

// A robot id: non-empty, at most kMaxIdLength bytes of UTF-8, no control characters and none of
// the characters that make a DDS partition name a pattern (* ? [ ] \), since a robot's writers
// are in partition "robots/ID" (idl/wire_roles.h).
bool RobotIdOk(std::string_view id);

bool WellFormed(const WorkerAnnouncement& m);
bool WellFormed(const JobAssignment& m);
bool WellFormed(const JobCancel& m);
bool WellFormed(const RobotStatus& m);
bool WellFormed(const GuidanceRequest& m);
bool WellFormed(const GuidanceAnswer& m);
bool WellFormed(const RequestWithdrawal& m);
bool WellFormed(const ActionReport& m);
bool WellFormed(const JobResult& m);
bool WellFormed(const PoseSample& m);

// What SequenceFilter made of a sample's sequence number.
enum class SequenceCheck {
  kAccepted,
  kStale,        // not above the last accepted from its sender: stale or a duplicate
  kTooFarAhead,  // implausibly far ahead of its sender's clock: forged (UINT64_MAX)
  kTooManySenders,
};

// Sequence numbers are their sender's start time in microseconds since the epoch plus its count
// of samples (DdsBus), so an honest one is never ahead of its sender's clock. The filter measures
// each sender's clock offset from what it accepts (the largest stamp - receiver's clock seen: a
// sample's delay, or its age when it was kept in a writer's history, only lowers the difference)
// and refuses a sequence number more than kMaxSequenceLeadUs ahead of the receiver's clock plus
// that offset (a sender behind counts as on time), without remembering it: a forged UINT64_MAX
// cannot make every later sample of its robot look stale, and hosts whose clocks disagree, even by
// hours, are heard. A sample whose stamp is more than kMaxClockOffsetUs from the receiver's clock
// is refused too (no honest clock is a day wrong).
inline constexpr uint64_t kMaxSequenceLeadUs = 10ull * 60 * 1'000'000;  // 10 minutes
inline constexpr int64_t kMaxClockOffsetUs = 24ll * 3600 * 1'000'000;   // a day
// Robots remembered at most; samples from further ones are refused (a flood of made-up ids
// cannot grow the filter without bound).
inline constexpr size_t kMaxSenders = 4096;
// Writers remembered per robot: a robot's samples come from one writer a topic, a new one each
// time its process starts; a new writer beyond these replaces the one heard least recently.
inline constexpr size_t kMaxWritersPerRobot = 4;

// One per topic and receiver. Not thread-safe. Sequence numbers are held per robot and per writer
// (the DDS bus passes the writer's instance handle): DDS delivers each writer's samples in order,
// and a second writer speaking for a robot - a forger on a domain without DDS Security - spoils
// only its own stream: its sample a few minutes ahead (within the lead) does not make the robot's
// real samples stale.
class SequenceFilter {
 public:
  // `seq` and `stamp_us` as the sample carries them (its stamp in microseconds since the epoch on
  // the sender's clock), `now_us` the receiver's clock, `writer` the writer it came from. Accepted
  // (and remembered) when the stamp is within a day of `now_us`, and `seq` is above the last
  // accepted from that writer for `robot_id` and at most kMaxSequenceLeadUs ahead of `now_us`
  // plus the writer's measured offset (when it is ahead).
  SequenceCheck Check(const std::string& robot_id, uint64_t writer, uint64_t seq, uint64_t stamp_us,
                      uint64_t now_us) {
    const int64_t offset = Difference(stamp_us, now_us);
    if (offset > kMaxClockOffsetUs || offset < -kMaxClockOffsetUs)
      return SequenceCheck::kTooFarAhead;
    auto robot = robots_.find(robot_id);
    if (robot == robots_.end() && robots_.size() >= kMaxSenders)
      return SequenceCheck::kTooManySenders;
    Stream* stream = robot == robots_.end() ? nullptr : Find(robot->second, writer);
    if (stream == nullptr) {
      if (!WithinLead(seq, now_us, offset)) return SequenceCheck::kTooFarAhead;
      std::vector<Stream>& streams = robots_[robot_id];
      if (streams.size() >= kMaxWritersPerRobot) {
        streams.erase(
            std::min_element(streams.begin(), streams.end(),
                             [](const Stream& a, const Stream& b) { return a.heard < b.heard; }));
      }
      streams.push_back({writer, seq, offset, ++heard_});
      return SequenceCheck::kAccepted;
    }
    if (!WithinLead(seq, now_us, stream->offset_us)) return SequenceCheck::kTooFarAhead;
    if (seq <= stream->last_seq) return SequenceCheck::kStale;
    stream->last_seq = seq;
    stream->offset_us = std::max(stream->offset_us, offset);
    stream->heard = ++heard_;
    return SequenceCheck::kAccepted;
  }
  // The same for a robot whose samples all come from one writer (0).
  SequenceCheck Check(const std::string& robot_id, uint64_t seq, uint64_t stamp_us,
                      uint64_t now_us) {
    return Check(robot_id, 0, seq, stamp_us, now_us);
  }

  // The writer's clock minus the receiver's, in microseconds, as measured so far (a lower bound:
  // network delay included); nullopt for a writer not heard.
  std::optional<int64_t> ClockOffsetUs(const std::string& robot_id, uint64_t writer = 0) const {
    auto robot = robots_.find(robot_id);
    if (robot == robots_.end()) return std::nullopt;
    for (const Stream& s : robot->second) {
      if (s.writer == writer) return s.offset_us;
    }
    return std::nullopt;
  }

 private:
  struct Stream {
    uint64_t writer = 0;
    uint64_t last_seq = 0;
    int64_t offset_us = 0;
    uint64_t heard = 0;  // when last accepted, in the filter's own count
  };
  static Stream* Find(std::vector<Stream>& streams, uint64_t writer) {
    for (Stream& s : streams) {
      if (s.writer == writer) return &s;
    }
    return nullptr;
  }
  // a - b, saturated to the int64 range.
  static int64_t Difference(uint64_t a, uint64_t b) {
    if (a >= b) {
      const uint64_t d = a - b;
      return d > static_cast<uint64_t>(INT64_MAX) ? INT64_MAX : static_cast<int64_t>(d);
    }
    const uint64_t d = b - a;
    return d > static_cast<uint64_t>(INT64_MAX) ? INT64_MIN : -static_cast<int64_t>(d);
  }
  // seq <= now + max(offset, 0) + lead, without overflow (offset within a day, now an epoch time).
  static bool WithinLead(uint64_t seq, uint64_t now_us, int64_t offset_us) {
    const uint64_t ahead = offset_us > 0 ? static_cast<uint64_t>(offset_us) : 0;
    return seq <= now_us + ahead + kMaxSequenceLeadUs;
  }

  std::map<std::string, std::vector<Stream>> robots_;
  uint64_t heard_ = 0;
};

}  // namespace gf::idl
