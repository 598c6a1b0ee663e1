// Wire compatibility with a DDS implementation nobody here wrote: eProsima Fast DDS, ROS 2's
// default middleware. ros2-fastdds-relay (relay.h) reads and writes ROS 2's topics with its own
// Fast DDS types, written from ROS 2's .msg files; guidefleet's side is Cyclone DDS with its own
// layout (idl/ros2_messages.idl). Every field must cross intact both ways, and a guided job must
// run against a twin whose every command and pose passes through Fast DDS.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tests/support/process_fixture.h>

#include <analytics/database.h>
#include <idl/ros2.h>

namespace gf {
namespace {

using Clock = std::chrono::steady_clock;

class FastDdsPeerTest : public testing::ProcessFixture {
 protected:
  pid_t StartRelay(const std::string& front, const std::string& back) {
    return StartProgram(FASTDDS_RELAY_BINARY, "relay",
                        {"--domain", domain(), "--front", front, "--back", back});
  }
  // Stops the relay and returns what it printed on the way out.
  std::string StopRelay(pid_t relay) {
    Stop(relay);
    return Output("relay.out");
  }
};

// The first message a subscription receives, bounded.
template <typename T>
class FirstMessage {
 public:
  std::function<void(const T&)> Handler() {
    return [this](const T& m) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!message_) message_ = m;
      arrived_.notify_all();
    };
  }
  // Publishes with `publish` every 100 ms until a message arrives or `timeout_s` passes.
  std::optional<T> Await(const std::function<void()>& publish, double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    std::unique_lock<std::mutex> lock(mutex_);
    while (!message_ && Clock::now() < deadline) {
      lock.unlock();
      publish();
      lock.lock();
      arrived_.wait_for(lock, std::chrono::milliseconds(100),
                        [this] { return message_.has_value(); });
    }
    return message_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::optional<T> message_;
};

TEST_F(FastDdsPeerTest, EveryFieldCrossesFromCycloneToFastDdsAndBack) {
  const pid_t relay = StartRelay("front", "back");
  auto node = idl::ros2::Node::Create({domain_, ""});
  ASSERT_TRUE(node.ok()) << node.message();
  using idl::ros2::Qos;

  // Worker -> robot: Twist, String and Bool, published by Cyclone on /front, relayed by Fast DDS
  // to /back, read by Cyclone.
  FirstMessage<idl::ros2::Twist> twist;
  ASSERT_TRUE((*node)
                  ->Subscribe<idl::ros2::Twist>("/back/cmd_vel", Qos::kSensorData, twist.Handler())
                  .ok());
  auto cmd_vel = (*node)->Advertise<idl::ros2::Twist>("/front/cmd_vel", Qos::kDefault);
  ASSERT_TRUE(cmd_vel.ok());
  ASSERT_TRUE((*cmd_vel)->WaitForSubscriptions(1, 20.0)) << "Fast DDS's reader never matched";
  const idl::ros2::Twist sent_twist{{0.0625, -0.1, 1e-9}, {-3.5, 2.0e5, -0.0078125}};
  auto got_twist = twist.Await([&] { (void)(*cmd_vel)->Publish(sent_twist); }, 20.0);
  ASSERT_TRUE(got_twist.has_value()) << Output("relay.err");
  EXPECT_EQ(got_twist->linear.x, sent_twist.linear.x);
  EXPECT_EQ(got_twist->linear.y, sent_twist.linear.y);
  EXPECT_EQ(got_twist->linear.z, sent_twist.linear.z);
  EXPECT_EQ(got_twist->angular.x, sent_twist.angular.x);
  EXPECT_EQ(got_twist->angular.y, sent_twist.angular.y);
  EXPECT_EQ(got_twist->angular.z, sent_twist.angular.z);

  FirstMessage<idl::ros2::String> text;
  ASSERT_TRUE(
      (*node)->Subscribe<idl::ros2::String>("/back/setup", Qos::kSensorData, text.Handler()).ok());
  auto setup = (*node)->Advertise<idl::ros2::String>("/front/setup", Qos::kDefault);
  ASSERT_TRUE(setup.ok());
  ASSERT_TRUE((*setup)->WaitForSubscriptions(1, 20.0));
  // A set-up request's size (a scene as JSON), with characters beyond ASCII.
  std::string long_text = "{\"request\": \"é→✓\", \"scene\": \"";
  while (long_text.size() < 20000) long_text += "0123456789abcdef";
  long_text += "\"}";
  auto got_text = text.Await([&] { (void)(*setup)->Publish({long_text}); }, 20.0);
  ASSERT_TRUE(got_text.has_value());
  EXPECT_EQ(got_text->data, long_text);

  // A latched emergency stop reaches a reader that joins after it was sent.
  auto estop = (*node)->Advertise<idl::ros2::Bool>("/front/estop", Qos::kLatched);
  ASSERT_TRUE(estop.ok());
  ASSERT_TRUE((*estop)->WaitForSubscriptions(1, 20.0));
  ASSERT_TRUE((*estop)->Publish({true}).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  FirstMessage<idl::ros2::Bool> stop;
  ASSERT_TRUE(
      (*node)->Subscribe<idl::ros2::Bool>("/back/estop", Qos::kLatched, stop.Handler()).ok());
  auto got_stop = stop.Await([] {}, 20.0);
  ASSERT_TRUE(got_stop.has_value()) << "the latched stop did not reach a late reader";
  EXPECT_TRUE(got_stop->data);

  // Robot -> worker: motion capture, published by Cyclone on /back, found by the relay through
  // discovery, relayed to /front.
  FirstMessage<idl::ros2::PoseStamped> pose;
  ASSERT_TRUE((*node)
                  ->Subscribe<idl::ros2::PoseStamped>("/front/mocap/o7/pose", Qos::kSensorData,
                                                      pose.Handler())
                  .ok());
  auto mocap = (*node)->Advertise<idl::ros2::PoseStamped>("/back/mocap/o7/pose", Qos::kSensorData);
  ASSERT_TRUE(mocap.ok());
  idl::ros2::PoseStamped sent_pose;
  sent_pose.stamp = {1765432109, 987654321};
  sent_pose.frame_id = "world";
  sent_pose.position = {1.5512, -0.1234, 0.7};
  sent_pose.orientation = {0.0, 0.0, 0.38268343236508984, 0.9238795325112867};
  auto got_pose = pose.Await([&] { (void)(*mocap)->Publish(sent_pose); }, 20.0);
  ASSERT_TRUE(got_pose.has_value()) << Output("relay.err");
  EXPECT_EQ(got_pose->stamp.sec, sent_pose.stamp.sec);
  EXPECT_EQ(got_pose->stamp.nanosec, sent_pose.stamp.nanosec);
  EXPECT_EQ(got_pose->frame_id, "world");
  EXPECT_EQ(got_pose->position.x, sent_pose.position.x);
  EXPECT_EQ(got_pose->position.y, sent_pose.position.y);
  EXPECT_EQ(got_pose->position.z, sent_pose.position.z);
  EXPECT_EQ(got_pose->orientation.x, sent_pose.orientation.x);
  EXPECT_EQ(got_pose->orientation.y, sent_pose.orientation.y);
  EXPECT_EQ(got_pose->orientation.z, sent_pose.orientation.z);
  EXPECT_EQ(got_pose->orientation.w, sent_pose.orientation.w);

  const std::string said = StopRelay(relay);
  EXPECT_NE(said.find("bodies: o7"), std::string::npos) << said;
}

TEST_F(FastDdsPeerTest, AGuidedJobRunsAgainstATwinBehindFastDds) {
  const std::string scene = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/quick-2.json";
  const std::string domain = this->domain();
  const std::string db = Path("fleet.db");
  // The twin starts with another scene: the worker's set-up request must cross Fast DDS too.
  const std::string other = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/quick-1.json";
  Start("twin", {"twin", "--namespace", "robot", "--scene", other, "--domain", domain});
  const pid_t relay = StartRelay("driver", "robot");
  Start("worker", {"worker", "--robot-id", "r1", "--backend", "ros2", "--namespace", "driver",
                   "--domain", domain});
  Start("serve", {"serve", "--robots", "1", "--workers", "external", "--operator", "synthetic",
                  "--db", db, "--domain", domain, "--port", "0"});
  // serve has made the database once it printed its terminal's address.
  ASSERT_TRUE(WaitForOutput("serve", "operator terminal", 15.0)) << Output("serve.err");
  ASSERT_EQ(Run("submit", {"submit", "--db", db, scene, "--time-limit", "120"}, 30.0), 0)
      << Output("submit.err");

  const std::vector<analytics::Row> results =
      QueryWhen(db, "SELECT success, actions_succeeded, result_json FROM job_results", 1, 300.0);
  ASSERT_FALSE(results.empty()) << "no result in 300 s\n"
                                << Output("worker.err") << Output("relay.err");
  const analytics::Row& result = results[0];
  // Motions the worker planned were executed by the twin through Fast DDS, and the worker judged
  // where they ended from the motion capture that came through Fast DDS too: an action executed
  // (its push ended in or out of its region) or the reach that ended the job. Whether the pushes
  // land, or the job succeeds, is the planner's business under a wall-clock budget on a shared
  // machine.
  const nlohmann::json job = nlohmann::json::parse(analytics::AsText(result[2]), nullptr, false);
  ASSERT_TRUE(job.is_object()) << analytics::AsText(result[2]);
  int executed = job.value("success", false) ? 1 : 0;
  for (const nlohmann::json& action : job.value("actions", nlohmann::json::array())) {
    const std::string outcome = action.value("outcome", nlohmann::json()).is_string()
                                    ? action["outcome"].get<std::string>()
                                    : "";
    if (outcome == "succeeded" || outcome == "execution_missed" || outcome == "execution_invalid")
      ++executed;
  }
  EXPECT_GE(executed, 1) << analytics::AsText(result[2]);
  std::cout << "job: success " << analytics::AsText(result[0]) << ", pushes succeeded "
            << analytics::AsInt(result[1]) << ", motions executed and judged " << executed << "\n";

  auto opened = analytics::Database::Open(db);
  ASSERT_TRUE(opened.ok());
  auto workers = (*opened)->Query("SELECT backend FROM workers WHERE robot_id = 'r1'");
  ASSERT_TRUE(workers.ok());
  ASSERT_EQ(workers->size(), 1u);
  EXPECT_EQ(analytics::AsText((*workers)[0][0]), "ros2");

  // Every command and pose went through Fast DDS: the relay counted them.
  const std::string said = StopRelay(relay);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      said, m, std::regex("cmd_vel ([0-9]+), setup ([0-9]+), estop [0-9]+, mocap ([0-9]+)")))
      << said;
  EXPECT_GT(std::stoull(m[1]), 50u) << said;  // commands at 50 Hz while executing
  EXPECT_GE(std::stoull(m[2]), 1u) << said;
  EXPECT_GT(std::stoull(m[3]), 1000u) << said;  // poses at 120 Hz per body
  EXPECT_NE(said.find("end_effector"), std::string::npos) << said;
  std::cout << said;  // the figures, in the test's log
}

}  // namespace
}  // namespace gf
