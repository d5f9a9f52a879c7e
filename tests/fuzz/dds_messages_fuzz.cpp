// Fuzz target: every message mdock receives over DDS, down the path a sample from the
// network takes: its serialized bytes (the 4-byte CDR encapsulation header first) into
// Cyclone DDS's deserializer (ddsi_serdata_from_ser_iov: the checks it makes of a sample off
// the wire), to the IDL's C struct, through our codec (transport/codec.hpp, team_codec.hpp),
// and a features message on into the mother's task machine. The first byte chooses the
// message type. Checked: no crash or sanitizer report, and a codec that accepts a message
// gives finite numbers to the task machine or refuses it.
//
// MDOCK_FUZZ_WRITE_SEEDS=DIR writes one valid sample of each type to DIR (the seed corpus).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "mdock/config/team_config.hpp"
#include "mdock/control/calibration.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/transport/action_types.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"
#include "mdock/transport/team_codec.hpp"

namespace mdock::transport {
namespace {

using fuzz::Check;

struct Context {
  Participant participant;
  robot::RobotConfig config = config::MakeRobotConfig(config::TeamConfig::Defaults());
  control::Calibration calibration =
      control::ModelCalibration(config.camera, config.mount(), config.team.benchmark_width_m, 0.45,
                                config.criterion_distance_m);
};

Context& Ctx() {
  static Context* context = [] {
    UseLoopbackUnlessConfigured();
    return new Context();  // lives as long as the process: Cyclone's entities with it
  }();
  return *context;
}

// The sertype Cyclone made for T's topic (one topic per type, made at the first use).
// Cyclone 0.10 has no call that returns it: a sample written to a reader of the topic and
// taken back serialized (dds_takecdr) carries it.
template <class T>
const ddsi_sertype* SertypeOf() {
  static const ddsi_sertype* sertype = [] {
    const std::string name = std::string("fuzz_") + DdsType<T>::descriptor()->m_typename;
    std::string topic_name;
    for (char c : name) topic_name += (c == ':' ? '_' : c);
    const dds_entity_t participant = Ctx().participant.get();
    // As transport/dds.cpp makes every topic: XCDR1 only, as ROS 2 sends it.
    dds_qos_t* qos = dds_create_qos();
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const dds_entity_t topic =
        dds_create_topic(participant, DdsType<T>::descriptor(), topic_name.c_str(), qos, nullptr);
    dds_delete_qos(qos);
    const dds_entity_t reader = dds_create_reader(participant, topic, nullptr, nullptr);
    const dds_entity_t writer = dds_create_writer(participant, topic, nullptr, nullptr);
    if (topic < 0 || reader < 0 || writer < 0)
      fuzz::Fail("cannot make a topic's reader and writer");
    T sample;
    std::memset(&sample, 0, sizeof sample);
    if (dds_write(writer, &sample) != DDS_RETCODE_OK) fuzz::Fail("cannot write a sample");
    ddsi_serdata* data = nullptr;
    dds_sample_info_t info;
    for (int i = 0; i < 500 && dds_takecdr(reader, &data, 1, &info, 0) != 1; ++i) {
      dds_sleepfor(DDS_MSECS(2));
    }
    if (data == nullptr) fuzz::Fail("the written sample did not arrive");
    const ddsi_sertype* st = ddsi_sertype_ref(data->type);
    ddsi_serdata_unref(data);
    dds_delete(writer);
    dds_delete(reader);
    return st;
  }();
  return sertype;
}

// Deserializes as Cyclone does a sample off the wire; calls use(sample) if it was accepted.
// Cyclone DDS 0.10.2 (Debian 12's) accepts an XCDR2-encoded sample of these types
// (encapsulation 0x0006-0x000b) and then reads it out of bounds (found here: a
// heap-buffer-overflow in dds_stream_read_sample on an Odometry in CDR2_LE; the same bytes
// as CDR_LE are refused). ROS 2 and mdock send and accept XCDR1 only, so only a hostile
// peer gets there, and the fix is upstream's (its deserializer was reworked after 0.10).
// Such samples are left out here so that the run goes on to find what is ours.
bool IsXcdr2(const std::uint8_t* bytes, std::size_t size) {
  if (size < 2) return false;
  const int encoding = bytes[0] << 8 | bytes[1];
  return encoding >= 0x0006 && encoding <= 0x000b;
}

template <class T, class Use>
void Receive(const std::uint8_t* bytes, std::size_t size, Use use) {
  if (IsXcdr2(bytes, size)) return;
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<std::uint8_t*>(bytes);
  iov.iov_len = static_cast<ddsrt_iov_len_t>(size);
  ddsi_serdata* data = ddsi_serdata_from_ser_iov(SertypeOf<T>(), SDK_DATA, 1, &iov, size);
  if (data == nullptr) return;  // refused by the deserializer: dropped, as on the wire
  T sample;
  std::memset(&sample, 0, sizeof sample);
  const bool ok = ddsi_serdata_to_sample(data, &sample, nullptr, nullptr);
  ddsi_serdata_unref(data);
  if (ok) use(sample);
  dds_sample_free(&sample, DdsType<T>::descriptor(), DDS_FREE_CONTENTS);
}

bool Finite(const control::FeatureMessage& m) {
  return std::isfinite(m.capture_time_s) && std::isfinite(m.features.uh_px) &&
         std::isfinite(m.features.vh_px) && std::isfinite(m.features.kh) &&
         std::isfinite(m.features.su_px);
}

void Features(const mdock_msgs_msg_dds__ImageFeatures_& w) {
  control::FeatureMessage m;
  if (!FeatureMessageFromWire(w, &m)) return;
  Check(Finite(m), "the features codec passed a number that is not finite");
  Context& c = Ctx();
  robot::MotherRobot mother(c.config, c.calibration, control::DockingMode::kCoordinated);
  robot::MotherInputs in;
  in.message_arrived = true;
  in.message = m;
  in.stamp_clock_s = m.capture_time_s;
  in.steady_s = in.message_arrival_steady_s = 1.0;
  in.dt_s = 1.0 / 15.0;
  const robot::MotherOutputs out = mother.Step(in);
  Check(std::isfinite(out.omega_radps), "the mother's turn is not finite");
}

void Odometry(const nav_msgs_msg_dds__Odometry_& w) {
  const PlanarOdometry o = OdometryFromWire(w);
  double distance_m = 0, yaw_rad = 0;
  OdometryIncrement(PlanarOdometry{}, o, &distance_m, &yaw_rad);
}

using Handler = void (*)(const std::uint8_t*, std::size_t);

template <class T, void (*kUse)(const T&)>
void Handle(const std::uint8_t* bytes, std::size_t size) {
  Receive<T>(bytes, size, kUse);
}
template <class T>
void Ignore(const T&) {}  // Cyclone's deserializer alone (the action layer's own types)

void TaskState(const mdock_msgs_msg_dds__TaskState_& w) {
  TaskReport r;
  TaskReportFromWire(w, &r);
}
void PlatformState(const mdock_msgs_msg_dds__PlatformState_& w) { PlatformReadingFromWire(w); }
void PlatformCommand(const mdock_msgs_msg_dds__PlatformCommand_& w) {
  control::PlatformCommand c;
  int capsule = 0;
  PlatformCommandFromWire(w, &c, &capsule);
}
void Twist(const geometry_msgs_msg_dds__Twist_& w) { ChildCommandFromTwist(w); }
void MotherStatus(const mdock_msgs_msg_dds__MotherStatus_& w) {
  control::MotherStatus s;
  MotherStatusFromWire(w, &s);
}
void Mission(const mdock_msgs_msg_dds__StationMission_& w) {
  MissionMessage m;
  MissionFromWire(w, &m);
}
void Station(const mdock_msgs_msg_dds__StationState_& w) {
  StationReport r;
  StationFromWire(w, &r);
}
void Scan(const sensor_msgs_msg_dds__LaserScan_& w) {
  robot::RangeScan s;
  RangeScanFromWire(w, &s);
}

const Handler kHandlers[] = {
    &Handle<mdock_msgs_msg_dds__ImageFeatures_, &Features>,
    &Handle<nav_msgs_msg_dds__Odometry_, &Odometry>,
    &Handle<mdock_msgs_msg_dds__TaskState_, &TaskState>,
    &Handle<mdock_msgs_msg_dds__PlatformState_, &PlatformState>,
    &Handle<mdock_msgs_msg_dds__PlatformCommand_, &PlatformCommand>,
    &Handle<geometry_msgs_msg_dds__Twist_, &Twist>,
    &Handle<mdock_msgs_msg_dds__MotherStatus_, &MotherStatus>,
    &Handle<mdock_msgs_msg_dds__StationMission_, &Mission>,
    &Handle<mdock_msgs_msg_dds__StationState_, &Station>,
    &Handle<sensor_msgs_msg_dds__LaserScan_, &Scan>,
    &Handle<action_msgs_msg_dds__GoalStatusArray_, &Ignore<action_msgs_msg_dds__GoalStatusArray_>>,
    &Handle<action_msgs_srv_dds__CancelGoal_Request_,
            &Ignore<action_msgs_srv_dds__CancelGoal_Request_>>,
    &Handle<mdock_msgs_action_dds__Retrieve_SendGoal_Request_,
            &Ignore<mdock_msgs_action_dds__Retrieve_SendGoal_Request_>>,
    &Handle<mdock_msgs_action_dds__Deploy_SendGoal_Request_,
            &Ignore<mdock_msgs_action_dds__Deploy_SendGoal_Request_>>,
    &Handle<mdock_msgs_action_dds__Dock_SendGoal_Request_,
            &Ignore<mdock_msgs_action_dds__Dock_SendGoal_Request_>>,
};
constexpr std::size_t kTypes = sizeof kHandlers / sizeof kHandlers[0];

// One sample's serialized bytes, as a writer would send them.
template <class T>
std::vector<std::uint8_t> Serialize(const T& sample) {
  ddsi_serdata* data = ddsi_serdata_from_sample(SertypeOf<T>(), SDK_DATA, &sample);
  if (data == nullptr) fuzz::Fail("cannot serialize a seed");
  std::vector<std::uint8_t> bytes(ddsi_serdata_size(data));
  ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(data);
  return bytes;
}

template <class T>
T Zeroed() {
  T t;
  std::memset(&t, 0, sizeof t);
  return t;
}

void WriteSeed(const std::string& dir, std::size_t type, const std::vector<std::uint8_t>& bytes) {
  const std::string path = dir + "/seed_" + std::to_string(type);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fuzz::Fail("cannot write a seed");
  const auto t = static_cast<std::uint8_t>(type);
  std::fwrite(&t, 1, 1, f);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

void WriteSeeds(const std::string& dir) {
  control::FeatureMessage m;
  m.seq = 7;
  m.capture_time_s = 12.5;
  m.features = {true, 320.0, 200.0, 0.05, 120.0};
  m.child_state = control::ChildState::kMatching;
  WriteSeed(dir, 0, Serialize(WireFromFeatureMessage(m)));
  PlanarOdometry o;
  o.x_m = 0.3;
  o.yaw_rad = 0.2;
  WriteSeed(dir, 1, Serialize(WireFromOdometry(o, 3.0)));
  WriteSeed(dir, 2, Serialize(Zeroed<mdock_msgs_msg_dds__TaskState_>()));
  WriteSeed(dir, 3, Serialize(WireFromPlatformReading(robot::PlatformReading{}, 1.0)));
  WriteSeed(dir, 4, Serialize(WireFromPlatformCommand(control::PlatformCommand::kRaise, 1.0, 2)));
  control::ChildCommand c;
  c.v_mps = 0.1;
  WriteSeed(dir, 5, Serialize(TwistFromChildCommand(c)));
  WriteSeed(dir, 6, Serialize(WireFromMotherStatus(control::MotherStatus{})));
  WriteSeed(dir, 7, Serialize(Zeroed<mdock_msgs_msg_dds__StationMission_>()));
  WriteSeed(dir, 8, Serialize(Zeroed<mdock_msgs_msg_dds__StationState_>()));
  robot::RangeScan scan;
  std::array<float, robot::RangeScan::kMaxBeams> storage{};
  WriteSeed(dir, 9, Serialize(WireFromRangeScan(scan, 2.0, "ring", 1.0, &storage)));
  WriteSeed(dir, 10, Serialize(Zeroed<action_msgs_msg_dds__GoalStatusArray_>()));
  WriteSeed(dir, 11, Serialize(Zeroed<action_msgs_srv_dds__CancelGoal_Request_>()));
  WriteSeed(dir, 12, Serialize(Zeroed<mdock_msgs_action_dds__Retrieve_SendGoal_Request_>()));
  WriteSeed(dir, 13, Serialize(Zeroed<mdock_msgs_action_dds__Deploy_SendGoal_Request_>()));
  WriteSeed(dir, 14, Serialize(Zeroed<mdock_msgs_action_dds__Dock_SendGoal_Request_>()));
}

}  // namespace
}  // namespace mdock::transport

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (const char* dir = std::getenv("MDOCK_FUZZ_WRITE_SEEDS")) mdock::transport::WriteSeeds(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  mdock::transport::kHandlers[data[0] % mdock::transport::kTypes](data + 1, size - 1);
  return 0;
}
