#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <hardware/motion_capture.h>

namespace gf::hardware {

BodySample SampleFromPose(const idl::ros2::PoseStamped& m, double received_s) {
  const idl::ros2::Quaternion& q = m.orientation;
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double w = q.w / norm, x = q.x / norm, y = q.y / norm, z = q.z / norm;
  BodySample s;
  s.pose = {m.position.x, m.position.y,
            std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))};
  s.z = m.position.z;
  s.tilt_rad = std::acos(std::clamp(1.0 - 2.0 * (x * x + y * y), -1.0, 1.0));
  s.received_s = received_s;
  s.stamp_ns = idl::ros2::UnixNsFromTime(m.stamp);
  return s;
}

idl::ros2::Quaternion YawQuaternion(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

std::string Freshness::Describe() const {
  std::string out;
  if (!stale.empty()) {
    out = fmt::format("motion capture stale: {} (nothing for over {:g} s)", fmt::join(stale, ", "),
                      limit_s);
  }
  if (!missing.empty()) {
    if (!out.empty()) out += "; ";
    out += fmt::format("not seen by motion capture: {}", fmt::join(missing, ", "));
  }
  return out;
}

void MotionCapture::Update(const std::string& body, const BodySample& sample) {
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_[body] = sample;
}

std::optional<BodySample> MotionCapture::Latest(const std::string& body) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = latest_.find(body);
  if (it == latest_.end()) return std::nullopt;
  return it->second;
}

Freshness MotionCapture::Check(const std::vector<std::string>& bodies, double now_s,
                               double max_age_s) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  Freshness f;
  f.limit_s = max_age_s;
  for (const std::string& body : bodies) {
    auto it = latest_.find(body);
    if (it == latest_.end()) {
      f.missing.push_back(body);
      continue;
    }
    const double age = now_s - it->second.received_s;
    if (age > max_age_s) {
      f.stale.push_back(body);
      f.oldest_age_s = std::max(f.oldest_age_s, age);
    }
  }
  return f;
}

}  // namespace gf::hardware
