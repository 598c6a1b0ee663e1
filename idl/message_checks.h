// What makes a received wire message acceptable, shared by every Bus (idl/bus.h) so that the real
// DDS bus and the tests' fake drop the same samples.
// - WellFormed: the header has a robot id (non-empty, at most kMaxIdLength bytes) and a sequence
//   number; ids the message carries are present and bounded; every string is valid UTF-8 (what
//   arrives is shown in pages and written as JSON); its numbers are finite; the fields
//   that give it meaning are set (a job's time limits positive, an answer's object for a push,
//   pose pairs). Enums carried by name are checked by the bus that decodes them.
// - SequenceFilter: per sender, a sample whose sequence number is not above the last accepted one
//   is stale or a duplicate.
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

// One per topic and receiver. Not thread-safe.
class SequenceFilter {
 public:
  // True (and remembered) when `seq` is above the last accepted from `robot_id`.
  bool Accept(const std::string& robot_id, uint64_t seq) {
    uint64_t& last = last_seq_[robot_id];
    if (seq <= last) return false;
    last = seq;
    return true;
  }

 private:
  std::map<std::string, uint64_t> last_seq_;
};

}  // namespace gf::idl
