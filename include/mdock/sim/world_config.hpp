// The simulator's configuration: the docking system (camera, geometry, eq. 7, detector),
// the world, the timing, the noise profiles and the calibration set-up, from one YAML file
// (config/world.yaml), validated once with every bad field reported in one message.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdock/config/system_config.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/sim/noise_profile.hpp"
#include "mdock/sim/world.hpp"

namespace mdock::sim {

struct SimulationConfig {
  double camera_rate_hz = 15.0;  // one control step per camera frame
  int physics_substeps = 4;      // kinematics and contact checks per control step
  double max_time_s = 180.0;     // a run that has not ended by then fails with "timeout"
  double platform_lift_time_s = 1.5;  // the platform's travel, up or down
  std::string calibration_file = "calibration.yaml";  // relative to the world file
};

// How `mdock calibrate` records flist and seu (Remark 2, eq. 7): the child placed with its
// camera at matching_distance_m from Ih, looking at it, at angles from the entry axis of
// -max_angle_deg .. +max_angle_deg in steps of angle_step_deg; and at
// docking.criterion_distance_cm head-on for seu.
struct CalibrationSetup {
  double matching_distance_m = 0.45;
  double max_angle_deg = 60.0;
  double angle_step_deg = 5.0;
};

struct WorldConfig {
  config::SystemConfig system;
  WorldSpec world;
  SimulationConfig simulation;
  CalibrationSetup calibration;
  std::map<std::string, NoiseProfile> profiles;  // at least "realistic" and "ideal"
  // The task machines' gains, speeds and timeouts (the `control` section). The camera,
  // mount, tolerances, calibration and the station's geometry are filled in from the rest
  // of the world by robot::ChildTaskParamsFor / MotherTaskParamsFor; what is set here is
  // the robots' tuning.
  control::ChildTaskParams child;
  control::MotherTaskParams mother;
  std::string source_dir;  // directory of the file it was loaded from ("" for defaults)

  // The defaults of config/world.yaml: a world in which Table 1's geometry is consistent.
  static WorldConfig Defaults();

  std::vector<std::string> Validate() const;

  // What the robots' computers are configured with, in SI units: the camera, eq. 7, the
  // detector, the bodies of world.*, the tuning, simulation.camera_rate_hz and max_time_s.
  robot::RobotConfig robot() const;

  // The calibration file's path, resolved against source_dir.
  std::string CalibrationPath() const;
};

WorldConfig LoadWorldConfig(const std::string& path);
WorldConfig ParseWorldConfig(const std::string& yaml_text, const std::string& source_name,
                             const std::string& source_dir);

}  // namespace mdock::sim
