// `mdock calibrate`: flist and seu measured in the simulated world the way the paper
// pre-measures them on the robot: the child put at the criterion distance at several
// angles around the benchmark, the features extracted from the rendered images.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mdock/config/calibration_file.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::sim {

struct CalibrationSample {
  double angle_deg = 0.0;   // the child's bearing from the entry axis, seen from Ih
  double distance_m = 0.0;  // from the camera's ground point to E
  bool found = false;
  double uh_px = 0.0, kh = 0.0, su_px = 0.0;
  double model_kh = 0.0, model_su_px = 0.0;  // eq. 6 and the projection, for comparison
};

// The child's pose in W (mother at the origin, yaw 0) with its camera's ground point at
// distance_m from E, at angle_deg from the entry axis (positive: to the mother's left),
// looking at E.
Pose2 CalibrationPose(const WorldConfig& config, double distance_m, double angle_deg);

// Renders with the ideal profile and extracts with the fast detector. Throws
// std::runtime_error when the benchmark is not found head-on at de (no seu) or at no
// angle of the matching distance.
config::CalibrationFile CalibrateInSimulation(const WorldConfig& config,
                                              std::vector<CalibrationSample>* samples = nullptr);

// The calibration file's header comment: how it was measured (config_path: the world file
// given, "" for the built-in one).
std::string CalibrationHeader(const std::string& config_path);
// The angles (deg) at which the benchmark was not found, ", "-separated; "" when none.
std::string MissingAngles(const std::vector<CalibrationSample>& samples);
// `mdock calibrate --json`: seu, de, the matching distance and every sample beside the model.
nlohmann::ordered_json CalibrationJson(const config::CalibrationFile& file,
                                       const std::vector<CalibrationSample>& samples);
// The table `mdock calibrate --out FILE` prints.
std::string FormatCalibrationTable(const config::CalibrationFile& file,
                                   const std::vector<CalibrationSample>& samples,
                                   const std::string& out_path);

// The calibration a run in this world uses: the file given, else the world file's
// calibration_file; with neither (the built-in world), measured now, as `mdock calibrate`
// would. A file must describe this world (its distances) and suit both task machines.
// Throws config::ConfigError naming the file, or std::runtime_error.
control::Calibration CalibrationForWorld(const WorldConfig& config, const std::string& world_path,
                                         const std::string& calibration_path);

}  // namespace mdock::sim
