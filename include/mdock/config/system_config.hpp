// The configuration of the docking system (Table 1 of the paper and the detector's
// parameters) as plain structs with defaults, loaded from YAML and validated once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mdock/config/config_error.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/geometry/docking_conditions.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/util/fields.hpp"
#include "mdock/vision/detector_params.hpp"

namespace YAML {
class Node;
}

namespace mdock::config {

struct CameraConfig {
  int width_px = 640;                  // W
  int height_px = 480;                 // H
  double tilt_deg = 15.0;              // theta, upward obliquity
  double fov_diagonal_deg = 61.0;      // theta_f, across the image diagonal
  double optical_deviation_deg = 1.5;  // d_delta

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("width_px", width_px, In(16, 16384));
    a.Field("height_px", height_px, In(16, 16384));
    a.Field("tilt_deg", tilt_deg, In(0, 90, Bound::kOpen, Bound::kOpen));
    a.Field("fov_diagonal_deg", fov_diagonal_deg, In(1, 179));
    a.Field("optical_deviation_deg", optical_deviation_deg, In(0, 45));
  }
};

struct GeometryConfig {
  double benchmark_height_cm = 23.0;  // h, H_GS above the camera
  double entrance_width_cm = 19.0;    // be
  double child_width_cm = 17.0;       // bc

  template <class Archive>
  void Serialize(Archive& a) {
    const util::Range positive = util::In(0, 1000, util::Bound::kOpen);
    a.Field("benchmark_height_cm", benchmark_height_cm, positive);
    a.Field("entrance_width_cm", entrance_width_cm, positive);
    a.Field("child_width_cm", child_width_cm, positive);
  }
};

struct DockingConfig {
  double tolerance_u_px = 5.0;          // du of eq. 7
  double tolerance_k = 0.02;            // dk of eq. 7
  double criterion_distance_cm = 22.0;  // de
  int criterion_su_px = 203;            // seu

  // du, dk and de: what a world file has (seu there is measured, by the calibration).
  template <class Archive>
  void SerializeTolerances(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("tolerance_u_px", tolerance_u_px, In(0, 10000, Bound::kOpen));
    a.Field("tolerance_k", tolerance_k, In(0, 100, Bound::kOpen));
    a.Field("criterion_distance_cm", criterion_distance_cm, In(0, 10000, Bound::kOpen));
  }
  template <class Archive>
  void Serialize(Archive& a) {
    SerializeTolerances(a);
    a.Field("criterion_su_px", criterion_su_px, util::In(2, 16384));
  }
};

struct SystemConfig {
  CameraConfig camera;
  GeometryConfig geometry;
  DockingConfig docking;
  vision::DetectorParams detector;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Section("camera", camera);
    a.Section("geometry", geometry);
    a.Section("docking", docking);
    a.Section("detector", detector);
  }

  // Every problem, one message each, naming the field as in the YAML file.
  std::vector<std::string> Validate() const { return util::ValidateFields(*this); }

  geometry::CameraIntrinsics intrinsics() const;
  geometry::EntryTolerances entry_tolerances() const;
  geometry::PrecisionInputs precision_inputs() const;
};

// Missing keys keep their defaults; unknown keys are errors (they are usually typos).
SystemConfig LoadSystemConfig(const std::string& path);
SystemConfig ParseSystemConfig(const std::string& yaml_text, const std::string& source_name);
// The same from a document already parsed (LoadYamlDocument): a large file is parsed once.
SystemConfig ParseSystemDocument(const YAML::Node& root, const std::string& source_name);

// True when the file holds a world file's own sections (world, simulation, profiles,
// control, calibration): it is then validated as a world file, whatever command reads it.
// Throws ConfigError when it cannot be read or parsed.
bool IsWorldFile(const std::string& path);
bool IsWorldDocument(const YAML::Node& root);

}  // namespace mdock::config
