// A thin C++ layer over Eclipse Cyclone DDS's C API, speaking ROS 2's wire conventions:
// topics named "rt/<name>", types named pkg::msg::dds_::Name_ (from the IDL in idl/),
// key-less, XCDR1, the domain from ROS_DOMAIN_ID, and ROS 2's QoS. Writers and readers are
// typed by the IDL's C struct (Writer<T>, Reader<T>); DdsType<T> (dds_types.hpp) names its
// descriptor. The core, the robots and the simulator do not depend on it.
//
// Errors: a DDS call that fails throws DdsError naming the call and the topic.
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace mdock::transport {

// A DDS call failed; what() names the call and the topic.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ROS 2's QoS profiles for what mdock sends.
enum class QosProfile {
  kReliable10,    // commands, features, states: reliable, keep last 10, volatile
  kBestEffort5,   // camera images: best effort, keep last 5 (ROS 2's sensor data)
  kActionStatus,  // an action's status: reliable, keep last 1, transient local (rcl_action)
};

// The IDL descriptor of a sample type T: specialised for every type (dds_types.hpp,
// action_types.hpp) by MDOCK_DDS_TYPE(T), T an idlc-generated struct (T##_desc its
// descriptor). Use it inside namespace mdock::transport.
template <class T>
struct DdsType;
#define MDOCK_DDS_TYPE(T)                                                             \
  template <>                                                                         \
  struct DdsType<T> {                                                                 \
    static constexpr const dds_topic_descriptor_t* descriptor() { return &T##_desc; } \
  }

// Cyclone's configuration when the user gives none: loopback only, no multicast, the peers
// found by unicast on 127.0.0.1, so that nothing leaves this machine by default. A deleted
// reliable writer lingers at most 0.2 s for acks (Cyclone's default 1 s, per writer, one
// after another): a robot whose peer was killed exits in well under a second per writer,
// and its last zero command is acked explicitly before that (ZeroOnExit).
extern const char* const kLoopbackConfig;

// Sets CYCLONEDDS_URI to kLoopbackConfig unless the user has set it; call before the first
// participant. Returns true if it set it.
bool UseLoopbackUnlessConfigured();

// The domain of ROS_DOMAIN_ID (0 when unset); throws DdsError for a bad value.
dds_domainid_t DomainFromEnvironment();

// "rt/" + name: how ROS 2 names a topic on the wire.
std::string RosTopicName(const std::string& ros_name);

// Owns a DDS entity handle and deletes it (and its children) at the end.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(other.handle_) { other.handle_ = 0; }
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

// A domain participant. Its USER_DATA is "enclave=/;", as rmw_cyclonedds's: a ROS 2 graph
// (`ros2 topic list`, `ros2 action list`) takes in only participants that carry it.
class Participant {
 public:
  explicit Participant(dds_domainid_t domain = DomainFromEnvironment());
  dds_entity_t get() const { return participant_.get(); }
  // A service's or client's id for its endpoints' USER_DATA, as rmw_cyclonedds forms it:
  // this participant's 12-byte GUID prefix and a big-endian count (1, 2, ...), each byte in
  // hex, '.' between them. Each call gives the next.
  std::string NextServiceClientId() const;

 private:
  Entity participant_;
  mutable std::uint32_t service_client_count_ = 0;
};

// Whose endpoint a sample came from or goes to: its participant's GUID and the "clientid"
// in the endpoint's USER_DATA ("clientid=<id>;", a ROS 2 service client's request writer
// and reply reader alike; other keys such as "typehash=" differ between the two). As
// rmw_cyclonedds, a service finds its client's reply reader by these two.
struct EndpointOwner {
  std::array<std::uint8_t, 16> participant_guid{};
  std::string client_id;  // "" when the USER_DATA holds none
  bool known() const { return participant_guid != std::array<std::uint8_t, 16>{}; }
  bool operator==(const EndpointOwner& o) const {
    return participant_guid == o.participant_guid && client_id == o.client_id;
  }
};

// The value of `key` in USER_DATA of the form "k1=v1;k2=v2;" ("" when absent).
std::string UserDataValue(const std::string& user_data, const std::string& key);

namespace detail {

// The untyped halves of Writer<T> and Reader<T>: a topic of one IDL type and its writer or
// reader.
class WriterBase {
 public:
  // user_data: the writer's USER_DATA QoS ("" none), e.g. "serviceid=...;" for a service.
  // topic_name: as given on the wire (rt/, rq/, rr/ prefixed) when wire_name is true, else
  // a ROS name that gets "rt/".
  WriterBase(const Participant& participant, const dds_topic_descriptor_t* desc,
             const std::string& ros_name, QosProfile qos, const std::string& user_data = "",
             bool wire_name = false);
  std::uint32_t MatchedReaders() const;
  // True if a reader of `owner` (participant and client id) is matched: a reply written now
  // reaches it. A reader is matched when this process has heard of it, which can be after
  // its participant's writers were heard of (DDS announces readers and writers apart).
  bool MatchesReaderOf(const EndpointOwner& owner) const;
  // Cyclone's 64-bit handle of this writer: rmw_cyclonedds's client id in a request header.
  std::uint64_t InstanceHandle() const;
  // Waits until every matched reliable reader has acknowledged what was written (at most
  // timeout_ns); true if they all did. Used before shutting down, so the last zero-velocity
  // command is not lost with the process.
  bool WaitForAcks(dds_duration_t timeout_ns) const;
  // Cyclone's counters of this writer (e.g. "rexmit_count": samples sent again because a
  // reader missed them), by name.
  std::map<std::string, std::uint64_t> Statistics() const;
  const std::string& topic_name() const { return topic_name_; }

 protected:
  void WriteSample(const void* sample) const;

 private:
  std::string topic_name_;
  Entity topic_;
  Entity writer_;
};

class ReaderBase {
 public:
  ReaderBase(const Participant& participant, const dds_topic_descriptor_t* desc,
             const std::string& ros_name, QosProfile qos, const std::string& user_data = "",
             bool wire_name = false);
  std::uint32_t MatchedWriters() const;
  // Waits up to timeout_ns for a sample to arrive; true if one is ready.
  bool Wait(dds_duration_t timeout_ns) const;
  const std::string& topic_name() const { return topic_name_; }

 protected:
  // *writer_owner, when given, is who wrote it (unknown when its writer is already gone).
  bool TakeSample(void* sample, dds_time_t* source_timestamp_ns,
                  EndpointOwner* writer_owner = nullptr) const;
  // Calls on_data(context) on DDS's receive thread as soon as samples arrive (null: off).
  void SetListener(void (*on_data)(void* context), void* context);

 private:
  std::string topic_name_;
  Entity topic_;
  Entity reader_;
  Entity waitset_;
  Entity condition_;
  void (*on_data_)(void*) = nullptr;
  void* on_data_context_ = nullptr;
};

}  // namespace detail

// A topic and a writer of samples of the IDL type T.
template <class T>
class Writer : public detail::WriterBase {
 public:
  Writer(const Participant& participant, const std::string& ros_name, QosProfile qos,
         const std::string& user_data = "", bool wire_name = false)
      : WriterBase(participant, DdsType<T>::descriptor(), ros_name, qos, user_data, wire_name) {}
  void Write(const T& sample) const { WriteSample(&sample); }
};

// A topic and a reader of samples of the IDL type T.
template <class T>
class Reader : public detail::ReaderBase {
 public:
  Reader(const Participant& participant, const std::string& ros_name, QosProfile qos,
         const std::string& user_data = "", bool wire_name = false)
      : ReaderBase(participant, DdsType<T>::descriptor(), ros_name, qos, user_data, wire_name) {}
  // Moves at most one sample into *sample (true if it did); *source_timestamp_ns, when
  // given, is when the writer wrote it (its clock, ns since the epoch), for one-way
  // latency. Strings and sequences in it are allocated by DDS: take into a Sample<T>, or
  // free them with dds_sample_free(sample, desc, DDS_FREE_CONTENTS).
  bool Take(T* sample, dds_time_t* source_timestamp_ns = nullptr) const {
    dds_time_t unused;
    return TakeSample(sample, source_timestamp_ns ? source_timestamp_ns : &unused);
  }
  // As Take, and *writer_owner says who wrote it (a service answers its client by it).
  bool TakeFrom(T* sample, EndpointOwner* writer_owner) const {
    dds_time_t unused;
    return TakeSample(sample, &unused, writer_owner);
  }
  // Calls on_data(*this, context) on DDS's receive thread as soon as samples arrive, to
  // take them there: the sample's arrival is then one thread wake-up sooner than through
  // Wait. The Reader must stay where it is (not moved) while the callback is set.
  using DataAvailable = void (*)(const Reader& reader, void* context);
  void SetDataAvailable(DataAvailable on_data, void* context) {
    typed_on_data_ = on_data;
    typed_context_ = context;
    SetListener(on_data ? &Reader::Trampoline : nullptr, this);
  }

 private:
  static void Trampoline(void* self) {
    const auto* r = static_cast<const Reader*>(self);
    if (r->typed_on_data_) r->typed_on_data_(*r, r->typed_context_);
  }
  DataAvailable typed_on_data_ = nullptr;
  void* typed_context_ = nullptr;
};

// A sample of the IDL type T that owns what DDS allocates in it (strings, sequences):
// reused across takes, so that a steady stream allocates only when a sample outgrows the
// last, and freed at the end.
template <class T>
class Sample {
 public:
  Sample() : value_{} {}
  ~Sample() { dds_sample_free(&value_, DdsType<T>::descriptor(), DDS_FREE_CONTENTS); }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  T* get() { return &value_; }
  const T& operator*() const { return value_; }
  const T* operator->() const { return &value_; }

 private:
  T value_;
};

}  // namespace mdock::transport
