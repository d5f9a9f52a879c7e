// The simulator's configuration: the team's (config::TeamConfig's sections: the camera, the
// paper's geometry and eq. 7, the detector, the bodies, the simulation rate, the robots'
// tuning), the room, the noise profiles and the calibration set-up, from one YAML file
// (config/world.yaml), validated once with every bad field reported in one message.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdock/config/simulation_config.hpp"
#include "mdock/config/system_config.hpp"
#include "mdock/config/team_config.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/sim/noise_profile.hpp"
#include "mdock/sim/world.hpp"

namespace mdock::sim {

using config::SimulationConfig;

// How `mdock calibrate` records flist and seu (Remark 2, eq. 7): the child placed with its
// camera at matching_distance_m from Ih, looking at it, at angles from the entry axis of
// -max_angle_deg .. +max_angle_deg in steps of angle_step_deg; and at
// docking.criterion_distance_cm head-on for seu.
struct CalibrationSetup {
  double matching_distance_m = 0.45;
  double max_angle_deg = 60.0;
  double angle_step_deg = 5.0;

  // de_m: flist is recorded no nearer than the criterion distance.
  template <class Archive>
  void Serialize(Archive& a, double de_m) {
    a.Field("matching_distance_m", matching_distance_m, util::In(de_m, 5.0));
    a.Field("max_angle_deg", max_angle_deg, util::In(0.0, 85.0));
    a.Field("angle_step_deg", angle_step_deg, util::In(0.1, 90.0));
  }
};

struct WorldConfig {
  config::SystemConfig system;
  WorldSpec world;
  SimulationConfig simulation;
  CalibrationSetup calibration;
  std::map<std::string, NoiseProfile> profiles;  // at least "realistic", "harsh" and "ideal"
  // The named profile; throws std::invalid_argument for one the file does not define.
  const NoiseProfile& Profile(const std::string& name) const;
  // The profiles' names, ", "-separated in order ("harsh, ideal, realistic"), for messages.
  std::string ProfileNames() const;
  // The task machines' gains, speeds and timeouts (the `control` section). The camera,
  // mount, tolerances, calibration and the station's geometry are filled in from the rest
  // of the world by robot::ChildTaskParamsFor / MotherTaskParamsFor; what is set here is
  // the robots' tuning.
  control::ChildTaskParams child;
  control::MotherTaskParams mother;
  robot::SafetyMargins margins;  // control.margins
  double input_timeout_s = 0.2;  // control.watchdogs: the child's
  std::string source_dir;        // directory of the file it was loaded from ("" for defaults)

  // The defaults of config/world.yaml: a world in which Table 1's geometry is consistent.
  static WorldConfig Defaults();

  // The one description of the file: the team's sections, with the room, the calibration
  // set-up and the profiles.
  template <class Archive>
  void Serialize(Archive& a) {
    const double reach_m = config::MotherReachM(world);
    const double de_m = system.docking.criterion_distance_cm / 100.0;
    config::SerializeWorldFile(
        a, system, world, simulation, {child, mother, margins, input_timeout_s},
        [&](auto& w) {
          w.Section("room", [&](auto& r) { world.room.Serialize(r, reach_m + 0.5); });
        },
        [&](auto& top) {
          top.Section("calibration", [&](auto& c) { calibration.Serialize(c, de_m); });
          top.Map("profiles", profiles, [](const std::string& name) {
            if (name == "ideal") return IdealProfile();
            return name == "harsh" ? HarshProfile() : RealisticProfile();
          });
        });
  }

  std::vector<std::string> Validate() const;

  // What the robots' computers are configured with, in SI units (config::MakeRobotConfig).
  robot::RobotConfig robot() const;

  // The calibration file's path, resolved against source_dir.
  std::string CalibrationPath() const;
};

WorldConfig LoadWorldConfig(const std::string& path);
WorldConfig ParseWorldConfig(const std::string& yaml_text, const std::string& source_name,
                             const std::string& source_dir);
// From a document already parsed (config::LoadYamlDocument): a large file is parsed once.
WorldConfig ParseWorldDocument(const YAML::Node& root, const std::string& source_name,
                               const std::string& source_dir);

// The effective configuration as a world file (defaults included, the calibration file's
// path resolved) that loads back to the same values.
std::string DumpWorldConfig(const WorldConfig& config);

}  // namespace mdock::sim
