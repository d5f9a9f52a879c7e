#include "mdock/sim/calibration_run.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/robot/child_perception.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::sim {

namespace {

using util::kPi;
constexpr double kDegToRad = util::kRadPerDeg;

}  // namespace

Pose2 CalibrationPose(const WorldConfig& config, double distance_m, double angle_deg) {
  const MotherParts parts = BuildMotherParts(config.world);
  // The entry axis leaves the station along -x of M; positive angles swing to +y.
  const double a = angle_deg * kDegToRad;
  const Point2 camera{parts.ih_x_m - distance_m * std::cos(a),
                      parts.ih_y_m + distance_m * std::sin(a)};
  const double yaw = std::atan2(parts.ih_y_m - camera.y_m, parts.ih_x_m - camera.x_m);
  const double f = config.world.child.camera_forward_m;
  return {camera.x_m - f * std::cos(yaw), camera.y_m - f * std::sin(yaw), yaw};
}

config::CalibrationFile CalibrateInSimulation(const WorldConfig& config,
                                              std::vector<CalibrationSample>* samples) {
  const MotherParts parts = BuildMotherParts(config.world);
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  const double tilt_rad = config.system.camera.tilt_deg * kDegToRad;
  const geometry::CameraMount mount = NominalMount(config.world, tilt_rad);
  CameraRenderer renderer(config.world, intrinsics);
  // What the child itself measures, put at each pose.
  robot::ChildPerception perception(config.system.detector, intrinsics, tilt_rad);
  cv::Mat image;
  const Photometry ideal;

  auto measure = [&](double distance_m, double angle_deg) {
    const Pose2 X_WK = CalibrationPose(config, distance_m, angle_deg);
    renderer.Render(ChildCameraPose(config.world.child, tilt_rad, X_WK), Pose2{}, ideal, 0, image);
    const vision::Detection d =
        perception
            .Measure(vision::ImageView::Packed(image.data, image.cols, image.rows,
                                               vision::PixelFormat::kBgr888))
            .detection;
    const geometry::PredictedFeatures model = geometry::PredictFeatures(
        intrinsics, mount, TrueBenchmarkPose(config.world, parts, X_WK, Pose2{}),
        config.world.benchmark.width_m);
    CalibrationSample s;
    s.angle_deg = angle_deg;
    s.distance_m = distance_m;
    s.found = d.status == vision::DetectStatus::kFound;
    s.uh_px = d.uh_px;
    s.kh = d.kh;  // flist holds the raw kh, as the paper records it (no roll here: ideal)
    s.su_px = d.su_px;
    s.model_kh = model.kh;
    s.model_su_px = model.su_px;
    if (samples) samples->push_back(s);
    return s;
  };

  config::CalibrationFile file;
  file.source = "simulation";
  control::Calibration& c = file.calibration;
  c.matching_distance_m = config.calibration.matching_distance_m;
  c.criterion_distance_m = config.system.docking.criterion_distance_cm / 100.0;

  const CalibrationSample head_on = measure(c.criterion_distance_m, 0.0);
  if (!head_on.found) {
    throw std::runtime_error(
        "calibrate: the benchmark is not found head-on at the criterion "
        "distance (docking.criterion_distance_cm); no seu");
  }
  c.seu_px = head_on.su_px;

  const double step = config.calibration.angle_step_deg;
  const int n = static_cast<int>(std::floor(config.calibration.max_angle_deg / step + 1e-9));
  for (int i = -n; i <= n; ++i) {
    const CalibrationSample s = measure(c.matching_distance_m, i * step);
    if (!s.found) {
      // Head-on is the entry C2 needs for an aligned approach (|kh| below every other).
      if (i == 0) {
        throw std::runtime_error(
            "calibrate: the benchmark is not found head-on at the matching "
            "distance (calibration.matching_distance_m)");
      }
      continue;
    }
    c.flist.push_back({s.kh, s.su_px});
    file.angles_deg.push_back(s.angle_deg);
  }
  if (c.flist.empty()) {
    throw std::runtime_error(
        "calibrate: the benchmark is found at no angle at the matching "
        "distance (calibration.matching_distance_m)");
  }
  control::PrepareLookup(c);
  return file;
}

std::string CalibrationHeader(const std::string& config_path) {
  return "Written by `mdock calibrate" + (config_path.empty() ? "" : " --config " + config_path) +
         "`: the child's camera put at calibration.matching_distance_m from Ih at each angle from\n"
         "the entry axis, looking at Ih (flist, Remark 2), and head-on at de (seu, eq. 7); ideal\n"
         "images, fast detector. A calibration measured with real images uses the same format.";
}

std::string MissingAngles(const std::vector<CalibrationSample>& samples) {
  std::string angles;
  for (const CalibrationSample& s : samples) {
    if (!s.found)
      angles +=
          (angles.empty() ? "" : ", ") + std::to_string(static_cast<int>(std::lround(s.angle_deg)));
  }
  return angles;
}

nlohmann::ordered_json CalibrationJson(const config::CalibrationFile& file,
                                       const std::vector<CalibrationSample>& samples) {
  nlohmann::ordered_json j;
  j["seu_px"] = file.calibration.seu_px;
  j["criterion_distance_m"] = file.calibration.criterion_distance_m;
  j["matching_distance_m"] = file.calibration.matching_distance_m;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CalibrationSample& s : samples) {
    list.push_back({{"angle_deg", s.angle_deg},
                    {"distance_m", s.distance_m},
                    {"found", s.found},
                    {"kh", s.kh},
                    {"su_px", s.su_px},
                    {"model_kh", s.model_kh},
                    {"model_su_px", s.model_su_px}});
  }
  j["samples"] = list;
  return j;
}

std::string FormatCalibrationTable(const config::CalibrationFile& file,
                                   const std::vector<CalibrationSample>& samples,
                                   const std::string& out_path) {
  char line[256];
  std::snprintf(line, sizeof line,
                "calibration: seu = %.1f px at de = %.3f m; flist of %zu entries at %.3f m -> %s\n",
                file.calibration.seu_px, file.calibration.criterion_distance_m,
                file.calibration.flist.size(), file.calibration.matching_distance_m,
                out_path.c_str());
  std::string out = line;
  std::snprintf(line, sizeof line, "  %9s %8s %10s %10s %9s %9s\n", "angle_deg", "found", "kh",
                "model_kh", "su_px", "model_su");
  out += line;
  for (const CalibrationSample& s : samples) {
    std::snprintf(line, sizeof line, "  %9.1f %8s %10.5f %10.5f %9.1f %9.1f\n", s.angle_deg,
                  s.found ? "yes" : "NO", s.kh, s.model_kh, s.su_px, s.model_su_px);
    out += line;
  }
  return out;
}

control::Calibration CalibrationForWorld(const WorldConfig& config, const std::string& world_path,
                                         const std::string& calibration_path) {
  std::string path = calibration_path;
  if (path.empty() && !world_path.empty()) path = config.CalibrationPath();
  if (path.empty()) return CalibrateInSimulation(config).calibration;
  const control::Calibration calibration = config::LoadRobotCalibration(config.robot(), path);
  if (std::abs(calibration.matching_distance_m - config.calibration.matching_distance_m) > 1e-3) {
    throw config::ConfigError(path, {"calibration.matching_distance_m: " +
                                     std::to_string(calibration.matching_distance_m) +
                                     " is not the world's calibration.matching_distance_m = " +
                                     std::to_string(config.calibration.matching_distance_m)});
  }
  return calibration;
}

}  // namespace mdock::sim
