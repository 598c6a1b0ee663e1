// A hardware twin running in this process on its own DDS domain, and the robot-side topics a test
// drives it with: cmd_vel, estop and setup publishers and the end-effector's motion capture.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <tests/support/dds_domain.h>

#include <hardware/motion_capture.h>
#include <hardware/twin.h>
#include <sim/scene_json.h>

namespace gf::hardware::testing {

inline core::Scene QuickScene(int n) {
  auto scene = sim::LoadScene(std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/quick-" +
                              std::to_string(n) + ".json");
  EXPECT_TRUE(scene.ok()) << scene.message();
  return *scene;
}

inline void SleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

struct EeSample {
  int64_t stamp_ns;
  double x, y;
};

class TwinHarness {
 public:
  explicit TwinHarness(TwinOptions options = {}, int scene = 1) {
    options.ns = "t1";
    options.dds = {gf::testing::ExclusiveDomain(), ""};
    options.scene = QuickScene(scene);
    options_ = options;
    auto twin = Twin::Create(options);
    EXPECT_TRUE(twin.ok()) << twin.message();
    twin_ = std::move(twin).value();
    auto node = idl::ros2::Node::Create(options.dds);
    EXPECT_TRUE(node.ok()) << node.message();
    node_ = std::move(node).value();
    const RobotTopics topics{options.ns};
    cmd_vel_ =
        std::move(node_->Advertise<idl::ros2::Twist>(topics.cmd_vel(), idl::ros2::Qos::kDefault))
            .value();
    estop_ = std::move(node_->Advertise<idl::ros2::Bool>(topics.estop(), idl::ros2::Qos::kDefault))
                 .value();
    setup_ =
        std::move(node_->Advertise<idl::ros2::String>(topics.setup(), idl::ros2::Qos::kDefault))
            .value();
    EXPECT_TRUE(
        node_
            ->Subscribe<idl::ros2::PoseStamped>(
                topics.mocap(kEndEffectorBody), idl::ros2::Qos::kSensorData,
                [this](const idl::ros2::PoseStamped& m) {
                  const std::lock_guard<std::mutex> lock(mutex_);
                  ee_.push_back({idl::ros2::UnixNsFromTime(m.stamp), m.position.x, m.position.y});
                })
            .ok());
    Start();
    EXPECT_TRUE(cmd_vel_->WaitForSubscriptions(1, 10.0));
    EXPECT_TRUE(estop_->WaitForSubscriptions(1, 10.0));
    EXPECT_TRUE(setup_->WaitForSubscriptions(1, 10.0));
    WaitForSamples(5);
  }
  ~TwinHarness() {
    Stop();
    node_.reset();
  }

  void Start() {
    stop_ = false;
    thread_ = std::thread([this] { twin_->Run(stop_); });
  }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void WaitForSamples(size_t n) {
    for (int k = 0; k < 500 && Samples().size() < n; ++k) SleepS(0.01);
    ASSERT_GE(Samples().size(), n);
  }
  std::vector<EeSample> Samples() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return ee_;
  }
  EeSample Last() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return ee_.back();
  }
  // Publishes `twist` at 50 Hz for `duration_s`.
  void Drive(const idl::ros2::Twist& twist, double duration_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    while (std::chrono::steady_clock::now() < end) {
      cmd_vel_->Publish(twist);
      SleepS(0.02);
    }
  }

  TwinOptions options_;
  std::unique_ptr<Twin> twin_;
  std::unique_ptr<idl::ros2::Node> node_;
  std::unique_ptr<idl::ros2::Publisher<idl::ros2::Twist>> cmd_vel_;
  std::unique_ptr<idl::ros2::Publisher<idl::ros2::Bool>> estop_;
  std::unique_ptr<idl::ros2::Publisher<idl::ros2::String>> setup_;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::vector<EeSample> ee_;
};

}  // namespace gf::hardware::testing
