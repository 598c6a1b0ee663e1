#include <cmath>
#include <initializer_list>

#include <core/plain_text.h>
#include <idl/message_checks.h>

namespace gf::idl {
namespace {

bool Finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Documents (a scene, an observation, ...): valid UTF-8; their size is JsonShapeOk's to bound.
bool Text(std::initializer_list<const std::string*> texts) {
  for (const std::string* t : texts) {
    if (!ValidUtf8(*t)) return false;
  }
  return true;
}

// Short texts: valid UTF-8 and at most kMaxTextLength bytes.
bool Short(std::initializer_list<const std::string*> texts) {
  for (const std::string* t : texts) {
    if (t->size() > kMaxTextLength || !ValidUtf8(*t)) return false;
  }
  return true;
}

// Ids are names: besides valid UTF-8, no control characters (a newline or an escape sequence in
// an id would forge lines in logs and terminals).
bool IdOk(const std::string& id) {
  return !id.empty() && id.size() <= kMaxIdLength && !core::HasControlCharacter(id) &&
         ValidUtf8(id);
}

// An id that may be left empty.
bool OptionalIdOk(const std::string& id) { return id.empty() || IdOk(id); }

bool HeaderOk(const MessageHeader& h) { return RobotIdOk(h.robot_id) && h.seq != 0; }

}  // namespace

bool JsonShapeOk(std::string_view text) {
  return text.size() <= kMaxJsonBytes &&
         core::JsonNestingDepth(text, kMaxJsonDepth) <= kMaxJsonDepth;
}

bool RobotIdOk(std::string_view id) {
  return IdOk(std::string(id)) && id.find_first_of("*?[]\\") == std::string_view::npos;
}

std::string Printable(std::string_view text, size_t max_bytes) {
  std::string out;
  size_t i = 0;
  for (; i < text.size() && out.size() < max_bytes; ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b >= 0x20 && b < 0x7F && b != '\\') {
      out.push_back(static_cast<char>(b));
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out.push_back(kHex[b >> 4]);
      out.push_back(kHex[b & 0xF]);
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

std::string Clipped(std::string_view text, size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  if (max_bytes < 3) return std::string(max_bytes, '.');
  size_t end = max_bytes - 3;
  // Back to a character's first byte (continuation bytes are 10xxxxxx).
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return std::string(text.substr(0, end)) + "...";
}

bool ValidUtf8(std::string_view text) {
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t extra = 0;
    uint32_t code = 0;
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
      code = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      code = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      code = c & 0x07;
    } else {
      return false;  // a continuation byte first, an overlong 2-byte lead, or above U+10FFFF
    }
    if (n - i <= extra) return false;
    for (size_t k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      code = (code << 6) | (cc & 0x3F);
    }
    if ((extra == 2 && code < 0x800) || (extra == 3 && code < 0x10000) || code > 0x10FFFF ||
        (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += extra + 1;
  }
  return true;
}

bool WellFormed(const WorkerAnnouncement& m) {
  return HeaderOk(m.header) && Short({&m.backend, &m.version});
}

bool WellFormed(const JobAssignment& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && Text({&m.scene_json}) &&
         JsonShapeOk(m.scene_json) &&
         Finite({m.time_limit_s, m.push_time_limit_s, m.fallback_after_s, m.reach_first_s}) &&
         m.time_limit_s > 0.0 && m.push_time_limit_s > 0.0 && m.fallback_after_s >= 0.0 &&
         m.reach_first_s >= 0.0;
}

bool WellFormed(const JobCancel& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && Short({&m.reason});
}

bool WellFormed(const RobotStatus& m) {
  return HeaderOk(m.header) && OptionalIdOk(m.job_id) && Short({&m.phase, &m.fault}) &&
         Finite({m.used_s, m.budget_s});
}

bool WellFormed(const GuidanceRequest& m) {
  return HeaderOk(m.header) && IdOk(m.request_id) && OptionalIdOk(m.replaces) &&
         OptionalIdOk(m.job_id) && Short({&m.last_outcome}) && Text({&m.observation_json}) &&
         JsonShapeOk(m.observation_json) && Finite({m.time_left_s});
}

bool WellFormed(const GuidanceAnswer& m) {
  const bool basis_known =
      m.basis.empty() || m.basis == "suggestion" || m.basis == "changed" || m.basis == "own";
  return HeaderOk(m.header) && IdOk(m.request_id) && Short({&m.object}) &&
         OptionalIdOk(m.operator_id) && basis_known && Finite({m.x, m.y, m.decision_s}) &&
         m.decision_s >= 0.0 && (m.reach || !m.object.empty());
}

bool WellFormed(const RequestWithdrawal& m) {
  return HeaderOk(m.header) && IdOk(m.request_id) && Short({&m.reason});
}

bool WellFormed(const ActionReport& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && OptionalIdOk(m.request_id) &&
         Text({&m.action_json}) && JsonShapeOk(m.action_json);
}

bool WellFormed(const JobResult& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && !m.result_json.empty() && Text({&m.result_json}) &&
         JsonShapeOk(m.result_json);
}

bool WellFormed(const PoseSample& m) {
  if (!HeaderOk(m.header) || !OptionalIdOk(m.job_id) ||
      !Finite({m.robot_x, m.robot_y, m.robot_yaw}) || m.objects_xy.size() % 2 != 0 ||
      m.objects_xy.size() > 2 * kMaxPoseObjects) {
    return false;
  }
  for (double v : m.objects_xy) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace gf::idl
