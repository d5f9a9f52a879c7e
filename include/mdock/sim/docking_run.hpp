// One docking in the simulated world, closed through the real vision code: every control
// step renders the child's camera image from the true poses, the detector extracts the
// features, the child's task machine steers by them and sends them over the lossy link,
// and the mother's task machine turns her by what she receives. Nothing in control sees
// the true poses; this runner owns them, and time.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/control/calibration.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/sim/lossy_link.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/vision/detection.hpp"
#include "mdock/vision/detector.hpp"

namespace mdock::sim {

// Experiment II: at at_time_s the child is lifted and put down at child_pose_W (velocity
// zero), as if moved by hand.
struct Interference {
  double at_time_s = 0.0;
  Pose2 child_pose_W;
};

struct RunOptions {
  control::DockingMode mode = control::DockingMode::kCoordinated;
  Pose2 child_start_M;  // the child's start in the mother's frame
  std::uint64_t seed = 1;
  std::string profile = "realistic";
  double max_time_s = 0.0;  // 0: the configuration's simulation.max_time_s
  bool undock = false;      // after docking, lower the platform and reverse out
  std::vector<Interference> interferences;
  // Record the child's frames, inputs and outputs here for a replay elsewhere
  // (robot/child_replay.hpp); empty: none.
  std::string replay_dir;
};

// One row per control step.
struct TrajectoryRow {
  double t_s;
  Pose2 X_WK;  // child
  double mother_yaw_rad;
  double child_v_mps, child_omega_radps, mother_omega_radps;
  bool platform_raised;
};

struct FeatureRow {
  double t_s;
  std::uint32_t frame;
  bool found;
  double uh_px, vh_px, kh, su_px;  // kh: the detector's raw slope (with the camera's roll)
  int ng;
  double fit_rms_px;
  // The truth ({R} of the nominal camera) and what the paper's model predicts from it.
  double true_alpha_rad, true_xe_m, true_ye_m;
  bool model_in_view;
  double model_uh_px, model_vh_px, model_kh, model_su_px;
  // The kh the child acts on for this frame (control::FeaturesFromDetection): roll-corrected
  // against the imaged vertical border when it was measured, else the raw kh; 0 when not found.
  double kh_corrected;
};

struct StateRow {
  double t_s;
  control::ChildState child;
  control::MotherState mother;
};

struct EventRow {
  double t_s;
  std::string robot;  // "child", "mother" or "world"
  std::string from, to, cause;
};

struct RunRecord {
  std::vector<TrajectoryRow> trajectory;
  std::vector<FeatureRow> features;
  std::vector<StateRow> states;
  std::vector<EventRow> events;
  // features.csv's kh column: the detector's raw slope (true), or the roll-corrected kh of
  // the child's messages (false: `mdock world`, which sees no detection).
  bool features_kh_raw = true;
};

// How a run ended: the child's own failure (control::FailureCause), a contact the world
// saw, the time limit, or a stop signal.
enum class RunFailure : std::uint8_t {
  kNone,
  kNotFound,
  kLost,
  kTimeout,
  kCollision,
  kMisaligned,
  kChildFailed,
  kInterrupted,
};
// "none", "not_found", "lost", "timeout", "collision", "misaligned", "child_failed", "interrupted".
const char* ToString(RunFailure f);
// False for a name ToString does not give.
bool RunFailureFromString(const std::string& name, RunFailure* f);
RunFailure RunFailureOf(control::FailureCause cause);

struct RunSummary {
  bool success = false;
  RunFailure failure = RunFailure::kNone;
  std::string failure_detail;  // e.g. the part hit, or the phase that timed out
  double time_s = 0.0;         // until docked (or undocked), or the failure
  double child_path_m = 0.0;
  double mother_rotation_rad = 0.0;  // total |turn|
  // At the moment the child entered the directed state (eq. 8's dxe and dalpha): the true
  // x of E in {R} and alpha - pi/2; NaN if it never did.
  bool entered_directed = false;
  double final_dxe_cm = 0.0;
  double final_dalpha_deg = 0.0;
  double entry_time_s = 0.0;
  // The same moment, measured physically: the child centre's offset from the entry axis
  // and its heading's angle to the entry direction.
  double entry_axis_offset_cm = 0.0;
  double entry_heading_error_deg = 0.0;
  int c4_events = 0;
  int retries = 0;
  int frames = 0;
  int frames_found = 0;
  // The features messages, sent to taken: link.sent == link.lost + link.delivered +
  // link.in_flight; of those delivered, several may arrive between two of her steps and she
  // is handed the last (link.delivered == mother_superseded + mother_messages.arrived); of
  // those, mother_messages says what her machine did with each.
  LinkStats link;
  bool mother_messages_counted = false;  // false: not known here (the DDS world's summary)
  std::uint64_t mother_superseded = 0;
  robot::MotherMessageCounts mother_messages;
  double wall_time_s = 0.0;  // for the realtime factor; not part of the result
  // The trial's draws from the profile, reported for reproduction.
  double gain = 1.0, cast_r = 1.0, cast_g = 1.0, cast_b = 1.0, blur_sigma_px = 0.0;
};

// The child's detection on a frame and the detector's border points of it (lateral, then
// vertical), for the video's overlay (DrawCameraOverlay): null when the child did not act
// on the frame. Valid while the observer runs.
struct CameraDetection {
  const vision::Detection* detection = nullptr;
  const std::vector<vision::PointPx>* border_points = nullptr;
  const std::vector<vision::PointPx>* vertical_border_points = nullptr;
  double kh_corrected = 0.0;  // the roll-corrected kh the child acts on (0 when not found)
};

// What an observer (the video writer) sees at each control step.
struct FrameView {
  double t_s;
  std::uint32_t frame;
  const cv::Mat& camera_bgr;
  Pose2 X_WK;
  Pose2 X_WM;
  control::ChildState child;
  control::MotherState mother;
  bool found;
  CameraDetection seen;
};
using FrameObserver = std::function<void(const FrameView&)>;

// Problems with a start pose (inside or touching the mother, outside the room), one
// message each; empty when the start is possible.
std::vector<std::string> CheckStartPose(const WorldConfig& config, const Pose2& child_start_M);

// A start for the child at a mother-child distance and a bearing around the mother (mother
// frame, bearing 0 = her forward, pi/2 = her left), the child's heading given in the
// mother's frame. The distance is the clearance from the child's centre to the mother's
// footprint (body, walls, platform), so every distance allows the mother to turn on the
// spot without sweeping into the child (her station reaches 0.61 m from her centre).
Pose2 StartAroundMother(const WorldConfig& config, double distance_m, double bearing_rad,
                        double heading_rad);

// The world with its room moved out by by_m (finite, >= 0): the walls by_m farther on
// every side and each clutter box by_m straight away from the mother's footprint (the
// gradient of the distance to it, her start pose), so that starts by_m farther from her
// have the walls and the clutter about as near as before. The repeatability experiment's
// grades beyond the configured room run in it. by_m == 0 gives the world unchanged.
WorldConfig WithRoomMovedOut(const WorldConfig& config, double by_m);

class DockingWorld;
// What the simulated robots are configured with: the world's robot configuration, with the
// run's time limit as the child's whole-task limit and the profile's pipeline latency.
robot::RobotConfig SimulatedRobotConfig(const WorldConfig& config, const DockingWorld& world);

// Runs one docking: the world (DockingWorld) and the robots (robot::ChildRobot and
// robot::MotherRobot, the same code as their processes run) in one loop, the features over
// the simulated lossy link. record and observer may be null. Deterministic: the same inputs give
// the same summary (except wall_time_s) and records, bit for bit.
RunSummary RunDocking(const WorldConfig& config, const control::Calibration& calibration,
                      const RunOptions& options, RunRecord* record = nullptr,
                      const FrameObserver& observer = nullptr);

}  // namespace mdock::sim
