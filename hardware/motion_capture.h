// MotionCapture: the latest pose of every tracked body, as motion capture last reported it, and
// whether each is fresh. Pure bookkeeping with time passed in (seconds on the caller's steady
// clock); thread-safe, so the DDS thread updates while the worker reads. Freshness is judged by
// when a sample arrived here, not by its stamp, so clock skew between machines does not matter.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <core/pose2.h>
#include <idl/ros2.h>

namespace gf::hardware {

struct BodySample {
  core::Pose2 pose;         // x, y and the yaw about the vertical
  double z = 0.0;           // height
  double tilt_rad = 0.0;    // angle between the body's z axis and the vertical
  double received_s = 0.0;  // the caller's clock
  int64_t stamp_ns = 0;     // the publisher's stamp (Unix time)
};

BodySample SampleFromPose(const idl::ros2::PoseStamped& message, double received_s);
// The orientation of an upright body turned `yaw` about the vertical.
idl::ros2::Quaternion YawQuaternion(double yaw);

struct Freshness {
  std::vector<std::string> missing;  // never seen
  std::vector<std::string> stale;    // last seen longer ago than the limit
  double oldest_age_s = 0.0;         // of the stale ones
  double limit_s = 0.0;              // the age limit checked against
  bool ok() const { return missing.empty() && stale.empty(); }
  // "motion capture stale: o3, o4 (nothing for over 0.5 s); not seen by motion capture: o7".
  // It names the limit, not the age, so that it stays the same while the fault lasts.
  std::string Describe() const;
};

class MotionCapture {
 public:
  void Update(const std::string& body, const BodySample& sample);
  std::optional<BodySample> Latest(const std::string& body) const;
  Freshness Check(const std::vector<std::string>& bodies, double now_s, double max_age_s) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, BodySample> latest_;
};

}  // namespace gf::hardware
