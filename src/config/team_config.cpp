#include "mdock/config/team_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mdock/config/calibration_file.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::config {

namespace {

constexpr double kDegToRad = util::kRadPerDeg;

std::string Format(double value, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << value;
  return s.str();
}

}  // namespace

double MotherReachM(const TeamSpec& team) {
  return std::hypot(team.mother.body_length_m / 2.0 + team.station.depth_m,
                    team.mother.body_width_m / 2.0);
}

robot::TeamGeometry TeamGeometryOf(const TeamSpec& team) {
  robot::TeamGeometry t;
  t.mother_body_length_m = team.mother.body_length_m;
  t.mother_body_width_m = team.mother.body_width_m;
  t.station_depth_m = team.station.depth_m;
  t.station_entrance_width_m = team.station.entrance_width_m;
  t.station_wall_thickness_m = team.station.wall_thickness_m;
  t.benchmark_width_m = team.benchmark.width_m;
  t.benchmark_standoff_m = team.benchmark.standoff_m;
  t.hgs_height_m = team.benchmark.hgs_height_m;
  t.child_length_m = team.child.length_m;
  t.child_width_m = team.child.width_m;
  t.child_camera_forward_m = team.child.camera_forward_m;
  t.child_camera_height_m = team.child.camera_height_m;
  return t;
}

void CheckWorldFileKeys(const YAML::Node& root, std::vector<std::string>& problems) {
  if (root["docking"] && root["docking"].IsMap() && root["docking"]["criterion_su_px"]) {
    problems.push_back(
        "docking.criterion_su_px: in a world file seu is measured by `mdock calibrate` and read "
        "from the "
        "calibration file");
  }
}

void ApplyPaperWidths(const SystemConfig& system, TeamSpec& team) {
  team.station.entrance_width_m = system.geometry.entrance_width_cm / 100.0;
  team.child.width_m = system.geometry.child_width_cm / 100.0;
}

TeamConfig TeamConfig::Defaults() {
  TeamConfig c;
  // Table 1, except h: H_GS 0.20 m above the floor and the camera at 0.08 m give
  // h = 12 cm, which keeps H_GS in view down to the criterion distance de = 22 cm
  // (Table 1's h = 23 cm does not: see README, "The default world").
  c.system.geometry.benchmark_height_cm =
      (c.world.benchmark.hgs_height_m - c.world.child.camera_height_m) * 100.0;
  ApplyPaperWidths(c.system, c.world);
  return c;
}

std::vector<std::string> CheckTeamConsistency(const SystemConfig& system, const TeamSpec& w) {
  std::vector<std::string> p;
  const double h_world_cm = (w.benchmark.hgs_height_m - w.child.camera_height_m) * 100.0;
  if (std::abs(system.geometry.benchmark_height_cm - h_world_cm) > 0.05) {
    p.push_back("geometry.benchmark_height_cm: " + Format(system.geometry.benchmark_height_cm) +
                " disagrees with world.benchmark.hgs_height_m - world.child.camera_height_m = " +
                Format(h_world_cm) + " cm");
  }
  if (h_world_cm <= 0.0)
    p.push_back("world.benchmark.hgs_height_m: H_GS must be above the camera (h > 0)");
  if (w.child.width_m >= w.station.entrance_width_m) {
    p.push_back("geometry.child_width_cm: the child (" + Format(w.child.width_m * 100.0) +
                " cm) does not fit the entrance (" + Format(w.station.entrance_width_m * 100.0) +
                " cm)");
  }
  if (w.child.length_m > w.station.depth_m) {
    p.push_back("world.child.length_m: the child (" + Format(w.child.length_m) +
                " m) is longer than the platform (world.station.depth_m " +
                Format(w.station.depth_m) + " m)");
  }
  if (w.benchmark.width_m + 2.0 * w.benchmark.plate_margin_m > w.station.entrance_width_m) {
    p.push_back("world.benchmark.width_m: the plate (" +
                Format(w.benchmark.width_m + 2.0 * w.benchmark.plate_margin_m) +
                " m wide) does not fit between the station walls");
  }
  // H_GS must be in the camera's view at the criterion distance, or eq. 7 can never hold
  // (Table 1's h = 23 cm at de = 22 cm is not: it needs de >= 33.5 cm).
  if (h_world_cm > 0.0 && system.Validate().empty()) {
    const geometry::CameraIntrinsics cam = system.intrinsics();
    const double half_vfov_rad = std::atan((cam.height_px - 1) / 2.0 / cam.ky_px);
    const double tilt_rad = system.camera.tilt_deg * kDegToRad;
    // Keep the check offset's worth of rows above H_GS inside the image.
    const double margin_rad = std::atan(2.0 * system.detector.check_offset_px / cam.ky_px);
    const double max_elevation_rad = tilt_rad + half_vfov_rad - margin_rad;
    const double de_cm = system.docking.criterion_distance_cm;
    const double elevation_rad = std::atan2(h_world_cm, de_cm);
    if (elevation_rad > max_elevation_rad) {
      p.push_back("docking.criterion_distance_cm: at " + Format(de_cm) + " cm, H_GS (h = " +
                  Format(h_world_cm) + " cm) is outside the camera's view; it is in view from " +
                  Format(h_world_cm / std::tan(max_elevation_rad), 3) + " cm");
    }
  }
  return p;
}

