// The --config and --calibration options of the simulator's subcommands.
#pragma once

#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include "mdock/config/calibration_file.hpp"
#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

// The built-in defaults are config/world.yaml's values.
inline std::optional<sim::WorldConfig> LoadWorldOrReport(const std::string& path,
                                                         const char* command) {
  if (path.empty()) return sim::WorldConfig::Defaults();
  try {
    return sim::LoadWorldConfig(path);
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

// The calibration: the file given, else the world file's calibration_file; with neither
// (built-in world), measured now in the simulated world, as `mdock calibrate` would.
inline std::optional<control::Calibration> LoadCalibrationOrReport(
    const sim::WorldConfig& world, const std::string& world_path,
    const std::string& calibration_path, const char* command) {
  std::string path = calibration_path;
  if (path.empty() && !world_path.empty()) path = world.CalibrationPath();
  try {
    if (path.empty()) return sim::CalibrateInSimulation(world).calibration;
    control::Calibration calibration = config::LoadCalibrationFile(path).calibration;
    // The file must describe this world: flist and seu were recorded at its distances, and
    // the task parameters derived from both must be usable.
    std::vector<std::string> problems;
    const double de_m = world.system.docking.criterion_distance_cm / 100.0;
    if (std::abs(calibration.criterion_distance_m - de_m) > 1e-3) {
      problems.push_back("calibration.criterion_distance_m: " +
                         std::to_string(calibration.criterion_distance_m) +
                         " is not the world's docking.criterion_distance_cm / 100 = " +
                         std::to_string(de_m));
    }
    if (std::abs(calibration.matching_distance_m - world.calibration.matching_distance_m) > 1e-3) {
      problems.push_back("calibration.matching_distance_m: " +
                         std::to_string(calibration.matching_distance_m) +
                         " is not the world's calibration.matching_distance_m = " +
                         std::to_string(world.calibration.matching_distance_m));
    }
    if (problems.empty()) {
      const robot::RobotConfig robot = world.robot();
      const control::ChildTaskParams child =
          robot::ChildTaskParamsFor(robot, calibration, control::DockingMode::kCoordinated);
      const control::MotherTaskParams mother =
          robot::MotherTaskParamsFor(robot, calibration, control::DockingMode::kCoordinated);
      for (const std::string& q : child.Validate()) problems.push_back("child task: " + q);
      for (const std::string& q : mother.Validate()) problems.push_back("mother task: " + q);
    }
    if (!problems.empty()) throw config::ConfigError(path, problems);
    return calibration;
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what()
              << (calibration_path.empty() ? " (make it with `mdock calibrate --config " +
                                                 world_path + " --out " + path + "`)"
                                           : std::string())
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace mdock::app
