// The ROS 2 wire format, checked byte for byte without ROS: what idl::ros2 writes is what ROS 2's
// Cyclone DDS layer (rmw_cyclonedds) writes - the DDS topic and type names, and the XCDR1 (plain
// CDR, little-endian) bytes, encapsulation header included - and what it reads is what such a
// node would send. The raw side uses Cyclone DDS's serialized-data API directly.
#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>
#include <tests/support/dds_domain.h>

#include <idl/domain.h>
#include <idl/ros2.h>

#include "ros2_messages.h"

namespace gf::idl::ros2 {
namespace {

using Bytes = std::vector<uint8_t>;

// Little-endian CDR, aligned from the start of the payload (after the 4-byte header), as ROS 2
// serializes it.
class Cdr {
 public:
  Cdr() : bytes_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE, no options
  Cdr& U32(uint32_t v) { return Put(&v, 4); }
  Cdr& I32(int32_t v) { return Put(&v, 4); }
  Cdr& F64(double v) { return Put(&v, 8); }
  Cdr& Str(const std::string& s) {
    U32(static_cast<uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
    return *this;
  }
  // Padded to a multiple of 4, the padding counted in the header's options (XTypes 1.3, 7.6.3.1.2).
  Bytes bytes() const {
    Bytes out = bytes_;
    const size_t pad = (4 - (out.size() - 4) % 4) % 4;
    out.insert(out.end(), pad, 0);
    out[3] = static_cast<uint8_t>(pad);
    return out;
  }

 private:
  Cdr& Put(const void* v, size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    const auto* p = static_cast<const uint8_t*>(v);
    bytes_.insert(bytes_.end(), p, p + n);
    return *this;
  }
  Bytes bytes_;
};

// A raw participant on the test's domain, reading and writing serialized samples.
class RawSide {
 public:
  explicit RawSide(const DdsOptions& dds) : domain_(dds.domain_id) {
    auto p = CreateParticipant(dds);
    EXPECT_TRUE(p.ok()) << p.message();
    participant_ = *p;
  }
  ~RawSide() { DeleteParticipant(participant_, domain_); }

