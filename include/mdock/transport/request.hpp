// `mdock request`: a ROS 2 action client of the mother's four actions on rmw_cyclonedds's
// wire. It sends the goal, prints the feedback as a progress line while the goal runs and
// the result table at its end; SIGINT or SIGTERM cancels the goal and waits for the
// cancel's answer and the result. A server that goes away (its endpoints unmatched, or no
// feedback for 1 s while the goal runs) is reported lost.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/transport/mission_goal.hpp"

namespace mdock::transport {

struct RequestOptions {
  MissionKind kind = MissionKind::kRetrieve;
  std::vector<std::uint32_t> child_ids;  // Dock/Undock: one (0 a child alone)
  bool all = false;
  std::string policy;                        // Retrieve's
  std::vector<control::ParkTarget> targets;  // Deploy's target poses (M), in child id order
  std::string ns;                            // the mother's --namespace
  bool json = false;            // the result as one JSON object on stdout (progress on stderr)
  double timeout_s = 0.0;       // 0: none; else cancel the goal after this long
  double server_wait_s = 10.0;  // for the action server to be there
  double lost_after_s = 1.0;    // no feedback this long while executing: the server is lost
};

// Exit codes: 0 every requested child succeeded; 1 the goal ended otherwise (rejected,
// aborted, canceled, timed out); 2 no server (or it did not answer); 3 the server was lost
// mid-goal.
int RunRequest(const RequestOptions& options);

}  // namespace mdock::transport
