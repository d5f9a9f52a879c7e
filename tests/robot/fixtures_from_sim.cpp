// The robot tests' fixtures computed with the simulator (a build with MDOCK_BUILD_TOOLS).
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "fixtures.hpp"
#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::testing {

robot::RobotConfig DefaultRobotConfig() { return sim::WorldConfig::Defaults().robot(); }

control::Calibration SimulatedCalibration() {
  return sim::CalibrateInSimulation(sim::WorldConfig::Defaults()).calibration;
}

Frame ChildView(double distance_m, double angle_deg, bool away) {
  // The same poses as a build reading the fixture files has, so that a test viewing from
  // another fails here too.
  if (FindChildPose(distance_m, angle_deg, away) == nullptr) {
    throw std::invalid_argument("ChildView: add the pose to kChildPoses (fixtures.hpp)");
  }
  const sim::WorldConfig world = sim::WorldConfig::Defaults();
  sim::Pose2 X_WK = sim::CalibrationPose(world, distance_m, angle_deg);
  if (away) X_WK.yaw_rad += 3.14159265358979;
  sim::CameraRenderer renderer(world.world, world.system.intrinsics());
  cv::Mat image;
  renderer.Render(sim::ChildCameraPose(world.world.child, world.robot().tilt_rad, X_WK),
                  sim::Pose2{}, sim::Photometry{}, 0, image);
  Frame frame{image.cols, image.rows, {}};
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* p = image.ptr<std::uint8_t>(row);
    frame.bgr.insert(frame.bgr.end(), p, p + std::size_t(image.cols) * 3);
  }
  return frame;
}

StationLayout SimulatedStation() {
  const sim::MotherParts parts = sim::BuildMotherParts(sim::WorldConfig::Defaults().world);
  return {parts.ih_x_m, parts.entrance_x_m};
}

void RecordDocking(const std::string& dir) {
  const sim::WorldConfig world = sim::WorldConfig::Defaults();
  sim::RunOptions options;
  options.child_start_M = {-0.55, 0.35, -0.6};
  options.seed = 11;
  options.max_time_s = 6.0;
  options.replay_dir = dir;
  sim::RunDocking(world, SimulatedCalibration(), options, nullptr, {});
}

RecordedDocking::RecordedDocking()
    : dir_((std::filesystem::temp_directory_path() / "mdock_child_replay_test").string()),
      temporary_(true) {
  std::filesystem::remove_all(dir_);
  RecordDocking(dir_);
}

RecordedDocking::~RecordedDocking() {
  if (temporary_) std::filesystem::remove_all(dir_);
}

}  // namespace mdock::testing
