// The --config and --calibration options of the simulator's subcommands.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "mdock/sim/calibration_run.hpp"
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

// sim::CalibrationForWorld, or one line on stderr (with how to make the missing file).
inline std::optional<control::Calibration> LoadCalibrationOrReport(
    const sim::WorldConfig& world, const std::string& world_path,
    const std::string& calibration_path, const char* command) {
  try {
    return sim::CalibrationForWorld(world, world_path, calibration_path);
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what()
              << (calibration_path.empty()
                      ? " (make it with `mdock calibrate --config " + world_path + " --out " +
                            world.CalibrationPath() + "`)"
                      : std::string())
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

// The robots' processes given no files: the built-in world's calibration, measured as
// `mdock calibrate` would.
inline std::optional<control::Calibration> SimulatedCalibration(const config::TeamConfig&) {
  return sim::CalibrateInSimulation(sim::WorldConfig::Defaults()).calibration;
}

}  // namespace mdock::app
