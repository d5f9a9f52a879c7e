// Between a team's messages (the mother's status, her mission, her station's state, the
// proximity rings) and their DDS (ROS 2) wire types.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "mdock/control/mother_task.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock_msgs/msg/MotherStatus.h"
#include "mdock_msgs/msg/StationMission.h"
#include "mdock_msgs/msg/StationState.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace mdock::transport {

mdock_msgs_msg_dds__MotherStatus_ WireFromMotherStatus(const control::MotherStatus& s);
// False (and *out untouched) for a state or id we do not know.
bool MotherStatusFromWire(const mdock_msgs_msg_dds__MotherStatus_& w, control::MotherStatus* out);

// The mission and what the capsules hold at its start (stowed[i]: child i + 1's capsule).
struct MissionMessage {
  std::uint32_t docking_id = 0;
  control::StationMission mission;
  std::array<int, control::kMaxTeamChildren> stowed{};
};
mdock_msgs_msg_dds__StationMission_ WireFromMission(const MissionMessage& m, double stamp_s);
// False for masks beyond the ids, a policy or a capsule we do not know.
bool MissionFromWire(const mdock_msgs_msg_dds__StationMission_& w, MissionMessage* out);

// The station's state as it goes on the wire. Strings point into static storage (state
// names and transition causes).
mdock_msgs_msg_dds__StationState_ WireFromStation(const control::StationTaskState& s, int capsules,
                                                  std::uint32_t docking_id, const char* cause,
                                                  double stamp_s);
// What the wire carries of the station: state, current, the serve's machine state,
// capsule_child and each child's job, capsule, failure, serves, wait_s, finished_s (the
// rest default). False for values we do not know.
struct StationReport {
  std::uint32_t docking_id = 0;
  std::uint32_t peers = 0;
  std::string cause;
  control::StationTaskState station;
};
bool StationFromWire(const mdock_msgs_msg_dds__StationState_& w, StationReport* out);

// A proximity ring as sensor_msgs/LaserScan: beam i at angle_min + i angle_increment,
// angle_min 0, counter-clockwise; +inf where a beam sees nothing (REP 117); a NaN or -inf
// read back is an obstacle at 0 (the safe side). The ranges
// point into *storage, which must outlive the write.
sensor_msgs_msg_dds__LaserScan_ WireFromRangeScan(
    const robot::RangeScan& scan, double range_max_m, const char* frame_id, double stamp_s,
    std::array<float, robot::RangeScan::kMaxBeams>* storage);
// False (and *out untouched) for more beams than a RangeScan holds, or beams not spread
// evenly from 0 around the circle.
bool RangeScanFromWire(const sensor_msgs_msg_dds__LaserScan_& w, robot::RangeScan* out);

}  // namespace mdock::transport
