// What the team's robots are configured with, as the world file holds it: the paper's
// camera, geometry, eq. 7 and detector (cm and degrees, as in the paper), the bodies of the
// `world` section, the `simulation` rate and time limit, and the robots' tuning under
// `control`. The simulator's world file adds the room, the noise profiles and the
// calibration set-up (sim::WorldConfig); a robot reads the same file and skips them.
// MakeRobotConfig turns it into the SI robot::RobotConfig, the one place that converts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mdock/config/simulation_config.hpp"
#include "mdock/config/system_config.hpp"
#include "mdock/config/team_spec.hpp"
#include "mdock/config/yaml_archive.hpp"
#include "mdock/control/calibration.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::config {

// The `control` section: the robots' tuning, the margins they keep, their watchdogs.
struct ControlSection {
  control::ChildTaskParams& child;
  control::MotherTaskParams& mother;
  robot::SafetyMargins& margins;
  double& input_timeout_s;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Section("child", child);
    a.Section("mother", mother);
    a.Section("margins", margins);
    a.Section("watchdogs", [this](auto& w) {
      w.Field("input_timeout_s", input_timeout_s, util::In(0.0, 60.0, util::Bound::kOpen));
    });
  }
};

// The sections of a world file in their order; in_world(a) adds to the `world` section
// (the room), at_top(a) the sections between `simulation` and `control` (calibration,
// profiles). One composition for the robots' reader and the simulator's.
template <class Archive, class InWorld, class AtTop>
void SerializeWorldFile(Archive& a, SystemConfig& system, TeamSpec& team,
                        SimulationConfig& simulation, ControlSection robots, InWorld&& in_world,
                        AtTop&& at_top) {
  a.Section("camera", system.camera);
  a.Section("geometry", system.geometry);
  a.Section("docking", [&](auto& d) {
    system.docking.SerializeTolerances(d);
    d.Skip("criterion_su_px");  // measured in a world: the calibration file's (CheckWorldFileKeys)
  });
  a.Section("detector", system.detector);
  a.Section("world", [&](auto& w) {
    team.Serialize(w);
    in_world(w);
  });
  a.Section("simulation", simulation);
  at_top(a);
  a.Section("control", robots);
}

// be and bc come from the paper's geometry section: one value each.
void ApplyPaperWidths(const SystemConfig& system, TeamSpec& team);

// A world file's keys that have a better message than "unknown key".
void CheckWorldFileKeys(const YAML::Node& root, std::vector<std::string>& problems);

// A world file read into Config (TeamConfig, or the simulator's WorldConfig): its defaults,
// the file's values over them, be and bc from the paper's geometry, then every problem,
// the file's and the values', in one ConfigError naming the file.
template <class Config>
Config ParseWorldDocument(const YAML::Node& root, const std::string& source_name,
                          const std::string& source_dir) {
  Config c = Config::Defaults();
  c.source_dir = source_dir;
  std::vector<std::string> problems;
  CheckWorldFileKeys(root, problems);
  if (root.IsMap()) YamlReader::ReadMapping(root, "", c, problems);
  ApplyPaperWidths(c.system, c.world);
  // Fields that failed to parse kept their defaults, so validating the rest adds no false
  // reports.
  for (std::string& q : c.Validate()) problems.push_back(std::move(q));
  if (!problems.empty()) throw ConfigError(source_name, problems);
  return c;
}
template <class Config>
Config ParseWorldFile(const std::string& yaml_text, const std::string& source_name,
                      const std::string& source_dir) {
  return ParseWorldDocument<Config>(LoadYamlDocument(yaml_text, source_name), source_name,
                                    source_dir);
}

struct TeamConfig {
  SystemConfig system;
  TeamSpec world;
  SimulationConfig simulation;
  control::ChildTaskParams child;    // the tuning: control.child
  control::MotherTaskParams mother;  // control.mother
  robot::SafetyMargins margins;      // control.margins
  double input_timeout_s = 0.2;      // control.watchdogs: the child's
  std::string source_dir;            // of the file it was loaded from ("" for the defaults)

  // The defaults of config/world.yaml: Table 1 in a world in which it is consistent
  // (h = 12 cm; see the README, "The default world").
  static TeamConfig Defaults();

  template <class Archive>
  void Serialize(Archive& a) {
    SerializeWorldFile(
        a, system, world, simulation, {child, mother, margins, input_timeout_s},
        [](auto& w) { w.Skip("room"); },
        [](auto& top) {
          top.Skip("calibration");
          top.Skip("profiles");
        });
  }

  // The ranges of every field, and the consistency of the paper's parameters with the
  // bodies (h, be and bc, the plate between the walls, H_GS in view at de).
  std::vector<std::string> Validate() const;

  // The calibration file's path, resolved against source_dir.
  std::string CalibrationPath() const;
};

// Every problem of the team's values beyond their ranges (the consistency above).
std::vector<std::string> CheckTeamConsistency(const SystemConfig& system, const TeamSpec& team);

// The SI configuration of the robots' computers.
robot::RobotConfig MakeRobotConfig(const SystemConfig& system, const TeamSpec& team,
                                   const SimulationConfig& simulation,
                                   const control::ChildTaskParams& child,
                                   const control::MotherTaskParams& mother,
                                   const robot::SafetyMargins& margins, double input_timeout_s);
inline robot::RobotConfig MakeRobotConfig(const TeamConfig& c) {
  return MakeRobotConfig(c.system, c.world, c.simulation, c.child, c.mother, c.margins,
                         c.input_timeout_s);
}

// Missing keys keep their defaults; unknown and repeated keys are errors. Throws ConfigError
// naming the file and every bad field.
TeamConfig LoadTeamConfig(const std::string& path);
TeamConfig ParseTeamConfig(const std::string& yaml_text, const std::string& source_name,
                           const std::string& source_dir);

// A calibration file for these robots: flist and seu recorded at their criterion distance,
// usable by both task machines. Throws ConfigError naming the file and every problem.
control::Calibration LoadRobotCalibration(const robot::RobotConfig& robot, const std::string& path);

// What a robot's process is given: the world file (empty: the defaults) and a calibration
// file (empty: the world file's simulation.calibration_file; none with neither).
struct RobotFiles {
  TeamConfig team;
  robot::RobotConfig robot;
  std::string calibration_path;                     // "" when there is none
  std::optional<control::Calibration> calibration;  // loaded from calibration_path
};
// Throws ConfigError naming the file and every problem.
RobotFiles LoadRobotFiles(const std::string& config_path, const std::string& calibration_path);

// The directory of a file's path ("." for a bare name).
std::string DirectoryOf(const std::string& path);
// file resolved against dir (as it is, when absolute or when dir is "").
std::string ResolvePath(const std::string& dir, const std::string& file);

}  // namespace mdock::config
