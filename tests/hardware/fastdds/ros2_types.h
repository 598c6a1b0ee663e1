// The four ROS 2 messages guidefleet's robots speak, as eProsima Fast DDS types, written here from
// ROS 2's .msg files and nothing of ours: geometry_msgs/Twist, geometry_msgs/PoseStamped,
// std_msgs/Bool and std_msgs/String. ROS 2 (rosidl_typesupport_fastrtps) names a message
// `pkg/msg/Msg` as the DDS type "pkg::msg::dds_::Msg_" and serializes it as plain CDR with a
// little-endian encapsulation header; these types do the same with Fast CDR. A mistake in
// guidefleet's own layout (idl/ros2_messages.idl) therefore shows as a mismatch against these.
//
// Deserialization of a malformed payload returns false (Fast DDS then drops the sample).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>

namespace gf::fastdds_peer {

// builtin_interfaces/Time: int32 sec, uint32 nanosec.
struct Time {
  int32_t sec = 0;
  uint32_t nanosec = 0;
};
// geometry_msgs/Vector3 and geometry_msgs/Point: float64 x, y, z.
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
// geometry_msgs/Quaternion: float64 x, y, z, w (w defaults to 1 in ROS 2).
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
// geometry_msgs/Twist: Vector3 linear, Vector3 angular.
struct Twist {
  Vector3 linear;
  Vector3 angular;
};
// geometry_msgs/PoseStamped: std_msgs/Header header (Time stamp, string frame_id),
// geometry_msgs/Pose pose (Point position, Quaternion orientation).
struct PoseStamped {
  Time stamp;
  std::string frame_id;
  Vector3 position;
  Quaternion orientation;
};
// std_msgs/Bool: bool data.
struct Bool {
  bool data = false;
};
// std_msgs/String: string data.
struct String {
  std::string data;
};

// Field by field, in the .msg files' order.
inline void Write(eprosima::fastcdr::Cdr& cdr, const Vector3& v) { cdr << v.x << v.y << v.z; }
inline void Read(eprosima::fastcdr::Cdr& cdr, Vector3& v) { cdr >> v.x >> v.y >> v.z; }
inline void Write(eprosima::fastcdr::Cdr& cdr, const Twist& m) {
  Write(cdr, m.linear);
  Write(cdr, m.angular);
}
inline void Read(eprosima::fastcdr::Cdr& cdr, Twist& m) {
  Read(cdr, m.linear);
  Read(cdr, m.angular);
}
inline void Write(eprosima::fastcdr::Cdr& cdr, const PoseStamped& m) {
  cdr << m.stamp.sec << m.stamp.nanosec << m.frame_id;
  Write(cdr, m.position);
  cdr << m.orientation.x << m.orientation.y << m.orientation.z << m.orientation.w;
}
inline void Read(eprosima::fastcdr::Cdr& cdr, PoseStamped& m) {
  cdr >> m.stamp.sec >> m.stamp.nanosec >> m.frame_id;
  Read(cdr, m.position);
  cdr >> m.orientation.x >> m.orientation.y >> m.orientation.z >> m.orientation.w;
}
inline void Write(eprosima::fastcdr::Cdr& cdr, const Bool& m) { cdr << m.data; }
inline void Read(eprosima::fastcdr::Cdr& cdr, Bool& m) { cdr >> m.data; }
inline void Write(eprosima::fastcdr::Cdr& cdr, const String& m) { cdr << m.data; }
inline void Read(eprosima::fastcdr::Cdr& cdr, String& m) { cdr >> m.data; }

// The CDR body's size in bytes (after the 4-byte encapsulation header, where alignment restarts):
// strings are a 4-byte length, the characters and a NUL; doubles align to 8.
inline size_t AlignTo(size_t offset, size_t alignment) {
  return (offset + alignment - 1) / alignment * alignment;
}
inline size_t BodySize(const Twist&) { return 6 * 8; }
inline size_t BodySize(const Bool&) { return 1; }
inline size_t BodySize(const String& m) { return 4 + m.data.size() + 1; }
inline size_t BodySize(const PoseStamped& m) {
  return AlignTo(4 + 4 + 4 + m.frame_id.size() + 1, 8) + 7 * 8;
}

// The DDS type names ROS 2 gives them.
template <typename T>
constexpr const char* RosTypeName();
template <>
constexpr const char* RosTypeName<Twist>() {
  return "geometry_msgs::msg::dds_::Twist_";
}
template <>
constexpr const char* RosTypeName<PoseStamped>() {
  return "geometry_msgs::msg::dds_::PoseStamped_";
}
template <>
constexpr const char* RosTypeName<Bool>() {
  return "std_msgs::msg::dds_::Bool_";
}
template <>
constexpr const char* RosTypeName<String>() {
  return "std_msgs::msg::dds_::String_";
}

// The largest serialized sample a type takes, encapsulation included. Strings are unbounded in
// ROS 2; a set-up request (a whole scene as JSON) is the largest guidefleet sends, a few KiB.
inline constexpr uint32_t kMaxStringBytes = 256 * 1024;

// A keyless Fast DDS type for message T, without XTypes type objects (as ROS 2's own Fast DDS
// layer registers them: matched by type name).
template <typename T>
class RosType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RosType() {
    setName(RosTypeName<T>());
    m_typeSize = kMaxStringBytes + 4;
    m_isGetKeyDefined = false;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation =
        cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    try {
      cdr.serialize_encapsulation();
      Write(cdr, *static_cast<const T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<uint32_t>(cdr.getSerializedDataLength());
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      cdr.read_encapsulation();
      payload->encapsulation =
          cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      Read(cdr, *static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() -> uint32_t {
      return static_cast<uint32_t>(4 + BodySize(*static_cast<const T*>(data)));
    };
  }

  void* createData() override { return new T(); }
  void deleteData(void* data) override { delete static_cast<T*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace gf::fastdds_peer
