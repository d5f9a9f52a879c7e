// The world file's `simulation` section: the control rate (one step per camera frame, which
// the robots run at too), the physics, the run's time limit and the calibration file.
#pragma once

#include <string>

#include "mdock/util/fields.hpp"

namespace mdock::config {

struct SimulationConfig {
  double camera_rate_hz = 15.0;  // one control step per camera frame
  int physics_substeps = 4;      // kinematics and contact checks per control step
  double max_time_s = 180.0;     // a run not ended by then fails, "timeout"; the child's whole task
  double platform_lift_time_s = 1.5;                  // the platform's travel, up or down
  std::string calibration_file = "calibration.yaml";  // relative to the world file

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("camera_rate_hz", camera_rate_hz, In(1.0, 200.0));
    a.Field("physics_substeps", physics_substeps, In(1.0, 100.0));
    a.Field("max_time_s", max_time_s, In(0.0, 36000.0, Bound::kOpen));
    a.Field("platform_lift_time_s", platform_lift_time_s, In(0.0, 60.0));
    a.Field("calibration_file", calibration_file);
  }
};

}  // namespace mdock::config
