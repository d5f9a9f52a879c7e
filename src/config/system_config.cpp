#include "mdock/config/system_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdock/util/range_check.hpp"
#include "mdock/util/angles.hpp"
#include "system_sections.hpp"
#include "yaml_fields.hpp"

namespace mdock::config {

namespace {

constexpr double kDegToRad = util::kRadPerDeg;

std::string JoinProblems(const std::string& source, const std::vector<std::string>& problems) {
  std::string line = source + ": ";
  for (std::size_t i = 0; i < problems.size(); ++i) line += (i ? "; " : "") + problems[i];
  return line;
}

}  // namespace

ConfigError::ConfigError(const std::string& source, const std::vector<std::string>& problems)
    : std::runtime_error(JoinProblems(source, problems)), problems_(problems) {}

std::vector<std::string> SystemConfig::Validate() const {
  using util::Bound;
  using util::CheckRange;
  std::vector<std::string> e;
  CheckRange(e, "camera.width_px", camera.width_px, 16, 16384);
  CheckRange(e, "camera.height_px", camera.height_px, 16, 16384);
  CheckRange(e, "camera.tilt_deg", camera.tilt_deg, 0, 90, Bound::kOpen, Bound::kOpen);
  CheckRange(e, "camera.fov_diagonal_deg", camera.fov_diagonal_deg, 1, 179);
  CheckRange(e, "camera.optical_deviation_deg", camera.optical_deviation_deg, 0, 45);
  CheckRange(e, "geometry.benchmark_height_cm", geometry.benchmark_height_cm, 0, 1000, Bound::kOpen);
  CheckRange(e, "geometry.entrance_width_cm", geometry.entrance_width_cm, 0, 1000, Bound::kOpen);
  CheckRange(e, "geometry.child_width_cm", geometry.child_width_cm, 0, 1000, Bound::kOpen);
  CheckRange(e, "docking.tolerance_u_px", docking.tolerance_u_px, 0, 10000, Bound::kOpen);
  CheckRange(e, "docking.tolerance_k", docking.tolerance_k, 0, 100, Bound::kOpen);
  CheckRange(e, "docking.criterion_distance_cm", docking.criterion_distance_cm, 0, 10000, Bound::kOpen);
  CheckRange(e, "docking.criterion_su_px", docking.criterion_su_px, 2, 16384);
  for (const std::string& problem : detector.Validate()) e.push_back("detector." + problem);
  return e;
}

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

YAML::Node LoadYamlDocument(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& ex) {
    throw ConfigError(source_name, {"YAML syntax error at line " + std::to_string(ex.mark.line + 1) +
                                        ": " + ex.msg});
  }
  if (!root.IsNull() && !root.IsMap()) {
    throw ConfigError(source_name, {"top level: expected a mapping of sections"});
  }
  return root;
}

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path, {"is a directory, not a file"});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, {"cannot open the file"});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ReadSystemSections(FieldReader& r, const YAML::Node& root, SystemConfig& c) {
  r.Section(root, "camera", [&](const YAML::Node& n, const std::string& p) {
    r.Read(n, p, "width_px", c.camera.width_px);
    r.Read(n, p, "height_px", c.camera.height_px);
    r.Read(n, p, "tilt_deg", c.camera.tilt_deg);
    r.Read(n, p, "fov_diagonal_deg", c.camera.fov_diagonal_deg);
    r.Read(n, p, "optical_deviation_deg", c.camera.optical_deviation_deg);
  });
  r.Section(root, "geometry", [&](const YAML::Node& n, const std::string& p) {
    r.Read(n, p, "benchmark_height_cm", c.geometry.benchmark_height_cm);
    r.Read(n, p, "entrance_width_cm", c.geometry.entrance_width_cm);
    r.Read(n, p, "child_width_cm", c.geometry.child_width_cm);
  });
  r.Section(root, "docking", [&](const YAML::Node& n, const std::string& p) {
    r.Read(n, p, "tolerance_u_px", c.docking.tolerance_u_px);
    r.Read(n, p, "tolerance_k", c.docking.tolerance_k);
    r.Read(n, p, "criterion_distance_cm", c.docking.criterion_distance_cm);
    r.Read(n, p, "criterion_su_px", c.docking.criterion_su_px);
  });
  r.Section(root, "detector", [&](const YAML::Node& n, const std::string& p) {
    vision::DetectorParams& d = c.detector;
    r.Read(n, p, "check_offset_px", d.check_offset_px);
    r.Read(n, p, "min_group_size", d.min_group_size);
    r.Read(n, p, "group_radius_px", d.group_radius_px);
    r.Read(n, p, "border_offset_px", d.border_offset_px);
    r.Read(n, p, "border_search_rows", d.border_search_rows);
    r.Read(n, p, "border_max_gap_px", d.border_max_gap_px);
    r.Read(n, p, "min_border_points_per_side", d.min_border_points_per_side);
    r.Read(n, p, "max_fit_rms_px", d.max_fit_rms_px);
    r.Read(n, p, "dominance_ratio", d.dominance_ratio);
    r.Read(n, p, "min_intensity", d.min_intensity);
    r.Read(n, p, "max_candidates", d.max_candidates);
    r.Read(n, p, "max_groups", d.max_groups);
    r.Read(n, p, "tracking_window_scale", d.tracking_window_scale);
    r.Read(n, p, "tracking_min_half_size_px", d.tracking_min_half_size_px);
  });
}

SystemConfig ParseSystemConfig(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = LoadYamlDocument(yaml_text, source_name);
  SystemConfig c;
  FieldReader r;
  ReadSystemSections(r, root, c);
  // A world file (config/world.yaml) is also a valid system file: its simulator
  // sections are read and checked by the simulator's loader.
  for (const char* section : kWorldSections) r.Skip(root, section);
  r.RejectUnknown(root, "");
  // Fields that failed to parse kept their defaults, so validating the rest adds no
  // false reports.
  std::vector<std::string> problems = r.problems();
  for (std::string& p : c.Validate()) problems.push_back(std::move(p));
  if (!problems.empty()) throw ConfigError(source_name, problems);
  return c;
}

SystemConfig LoadSystemConfig(const std::string& path) {
  return ParseSystemConfig(ReadTextFile(path), path);
}

}  // namespace mdock::config
