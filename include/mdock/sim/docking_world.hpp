// The world's half of a docking: it owns the true poses and time, renders the child's
// camera, reads the robots' sensors (wheel encoders, the platform), moves the robots by
// the commands they send, and judges the run. The robots' halves (detector and task
// machines) run either in the same loop (RunDocking) or in their own processes over DDS
// (`mdock world`, `mdock child`, `mdock mother`); both go through this class, so a
// distributed run is judged exactly as a simulated one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/diff_drive.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/proximity.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {

// What the robots' own sensors read at this step.
struct RobotSensors {
  double odometry_distance_m = 0.0;  // the child's encoders, signed, over the last step
  double odometry_yaw_rad = 0.0;     // counter-clockwise positive
  bool on_platform = false;          // the platform's sensor: the child rests wholly on it
  bool platform_raised = false;
  bool platform_lowered = true;
  double platform_position = 0.0;  // 0 down .. 1 raised
};

// What the judge knows of the two task machines at this step.
struct RobotReports {
  control::ChildState child = control::ChildState::kLinking;
  control::FailureCause child_failure = control::FailureCause::kNone;
  std::string child_cause;  // of the child's latest transition
  control::MotherState mother = control::MotherState::kLinking;
  std::string mother_cause;  // of the mother's latest transition
};

class DockingWorld {
 public:
  // Throws std::invalid_argument for a profile the configuration does not define.
  // events may be null; the world appends its own events ("world") to it.
  DockingWorld(const WorldConfig& config, const RunOptions& options,
               std::vector<EventRow>* events = nullptr);

  double time_s() const { return t_s_; }
  std::uint32_t frame() const { return frame_; }
  double dt_s() const { return dt_s_; }
  double max_time_s() const { return max_time_s_; }
  const Pose2& X_WK() const { return child_.X_WB; }
  Pose2 X_WM() const { return {0.0, 0.0, mother_.yaw_rad}; }
  bool undock_requested() const { return undock_requested_; }
  const NoiseProfile& profile() const { return profile_; }

  // Experiment II: puts the child where an interference due by now puts it.
  void ApplyInterferences();
  // The child's camera image at this step (BGR, owned by the world until the next call).
  const cv::Mat& RenderCamera();
  // The benchmark's true pose in {R} of the nominal camera, now.
  geometry::BenchmarkPose TrueBenchmarkPose() const;
  RobotSensors Sensors() const;
  // The proximity rings' readings now (each draws its noise from its own stream).
  robot::RangeScan MotherProximity();
  robot::RangeScan ChildProximity();
  // Eq. 8's dxe and dalpha from the truth, at the moment the child enters directed (the
  // first time only).
  void RecordDirectedEntry();
  // After the robots' step: docked (or undocked) ends the run; a failure of either machine
  // ends the task, and the run goes on until both robots stand still (at most 2 s).
  // Returns true when the run is over.
  bool Judge(const RobotReports& reports);
  // Runs one control step with these commands (zero for a silent robot). Returns true
  // when the run is over (a contact: the judge stops both robots).
  bool Advance(const control::ChildCommand& child, double mother_omega_radps,
               control::PlatformCommand platform);

  RunSummary& summary() { return summary_; }
  const RunSummary& summary() const { return summary_; }

 private:
  struct TrialDraws {
    Photometry photometry;
    CameraMountError mount;
    double child_bias_left = 0, child_bias_right = 0;
    double mother_bias_left = 0, mother_bias_right = 0;
    // Each wheel's true radius relative to the nominal one the odometry assumes, minus 1.
    double child_radius_left = 0, child_radius_right = 0;
    double mother_radius_left = 0, mother_radius_right = 0;
  };
  static TrialDraws DrawTrial(const NoiseProfile& p, std::uint64_t seed);
  void LogEvent(const std::string& cause);

  const WorldConfig& config_;
  RunOptions options_;
  const NoiseProfile& profile_;
  std::vector<EventRow>* events_;
  MotherParts parts_;
  CollisionModel collision_;
  double tilt_rad_;
  geometry::CameraMount mount_;
  double max_time_s_;
  double dt_s_;
  TrialDraws draws_;
  DriveLimits child_limits_;
  DriveLimits mother_limits_;
  CameraRenderer renderer_;
  cv::Mat image_;
  util::Random child_wheel_noise_;
  util::Random mother_wheel_noise_;
  util::Random child_wheel_slip_;
  util::Random mother_wheel_slip_;
  util::Random mother_ring_noise_;
  util::Random child_ring_noise_;
  std::vector<Box> clutter_W_;

  DriveState child_;
  struct MotherDrive {
    double yaw_rad = 0.0;
    double omega_radps = 0.0;  // set-point, accel-limited
    double omega_actual_radps = 0.0;
  } mother_;
  double odometry_distance_m_ = 0.0;
  double odometry_yaw_rad_ = 0.0;
  double platform_position_ = 0.0;
  enum class PlatformMotion {
    kDown = -1,
    kStill = 0,
    kUp = 1
  } platform_motion_ = PlatformMotion::kStill;
  std::size_t next_interference_ = 0;

  double t_s_ = 0.0;
  std::uint32_t frame_ = 0;
  bool ended_ = false;  // the task ended (failed); draining until both robots stand still
  bool finished_ = false;
  bool undock_requested_ = false;
  RunSummary summary_;
};

}  // namespace mdock::sim
