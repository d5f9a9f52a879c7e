// The child robot as a DDS process: robot::ChildRobot::Step on every camera frame (from the
// world's image topic, or a camera of its own), its wheel command to child/cmd_vel, its
// features (never the image) to child/features for the mother, its task state for the
// world. It runs until SIGINT or SIGTERM and commands zero velocity on every exit. Its
// proximity ring comes on child/proximity. A team's child (RobotConfig::child_id 1..8)
// speaks on its own namespace, child_<id>/..., and hears the mother's grant and waits on
// mother/status.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "mdock/camera/frame_source.hpp"
#include "mdock/control/calibration.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::transport {

struct ChildNodeOptions {
  std::string ns;                         // prefix of every topic (a ROS 2 namespace)
  std::string log_name = "mdock child";   // how its lines on stderr begin
  camera::FrameSource* camera = nullptr;  // null: the world's child/camera/image_raw
};

// What it reports on exit.
struct ChildNodeReport {
  control::ChildState state = control::ChildState::kLinking;
  control::FailureCause failure = control::FailureCause::kNone;
  robot::ChildCounts counts;          // per docking, and lifetime
  std::uint64_t images_rejected = 0;  // images on the topic not of a usable encoding or layout
  double detect_ms_median = 0.0;      // over the last robot::kDetectionTimeWindow frames
  std::map<std::string, std::uint64_t> features_writer;  // Cyclone's counters (retransmits)
  std::uint64_t bad_messages = 0;  // a proximity scan or mother's status it could not read
  std::uint32_t child_id = 0;
};

// Runs until a stop signal (transport::InstallStopSignals first). Returns 0, or 1 after a
// DDS error (logged on stderr in one line). Throws std::invalid_argument for a
// configuration the robot refuses, before anything starts.
int RunChildNode(const robot::RobotConfig& config, const control::Calibration& calibration,
                 control::DockingMode mode, const ChildNodeOptions& options,
                 ChildNodeReport* report);

}  // namespace mdock::transport
