#include "mdock/transport/dds.hpp"

#include <dds/ddsc/dds_statistics.h>

#include <stdlib.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace mdock::transport {

namespace {

dds_entity_t Check(dds_entity_t result, const std::string& what) {
  if (result < 0) throw DdsError(what + ": " + dds_strretcode(result));
  return result;
}

// A QoS deleted however its scope ends: a create call that fails throws past the caller.
struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

// ROS 2's profiles (rmw_qos_profile_default, rmw_qos_profile_sensor_data and rcl_action's
// status profile), with the endpoint's USER_DATA.
Qos MakeQos(QosProfile profile, const std::string& user_data) {
  Qos owned(dds_create_qos());
  dds_qos_t* qos = owned.get();
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  if (profile == QosProfile::kReliable10) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  } else if (profile == QosProfile::kActionStatus) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    // As rmw_cyclonedds: the durability service keeps what the history keeps.
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 5);
  }
  if (!user_data.empty()) dds_qset_userdata(qos, user_data.data(), user_data.size());
  // ROS 2 sends XCDR1.
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return owned;
}

}  // namespace

const char* const kLoopbackConfig =
    "<CycloneDDS><Domain id=\"any\"><General>"
    "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>32</"
    "MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "<Internal><WriterLingerDuration>0.2 s</WriterLingerDuration></Internal>"
    "</Domain></CycloneDDS>";

bool UseLoopbackUnlessConfigured() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri && *uri) return false;
  ::setenv("CYCLONEDDS_URI", kLoopbackConfig, 1);
  return true;
}

dds_domainid_t DomainFromEnvironment() {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (!env || !*env) return 0;
  char* end = nullptr;
  errno = 0;
  const long id = std::strtol(env, &end, 10);
  if (errno || *end || id < 0 || id > 232) {
    throw DdsError(std::string("ROS_DOMAIN_ID: must be an integer in [0, 232], got '") + env + "'");
  }
  return static_cast<dds_domainid_t>(id);
}

std::string RosTopicName(const std::string& ros_name) {
  return "rt/" + (ros_name.rfind('/', 0) == 0 ? ros_name.substr(1) : ros_name);
}

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = other.handle_;
    other.handle_ = 0;
  }
  return *this;
}

namespace {

dds_entity_t CreateParticipant(dds_domainid_t domain) {
  static const char kEnclave[] = "enclave=/;";
  const Qos qos(dds_create_qos());
  dds_qset_userdata(qos.get(), kEnclave, sizeof kEnclave - 1);
  return Check(dds_create_participant(domain, qos.get(), nullptr), "dds_create_participant");
}

}  // namespace

Participant::Participant(dds_domainid_t domain) : participant_(CreateParticipant(domain)) {}

std::string Participant::NextServiceClientId() const {
  dds_guid_t guid;
  Check(dds_get_guid(participant_.get(), &guid), "dds_get_guid");
  const std::uint32_t n = ++service_client_count_;
  unsigned char id[16];
  for (int i = 0; i < 12; ++i) id[i] = guid.v[i];
  for (int i = 0; i < 4; ++i) id[12 + i] = static_cast<unsigned char>(n >> (8 * (3 - i)));
  std::string out;
  char hex[4];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(hex, sizeof hex, i == 0 ? "%2x" : ".%x", id[i]);
    out += hex;
  }
  return out;
}

std::string UserDataValue(const std::string& user_data, const std::string& key) {
  std::size_t at = 0;
  while (at < user_data.size()) {
    std::size_t end = user_data.find(';', at);
    if (end == std::string::npos) end = user_data.size();
    const std::size_t eq = user_data.find('=', at);
    if (eq < end && user_data.compare(at, eq - at, key) == 0)
      return user_data.substr(eq + 1, end - eq - 1);
    at = end + 1;
  }
  return "";
}

namespace detail {

WriterBase::WriterBase(const Participant& participant, const dds_topic_descriptor_t* desc,
                       const std::string& ros_name, QosProfile qos_profile,
                       const std::string& user_data, bool wire_name)
    : topic_name_(wire_name ? ros_name : RosTopicName(ros_name)) {
  // When a call below throws, the QoS and the entities created so far (members) are
  // deleted on the way out.
  const Qos qos = MakeQos(qos_profile, user_data);
  topic_ = Entity(
      Check(dds_create_topic(participant.get(), desc, topic_name_.c_str(), qos.get(), nullptr),
            "dds_create_topic " + topic_name_));
  writer_ = Entity(Check(dds_create_writer(participant.get(), topic_.get(), qos.get(), nullptr),
                         "dds_create_writer " + topic_name_));
}

void WriterBase::WriteSample(const void* sample) const {
  Check(dds_write(writer_.get(), sample), "dds_write " + topic_name_);
}

std::uint32_t WriterBase::MatchedReaders() const {
  dds_publication_matched_status_t status;
  Check(dds_get_publication_matched_status(writer_.get(), &status),
        "matched status " + topic_name_);
  return status.current_count;
}

namespace {

// The owner of a matched endpoint, from its discovery data (null: none).
EndpointOwner OwnerOf(dds_builtintopic_endpoint_t* endpoint) {
  EndpointOwner owner;
  if (!endpoint) return owner;
  for (int i = 0; i < 16; ++i) owner.participant_guid[i] = endpoint->participant_key.v[i];
  void* data = nullptr;
  size_t size = 0;
  if (endpoint->qos && dds_qget_userdata(endpoint->qos, &data, &size) && data)
    owner.client_id = UserDataValue(std::string(static_cast<const char*>(data), size), "clientid");
  dds_free(data);
  dds_builtintopic_free_endpoint(endpoint);
  return owner;
}

}  // namespace

bool WriterBase::MatchesReaderOf(const EndpointOwner& owner) const {
  std::vector<dds_instance_handle_t> handles(16);
  dds_return_t n = dds_get_matched_subscriptions(writer_.get(), handles.data(), handles.size());
  if (n > static_cast<dds_return_t>(handles.size())) {
    handles.resize(static_cast<std::size_t>(n));
    n = dds_get_matched_subscriptions(writer_.get(), handles.data(), handles.size());
  }
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(handles.size()); ++i) {
    if (OwnerOf(dds_get_matched_subscription_data(writer_.get(), handles[i])) == owner) return true;
  }
  return false;
}

