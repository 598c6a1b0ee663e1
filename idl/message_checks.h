// What makes a received wire message acceptable, shared by every Bus (idl/bus.h) so that the real
// DDS bus and the tests' fake drop the same samples.
// - WellFormed: the header has a robot id (RobotIdOk) and a sequence number; the JSON documents
//   it carries (a scene, an observation, an action, a result) are within JsonShapeOk's bounds;
//   ids the message carries are present and bounded; every string is valid UTF-8 (what arrives is
//   shown in pages and written as JSON); its numbers are finite; the fields that give it meaning
//   are set (a job's time limits positive, an answer's object for a push, pose pairs). Enums
//   carried by name are checked by the bus that decodes them.
// - SequenceFilter: per sender, a sample whose sequence number is not above the last accepted one
//   is stale or a duplicate; one implausibly far ahead is refused without being remembered.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include <idl/messages.h>

namespace gf::idl {

inline constexpr size_t kMaxIdLength = 256;

// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool ValidUtf8(std::string_view text);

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
  kTooFarAhead,  // implausibly far ahead: forged (UINT64_MAX), or clocks far apart
  kTooManySenders,
};

// Sequence numbers are their sender's start time in microseconds since the epoch plus its count
// of samples (DdsBus), so no honest one runs ahead of the receiver's clock by more than the two
// clocks are apart. One more than kMaxSequenceLeadUs ahead is refused and not remembered: a
// forged UINT64_MAX cannot make every later sample of its robot look stale.
inline constexpr uint64_t kMaxSequenceLeadUs = 10ull * 60 * 1'000'000;  // clocks 10 minutes apart
// Senders remembered at most; samples from further ones are refused (a flood of made-up ids
// cannot grow the filter without bound).
inline constexpr size_t kMaxSenders = 4096;

// One per topic and receiver. Not thread-safe.
class SequenceFilter {
 public:
  // Accepted (and remembered) when `seq` is above the last accepted from `robot_id` and at most
  // kMaxSequenceLeadUs ahead of `now_us` (the receiver's clock, microseconds since the epoch).
  SequenceCheck Check(const std::string& robot_id, uint64_t seq, uint64_t now_us) {
    if (seq > now_us + kMaxSequenceLeadUs) return SequenceCheck::kTooFarAhead;
    auto it = last_seq_.find(robot_id);
    if (it == last_seq_.end()) {
      if (last_seq_.size() >= kMaxSenders) return SequenceCheck::kTooManySenders;
      last_seq_.emplace(robot_id, seq);
      return SequenceCheck::kAccepted;
    }
    if (seq <= it->second) return SequenceCheck::kStale;
    it->second = seq;
    return SequenceCheck::kAccepted;
  }

 private:
  std::map<std::string, uint64_t> last_seq_;
};

}  // namespace gf::idl
