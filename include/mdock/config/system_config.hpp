// The configuration of the docking system (Table 1 of the paper and the detector's
// parameters) as plain structs with defaults, loaded from YAML and validated once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mdock/geometry/camera.hpp"
#include "mdock/geometry/docking_conditions.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/vision/detector_params.hpp"

namespace mdock::config {

struct CameraConfig {
  int width_px = 640;                 // W
  int height_px = 480;                // H
  double tilt_deg = 15.0;             // theta, upward obliquity
  double fov_diagonal_deg = 61.0;     // theta_f, across the image diagonal
  double optical_deviation_deg = 1.5; // d_delta
};

struct GeometryConfig {
  double benchmark_height_cm = 23.0;  // h, H_GS above the camera
  double entrance_width_cm = 19.0;    // be
  double child_width_cm = 17.0;       // bc
};

struct DockingConfig {
  double tolerance_u_px = 5.0;        // du of eq. 7
  double tolerance_k = 0.02;          // dk of eq. 7
  double criterion_distance_cm = 22.0;  // de
  int criterion_su_px = 203;          // seu
};

struct SystemConfig {
  CameraConfig camera;
  GeometryConfig geometry;
  DockingConfig docking;
  vision::DetectorParams detector;

  // Every problem, one message each, naming the field as in the YAML file.
  std::vector<std::string> Validate() const;

  geometry::CameraIntrinsics intrinsics() const;
  geometry::EntryTolerances entry_tolerances() const;
  geometry::PrecisionInputs precision_inputs() const;
};

// Thrown for a file that cannot be read or parsed, or whose values are invalid; what()
// is one line naming the file and every bad field.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& source, const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Missing keys keep their defaults; unknown keys are errors (they are usually typos).
SystemConfig LoadSystemConfig(const std::string& path);
SystemConfig ParseSystemConfig(const std::string& yaml_text, const std::string& source_name);

}  // namespace mdock::config