  dds_entity_t Topic(const dds_topic_descriptor_t* desc, const char* name) {
    return dds_create_topic(participant_, desc, name, nullptr, nullptr);
  }
  static dds_qos_t* Qos() {
    dds_qos_t* q = dds_create_qos();
    // Best effort: it matches reliable and best-effort peers alike.
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(q, 1, &xcdr1);
    return q;
  }
  dds_entity_t Reader(dds_entity_t topic) {
    dds_qos_t* q = Qos();
    const dds_entity_t r = dds_create_reader(participant_, topic, q, nullptr);
    dds_delete_qos(q);
    return r;
  }
  dds_entity_t Writer(dds_entity_t topic) {
    dds_qos_t* q = Qos();
    const dds_entity_t w = dds_create_writer(participant_, topic, q, nullptr);
    dds_delete_qos(q);
    return w;
  }
  // The next sample's serialized bytes (header included), and its serdata for reuse of its type.
  static Bytes Take(dds_entity_t reader, ddsi_serdata** keep = nullptr) {
    for (int tries = 0; tries < 300; ++tries) {
      ddsi_serdata* sd = nullptr;
      dds_sample_info_t info;
      if (dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE) == 1) {
        Bytes out(ddsi_serdata_size(sd));
        ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
        if (keep != nullptr) {
          *keep = sd;
        } else {
          ddsi_serdata_unref(sd);
        }
        return out;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return {};
  }

 private:
  uint32_t domain_;
  dds_entity_t participant_ = 0;
};

template <typename P>
void WaitMatched(const P& publisher) {
  ASSERT_TRUE(publisher.WaitForSubscriptions(1, 10.0));
}

TEST(Ros2WireTest, TopicAndTypeNamesAreRos2s) {
  EXPECT_EQ(DdsTopicName("/r1/cmd_vel"), "rt/r1/cmd_vel");
  EXPECT_EQ(DdsTopicName("r1/mocap/o3/pose"), "rt/r1/mocap/o3/pose");
  EXPECT_EQ(DdsTypeName<Twist>(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(DdsTypeName<PoseStamped>(), "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_EQ(DdsTypeName<Bool>(), "std_msgs::msg::dds_::Bool_");
  EXPECT_EQ(DdsTypeName<String>(), "std_msgs::msg::dds_::String_");
  // And what the generated descriptors put on the wire.
  EXPECT_STREQ(geometry_msgs_msg_dds__Twist__desc.m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PoseStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(std_msgs_msg_dds__Bool__desc.m_typename, "std_msgs::msg::dds_::Bool_");
  // Keyless, as every ROS 2 message.
  EXPECT_EQ(geometry_msgs_msg_dds__Twist__desc.m_nkeys, 0u);
  EXPECT_EQ(geometry_msgs_msg_dds__PoseStamped__desc.m_nkeys, 0u);
}

TEST(Ros2WireTest, ATwistIsSixLittleEndianDoublesAfterTheCdrHeader) {
  const DdsOptions dds{testing::ExclusiveDomain(), ""};
  auto node = Node::Create(dds);
  ASSERT_TRUE(node.ok()) << node.message();
  RawSide raw(dds);
  const dds_entity_t reader =
      raw.Reader(raw.Topic(&geometry_msgs_msg_dds__Twist__desc, "rt/w1/cmd_vel"));
  auto pub = (*node)->Advertise<Twist>("/w1/cmd_vel", Qos::kDefault);
  ASSERT_TRUE(pub.ok()) << pub.message();
  WaitMatched(**pub);
  ASSERT_TRUE((*pub)->Publish({{0.1, -0.05, 0.0}, {0.0, 0.0, 0.02}}).ok());
  const Bytes expected = Cdr().F64(0.1).F64(-0.05).F64(0.0).F64(0.0).F64(0.0).F64(0.02).bytes();
  EXPECT_EQ(RawSide::Take(reader), expected);
}

TEST(Ros2WireTest, APoseStampedIsTheRos2Layout) {
  const DdsOptions dds{testing::ExclusiveDomain(), ""};
  auto node = Node::Create(dds);
  ASSERT_TRUE(node.ok()) << node.message();
  RawSide raw(dds);
  const dds_entity_t topic =
      raw.Topic(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/w2/mocap/o1/pose");
  const dds_entity_t reader = raw.Reader(topic);
  auto pub = (*node)->Advertise<PoseStamped>("/w2/mocap/o1/pose", Qos::kSensorData);
  ASSERT_TRUE(pub.ok()) << pub.message();
  WaitMatched(**pub);
  PoseStamped m;
  m.stamp = {1765600000, 250000000};
  m.frame_id = "world";
  m.position = {1.5, -0.1, 0.478};
  m.orientation = {0.0, 0.0, 0.38941834230865, 0.92106099400289};
  ASSERT_TRUE((*pub)->Publish(m).ok());
  // Header (stamp sec, nanosec; frame_id as length + chars + NUL), padding to 8, then the pose.
  const Bytes expected = Cdr()
                             .I32(1765600000)
                             .U32(250000000)
                             .Str("world")
                             .F64(1.5)
                             .F64(-0.1)
                             .F64(0.478)
                             .F64(0.0)
                             .F64(0.0)
                             .F64(0.38941834230865)
                             .F64(0.92106099400289)
                             .bytes();
  ddsi_serdata* sample = nullptr;
  ASSERT_EQ(RawSide::Take(reader, &sample), expected);

  // The other way: bytes as a ROS 2 node would send them reach a subscription intact.
  std::atomic<int> received{0};
  PoseStamped got;
  ASSERT_TRUE((*node)
                  ->Subscribe<PoseStamped>("/w2/mocap/o1/pose", Qos::kSensorData,
                                           [&](const PoseStamped& p) {
                                             got = p;
                                             ++received;
                                           })
                  .ok());
  const dds_entity_t writer = raw.Writer(topic);
  for (int k = 0; k < 500; ++k) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer, &st);
    if (st.current_count >= 2) break;  // our subscription and the raw reader
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  Bytes ros = Cdr()
                  .I32(42)
                  .U32(7)
                  .Str("optitrack_world")
                  .F64(1.25)
                  .F64(0.125)
                  .F64(0.5)
                  .F64(0.0)
                  .F64(0.0)
                  .F64(0.0)
                  .F64(1.0)
                  .bytes();
  ddsrt_iovec_t iov;
  iov.iov_base = ros.data();
  iov.iov_len = static_cast<ddsrt_iov_len_t>(ros.size());
  ddsi_serdata* sd = ddsi_serdata_from_ser_iov(sample->type, SDK_DATA, 1, &iov, ros.size());
  ddsi_serdata_unref(sample);
  ASSERT_NE(sd, nullptr);
  ASSERT_GE(dds_writecdr(writer, sd), 0);
  for (int k = 0; k < 300 && received == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(received, 1);
  EXPECT_EQ(got.stamp.sec, 42);
  EXPECT_EQ(got.stamp.nanosec, 7u);
  EXPECT_EQ(got.frame_id, "optitrack_world");
  EXPECT_DOUBLE_EQ(got.position.x, 1.25);
  EXPECT_DOUBLE_EQ(got.position.y, 0.125);
  EXPECT_DOUBLE_EQ(got.orientation.w, 1.0);
}

TEST(Ros2WireTest, ABoolIsOneByte) {
  const DdsOptions dds{testing::ExclusiveDomain(), ""};
  auto node = Node::Create(dds);
  ASSERT_TRUE(node.ok()) << node.message();
  RawSide raw(dds);
  const dds_entity_t reader = raw.Reader(raw.Topic(&std_msgs_msg_dds__Bool__desc, "rt/w3/estop"));
  auto pub = (*node)->Advertise<Bool>("/w3/estop", Qos::kDefault);
  ASSERT_TRUE(pub.ok()) << pub.message();
  WaitMatched(**pub);
  ASSERT_TRUE((*pub)->Publish({true}).ok());
  EXPECT_EQ(RawSide::Take(reader), (Bytes{0x00, 0x01, 0x00, 0x03, 0x01, 0x00, 0x00, 0x00}));
}

}  // namespace
}  // namespace gf::idl::ros2
