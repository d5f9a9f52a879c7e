#include "mdock/config/system_config.hpp"

#include "mdock/config/yaml_archive.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::config {

namespace {

constexpr double kDegToRad = util::kRadPerDeg;

// A world file (config/world.yaml) is also a valid system file: its other sections belong
// to the robots' and the simulator's loaders.
struct SystemFile {
  SystemConfig& config;
  template <class Archive>
  void Serialize(Archive& a) {
    config.Serialize(a);
    for (const char* section : {"world", "simulation", "profiles", "control", "calibration"})
      a.Skip(section);
  }
};

}  // namespace

geometry::CameraIntrinsics SystemConfig::intrinsics() const {
  return geometry::IntrinsicsFromDiagonalFov(camera.width_px, camera.height_px,
                                             camera.fov_diagonal_deg * kDegToRad);
}

geometry::EntryTolerances SystemConfig::entry_tolerances() const {
  return geometry::EntryTolerances{docking.tolerance_u_px, docking.tolerance_k,
                                   static_cast<double>(docking.criterion_su_px)};
}

geometry::PrecisionInputs SystemConfig::precision_inputs() const {
  geometry::PrecisionInputs in;
  in.check_offset_px = detector.check_offset_px;
  in.min_group_size = detector.min_group_size;
  in.border_offset_px = detector.border_offset_px;
  in.width_px = camera.width_px;
  in.height_px = camera.height_px;
  in.fov_diagonal_rad = camera.fov_diagonal_deg * kDegToRad;
  in.optical_deviation_rad = camera.optical_deviation_deg * kDegToRad;
  in.du_px = docking.tolerance_u_px;
  in.dk = docking.tolerance_k;
  in.seu_px = docking.criterion_su_px;
  in.criterion_distance_cm = docking.criterion_distance_cm;
  in.benchmark_height_cm = geometry.benchmark_height_cm;
  in.tilt_rad = camera.tilt_deg * kDegToRad;
  in.entrance_width_cm = geometry.entrance_width_cm;
  in.child_width_cm = geometry.child_width_cm;
  return in;
}

SystemConfig ParseSystemConfig(const std::string& yaml_text, const std::string& source_name) {
  return ParseSystemDocument(LoadYamlDocument(yaml_text, source_name), source_name);
}

SystemConfig ParseSystemDocument(const YAML::Node& root, const std::string& source_name) {
  SystemConfig c;
  std::vector<std::string> problems;
  SystemFile file{c};
  if (root.IsMap()) YamlReader::ReadMapping(root, "", file, problems);
  // Fields that failed to parse kept their defaults, so validating the rest adds no false
  // reports.
  for (std::string& p : c.Validate()) problems.push_back(std::move(p));
  if (!problems.empty()) throw ConfigError(source_name, problems);
  return c;
}

bool IsWorldFile(const std::string& path) {
  return IsWorldDocument(LoadYamlDocument(ReadTextFile(path), path));
}

bool IsWorldDocument(const YAML::Node& root) {
  if (!root.IsMap()) return false;
  for (const char* section : {"world", "simulation", "profiles", "control", "calibration"}) {
    if (root[section]) return true;
  }
  return false;
}

SystemConfig LoadSystemConfig(const std::string& path) {
  return ParseSystemConfig(ReadTextFile(path), path);
}

}  // namespace mdock::config
