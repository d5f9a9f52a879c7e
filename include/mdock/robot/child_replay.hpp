// A docking recorded as the child had it, to replay through ChildRobot elsewhere (the
// Cortex-M7 firmware's --replay): `mdock simulate --out DIR --record-frames` writes, in
// DIR/replay,
//   robot.txt    the child's configuration, calibration and mode, one "key value" a line;
//   inputs.txt   per step one line of its inputs (clocks, odometry, platform, proximity
//                ring, the mother's status), and whether a frame came;
//   frames/      that step's camera frame, NNNNNN.raw (packed, in the camera's format);
//   outputs.txt  per step one line of what it did (frame use, state, transition, command).
// Doubles are written as their 64 IEEE-754 bits in hex, so that a replay reads back exactly
// what the robot had, and parsing a step's line needs no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "mdock/control/calibration.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::robot {

// The line of one step's inputs (without the frame's pixels: has_frame says whether one
// came); the characters written (at most size - 1), or -1 when it does not fit.
int FormatReplayInputs(char* buf, std::size_t size, std::uint32_t step, bool has_frame,
                       const ChildInputs& in);
// Parses such a line into *in (its frame and detection left alone); false when malformed.
bool ParseReplayInputs(const char* line, std::uint32_t* step, bool* has_frame, ChildInputs* in);

// The line of what the child did this step (its task state after it).
int FormatReplayOutputs(char* buf, std::size_t size, std::uint32_t step, const ChildOutputs& out,
                        control::ChildState state);

// What the replay needs to build the same child robot.
struct ReplayRobot {
  RobotConfig config;
  control::Calibration calibration;
  control::DockingMode mode = control::DockingMode::kCoordinated;
  vision::PixelFormat frame_format = vision::PixelFormat::kBgr888;
};
// robot.txt's text.
std::string FormatReplayRobot(const ReplayRobot& robot);
// Parses robot.txt's text; on failure a one-line reason naming the key, else "".
std::string ParseReplayRobot(const std::string& text, ReplayRobot* robot);

}  // namespace mdock::robot
