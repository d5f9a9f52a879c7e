// The child on a small board without a file system (the Cortex-M7 firmware), as
// config/child-m7.yaml gives it to the host's tools: Table 1's robot, with room for 64
// candidate groups instead of 512 (the detector's RAM budget), and the task machine's model
// calibration. mdock-detect --child runs the same child on the host.
#pragma once

#include "mdock/control/child_task.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/vision/detector_params.hpp"
#include "mdock/vision/streaming_detector.hpp"

namespace mdock::robot {

inline vision::DetectorParams BoardDetectorParams() {
  vision::DetectorParams p = vision::StreamingParams({});
  p.max_groups = 64;
  return p;
}

inline RobotConfig BoardChildConfig() {
  RobotConfig c;
  c.detector = BoardDetectorParams();
  return c;
}

inline control::Calibration BoardChildCalibration() {
  return control::ChildTaskParams{}.calibration;
}

}  // namespace mdock::robot