std::uint64_t WriterBase::InstanceHandle() const {
  dds_instance_handle_t handle = 0;
  Check(dds_get_instance_handle(writer_.get(), &handle), "dds_get_instance_handle " + topic_name_);
  return handle;
}

bool WriterBase::WaitForAcks(dds_duration_t timeout_ns) const {
  return dds_wait_for_acks(writer_.get(), timeout_ns) == DDS_RETCODE_OK;
}

std::map<std::string, std::uint64_t> WriterBase::Statistics() const {
  std::map<std::string, std::uint64_t> out;
  dds_statistics* stats = dds_create_statistics(writer_.get());
  if (!stats) return out;
  dds_refresh_statistics(stats);
  for (size_t i = 0; i < stats->count; ++i) {
    const dds_stat_keyvalue& kv = stats->kv[i];
    out[kv.name] = kv.kind == DDS_STAT_KIND_UINT32 ? kv.u.u32 : kv.u.u64;
  }
  dds_delete_statistics(stats);
  return out;
}

ReaderBase::ReaderBase(const Participant& participant, const dds_topic_descriptor_t* desc,
                       const std::string& ros_name, QosProfile qos_profile,
                       const std::string& user_data, bool wire_name)
    : topic_name_(wire_name ? ros_name : RosTopicName(ros_name)) {
  // As the writer's: nothing created here outlives a call that throws.
  const Qos qos = MakeQos(qos_profile, user_data);
  topic_ = Entity(
      Check(dds_create_topic(participant.get(), desc, topic_name_.c_str(), qos.get(), nullptr),
            "dds_create_topic " + topic_name_));
  reader_ = Entity(Check(dds_create_reader(participant.get(), topic_.get(), qos.get(), nullptr),
                         "dds_create_reader " + topic_name_));
  waitset_ = Entity(Check(dds_create_waitset(participant.get()), "dds_create_waitset"));
  condition_ =
      Entity(Check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "readcondition"));
  Check(dds_waitset_attach(waitset_.get(), condition_.get(), reader_.get()), "dds_waitset_attach");
}

bool ReaderBase::TakeSample(void* sample, dds_time_t* source_timestamp_ns,
                            EndpointOwner* writer_owner) const {
  void* samples[1] = {sample};
  dds_sample_info_t info;
  // Skips the sample-less notices (a writer gone), which carry no data.
  for (;;) {
    const dds_return_t n =
        Check(dds_take(reader_.get(), samples, &info, 1, 1), "dds_take " + topic_name_);
    if (n <= 0) return false;
    if (info.valid_data) {
      *source_timestamp_ns = info.source_timestamp;
      if (writer_owner)
        *writer_owner =
            OwnerOf(dds_get_matched_publication_data(reader_.get(), info.publication_handle));
      return true;
    }
  }
}

void ReaderBase::SetListener(void (*on_data)(void* context), void* context) {
  // Off first: dds_set_listener returns once a callback in progress has finished, so the
  // old context is no longer used when this returns.
  Check(dds_set_listener(reader_.get(), nullptr), "dds_set_listener " + topic_name_);
  on_data_ = on_data;
  on_data_context_ = context;
  if (!on_data) return;
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, [](dds_entity_t, void* arg) {
    const ReaderBase* reader = static_cast<const ReaderBase*>(arg);
    if (reader->on_data_) reader->on_data_(reader->on_data_context_);
  });
  const dds_return_t rc = dds_set_listener(reader_.get(), listener);
  dds_delete_listener(listener);
  Check(rc, "dds_set_listener " + topic_name_);
}

std::uint32_t ReaderBase::MatchedWriters() const {
  dds_subscription_matched_status_t status;
  Check(dds_get_subscription_matched_status(reader_.get(), &status),
        "matched status " + topic_name_);
  return status.current_count;
}

bool ReaderBase::Wait(dds_duration_t timeout_ns) const {
  return Check(dds_waitset_wait(waitset_.get(), nullptr, 0, timeout_ns), "dds_waitset_wait") > 0;
}

}  // namespace detail

}  // namespace mdock::transport