std::vector<std::string> TeamConfig::Validate() const {
  std::vector<std::string> p = util::ValidateFields(*this);
  for (std::string& q : CheckTeamConsistency(system, world)) p.push_back(std::move(q));
  // Across fields, once each is in its range.
  const bool control_ok = std::none_of(
      p.begin(), p.end(), [](const std::string& q) { return q.rfind("control.", 0) == 0; });
  if (control_ok) {
    for (std::string& q : robot::MarginProblems(margins, child, "control.margins.")) {
      p.push_back(std::move(q));
    }
  }
  return p;
}

std::string TeamConfig::CalibrationPath() const {
  return ResolvePath(source_dir, simulation.calibration_file);
}

std::string ResolvePath(const std::string& dir, const std::string& file) {
  if (file.empty() || file.front() == '/' || dir.empty()) return file;
  return dir + "/" + file;
}

robot::RobotConfig MakeRobotConfig(const SystemConfig& system, const TeamSpec& team,
                                   const SimulationConfig& simulation,
                                   const control::ChildTaskParams& child,
                                   const control::MotherTaskParams& mother,
                                   const robot::SafetyMargins& margins, double input_timeout_s) {
  robot::RobotConfig r;
  r.camera = system.intrinsics();
  r.tilt_rad = system.camera.tilt_deg * kDegToRad;
  r.tolerance_u_px = system.docking.tolerance_u_px;
  r.tolerance_k = system.docking.tolerance_k;
  r.criterion_distance_m = system.docking.criterion_distance_cm / 100.0;
  r.detector = system.detector;
  r.team = TeamGeometryOf(team);
  r.camera_rate_hz = simulation.camera_rate_hz;
  r.max_task_time_s = simulation.max_time_s;
  r.child = child;
  r.mother = mother;
  r.margins = margins;
  r.input_timeout_s = input_timeout_s;
  return r;
}

TeamConfig ParseTeamConfig(const std::string& yaml_text, const std::string& source_name,
                           const std::string& source_dir) {
  return ParseWorldFile<TeamConfig>(yaml_text, source_name, source_dir);
}

RobotFiles LoadRobotFiles(const std::string& config_path, const std::string& calibration_path) {
  RobotFiles files;
  files.team = config_path.empty() ? TeamConfig::Defaults() : LoadTeamConfig(config_path);
  files.robot = MakeRobotConfig(files.team);
  files.calibration_path = calibration_path;
  if (files.calibration_path.empty() && !config_path.empty())
    files.calibration_path = files.team.CalibrationPath();
  if (!files.calibration_path.empty())
    files.calibration = LoadRobotCalibration(files.robot, files.calibration_path);
  return files;
}

std::string DirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

TeamConfig LoadTeamConfig(const std::string& path) {
  return ParseTeamConfig(ReadTextFile(path), path, DirectoryOf(path));
}

control::Calibration LoadRobotCalibration(const robot::RobotConfig& robot,
                                          const std::string& path) {
  control::Calibration calibration = LoadCalibrationFile(path).calibration;
  std::vector<std::string> problems;
  if (std::abs(calibration.criterion_distance_m - robot.criterion_distance_m) > 1e-3) {
    problems.push_back(
        "calibration.criterion_distance_m: " + std::to_string(calibration.criterion_distance_m) +
        " is not the world's docking.criterion_distance_cm / 100 = " +
        std::to_string(robot.criterion_distance_m));
  }
  if (problems.empty()) {
    const control::ChildTaskParams child =
        robot::ChildTaskParamsFor(robot, calibration, control::DockingMode::kCoordinated);
    const control::MotherTaskParams mother =
        robot::MotherTaskParamsFor(robot, calibration, control::DockingMode::kCoordinated);
    for (const std::string& q : child.Validate()) problems.push_back("child task: " + q);
    for (const std::string& q : mother.Validate()) problems.push_back("mother task: " + q);
  }
  if (!problems.empty()) throw ConfigError(path, problems);
  return calibration;
}

}  // namespace mdock::config
