#include "mdock/robot/child_robot.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mdock/util/angles.hpp"
#include "mdock/util/fail.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::robot {

namespace {

// Checked before anything is built from it: a bad configuration is an exception, once.
const RobotConfig& Checked(const RobotConfig& config, const control::ChildTaskParams& params) {
  std::vector<std::string> problems = config.Validate();
  for (const std::string& p : params.Validate()) problems.push_back("child task: " + p);
  if (!problems.empty()) util::FailInvalidArgument("child robot: " + util::JoinProblems(problems));
  return config;
}

}  // namespace

const char* ToString(FrameUse use) {
  switch (use) {
    case FrameUse::kNone: return "none";
    case FrameUse::kActed: return "acted";
    case FrameUse::kWrongSize: return "wrong_size";
    case FrameUse::kLate: return "late";
  }
  return "unknown";
}

double StepInterval(bool have_last, double last_stamp_s, double stamp_s, double nominal_s) {
  return have_last ? std::clamp(stamp_s - last_stamp_s, 1e-3, 1.0) : nominal_s;
}

ChildRobot::ChildRobot(const RobotConfig& config, const control::Calibration& calibration,
                       control::DockingMode mode, FrameSource source)
    : params_(ChildTaskParamsFor(config, calibration, mode)),
      input_timeout_s_(Checked(config, params_).input_timeout_s),
      nominal_period_s_(1.0 / config.camera_rate_hz),
      latency_frames_(config.pipeline_latency_frames),
      perception_(config.detector, config.camera, config.tilt_rad, source == FrameSource::kPixels),
      child_id_(static_cast<std::uint32_t>(config.child_id)),
      priority_(config.child_priority) {}

void ChildRobot::StartAfresh(std::uint32_t docking_id) {
  docking_id_ = docking_id;
  task_ = control::ChildTaskState{};
  perception_.Reset();
  pipeline_size_ = pipeline_head_ = 0;
  have_stamp_ = false;
  last_cause_ = "";
  counts_.steps = counts_.frames_found = 0;
}

FrameUse ChildRobot::Admit(const ChildInputs& in) const {
  const int width = in.frame ? in.frame->width_px : in.detection_width_px;
  const int height = in.frame ? in.frame->height_px : in.detection_height_px;
  if (width != params_.camera.width_px || height != params_.camera.height_px) {
    return FrameUse::kWrongSize;
  }
  // Late (sent twice, or overtaken) or a backlog: steering by it would steer by the past.
  if ((have_stamp_ && in.frame_stamp_s <= last_stamp_s_) ||
      in.stamp_clock_s - in.frame_stamp_s > input_timeout_s_) {
    return FrameUse::kLate;
  }
  return FrameUse::kActed;
}

ChildRobot::Captured ChildRobot::ThroughPipeline(double stamp_s,
                                                 const control::Features& measured) {
  const int depth = latency_frames_ + 1;
  pipeline_[(pipeline_head_ + pipeline_size_) % depth] = {stamp_s, measured};
  ++pipeline_size_;
  if (pipeline_size_ <= latency_frames_) return {stamp_s, control::Features{}};  // still filling
  const Captured acting = pipeline_[pipeline_head_];
  pipeline_head_ = (pipeline_head_ + 1) % depth;
  --pipeline_size_;
  return acting;
}

namespace {

// The reading of the beam nearest bearing_rad (in K, counter-clockwise), 1e9 for none
// (nothing within reach, or a broken beam).
double BeamNearest(const RangeScan& ring, double bearing_rad) {
  int best = -1;
  double best_off_rad = 0.0;
  for (int i = 0; i < ring.beams && i < RangeScan::kMaxBeams; ++i) {
    const double off_rad = std::fabs(util::WrapToPi(ring.BearingRad(i) - bearing_rad));
    if (best < 0 || off_rad < best_off_rad - 1e-9) {
      best = i;
      best_off_rad = off_rad;
    }
  }
  if (best < 0 || !(ring.range_m[best] >= 0.0)) return 1e9;
  return std::min(1e9, ring.range_m[best]);
}

// The ring as the task machine reads it: the nearest obstacle, and what lies ahead and
// behind (within 50 deg of the heading either way, and within 100 deg), left and right
// (within 50 deg of either side), and the single beams nearest dead ahead and 22.5 and 45
// deg ahead on either side.
void ReadRing(const RangeScan& ring, control::ChildInputs& task_in) {
  constexpr double kConeRad = 50.0 * util::kRadPerDeg + 1e-9;
  // The "halves" reach past the sides (a robot passing beside is in both).
  constexpr double kHalfRad = 100.0 * util::kRadPerDeg;
  if (ring.beams <= 0) return;
  task_in.obstacle_m = std::min(1e9, ring.NearestM(&task_in.obstacle_bearing_rad));
  task_in.clear_front_m = BeamNearest(ring, 0.0);
  task_in.clear_22_left_m = BeamNearest(ring, 22.5 * util::kRadPerDeg);
  task_in.clear_22_right_m = BeamNearest(ring, -22.5 * util::kRadPerDeg);
  task_in.clear_45_left_m = BeamNearest(ring, 45.0 * util::kRadPerDeg);
  task_in.clear_45_right_m = BeamNearest(ring, -45.0 * util::kRadPerDeg);
  for (int i = 0; i < ring.beams && i < RangeScan::kMaxBeams; ++i) {
    const double bearing_rad = std::fabs(ring.BearingRad(i));
    if (!(ring.range_m[i] >= 0.0)) continue;  // NaN: a broken beam
    if (bearing_rad <= kConeRad)
      task_in.clear_ahead_m = std::min(task_in.clear_ahead_m, ring.range_m[i]);
    if (bearing_rad >= util::kPi - kConeRad)
      task_in.clear_behind_m = std::min(task_in.clear_behind_m, ring.range_m[i]);
    if (bearing_rad <= kHalfRad) {
      task_in.clear_front_half_m = std::min(task_in.clear_front_half_m, ring.range_m[i]);
    }
    if (bearing_rad >= util::kPi - kHalfRad) {
      task_in.clear_rear_half_m = std::min(task_in.clear_rear_half_m, ring.range_m[i]);
    }
    if (std::fabs(bearing_rad - util::kPi / 2.0) <= kConeRad) {
      double& side = ring.BearingRad(i) > 0.0 ? task_in.clear_left_m : task_in.clear_right_m;
      side = std::min(side, ring.range_m[i]);
    }
  }
}

}  // namespace

void ChildRobot::Act(const ChildInputs& in, const Captured& acting_measured, ChildOutputs& out) {
  // What it learned at the station's entrance of how its camera sits: the features it
  // acts on and sends align its body.
  Captured acting = acting_measured;
  acting.features =
      control::BodyAlignedFeatures(params_, task_.entry_bias_rad, acting_measured.features);
  control::ChildInputs task_in;
  task_in.features = acting.features;
  task_in.dt_s = in.dt_s >= 0.0 ? in.dt_s
                                : StepInterval(have_stamp_, last_stamp_s_, in.frame_stamp_s,
                                               nominal_period_s_);
  task_in.odometry_distance_m = in.odometry.distance_m;
  task_in.odometry_yaw_rad = in.odometry.yaw_rad;
  task_in.on_platform = in.platform.child_on_platform;
  task_in.platform_raised = in.platform.raised;
  task_in.platform_lowered = in.platform.lowered;
  task_in.undock_request = in.platform.undock_request || (child_id_ != 0 && in.status_heard &&
                                                          in.status.release_child_id == child_id_);
  if (child_id_ != 0 && in.status_heard && in.status.release_child_id == child_id_)
    task_in.park_target = in.status.release_park;
  task_in.held = in.platform.child_held;
  // Alone (id 0) the child is always granted; in a team only when the mother names it.
  task_in.granted = child_id_ == 0 || (in.status_heard && in.status.served_child_id == child_id_);
  task_in.sweep_blocked = in.status_heard && in.status.sweep_blocked;
  task_in.mother_busy = child_id_ != 0 && in.status_heard && in.status.served_child_id != 0 &&
                        in.status.served_child_id != child_id_;
  ReadRing(in.proximity, task_in);
  task_in.in_team = child_id_ != 0;  // the half-planes are read for everyone, used in a team
  have_stamp_ = true;
  last_stamp_s_ = in.frame_stamp_s;
  last_frame_steady_s_ = in.steady_s;

  out.command_new = true;
  if (in.status_heard && in.status.halted) {
    // Her mission was canceled: hold still, the task as it was, until a new docking.
    out.command = control::ChildCommand{};
    last_cause_ = "halted: the mother's mission was canceled";
    SendFeatures(acting, out);
    return;
  }
  const control::ChildStep step = control::StepChild(params_, task_, task_in);
  task_ = step.next;
  out.transitioned = step.transitioned;
  out.transition = step.transition;
  if (step.transitioned) last_cause_ = step.transition.cause;
  out.command = step.command;
  SendFeatures(acting, out);
}

void ChildRobot::SendFeatures(const Captured& acting, ChildOutputs& out) {
  out.message.seq = ++seq_;
  out.message.capture_time_s = acting.stamp_s;
  out.message.features = acting.features;
  out.message.child_state = task_.state;
  out.message.failure = task_.failure;
  out.message.child_id = child_id_;
  out.message.priority = priority_;
  counts_.features_sent = seq_;
}

ChildOutputs ChildRobot::Step(const ChildInputs& in) {
  ChildOutputs out;
  if (in.platform.docking_id != 0 && in.platform.docking_id != docking_id_) {
    out.restarted = true;
    out.restarted_from = task_.state;
    out.restarted_after_steps = counts_.steps;
    StartAfresh(in.platform.docking_id);
  }
  if (!have_steady_) {  // the input timeout runs from the first step
    have_steady_ = true;
    last_frame_steady_s_ = in.steady_s;
  }
  out.frame = in.frame || in.detection ? Admit(in) : FrameUse::kNone;
  if (out.frame == FrameUse::kWrongSize) ++counts_.frames_wrong_size;
  if (out.frame == FrameUse::kLate) ++counts_.frames_late;
  if (out.frame != FrameUse::kActed) {
    // The watchdog: no frames, no motion.
    out.since_frame_s = in.steady_s - last_frame_steady_s_;
    out.watchdog = out.since_frame_s > input_timeout_s_;
    out.command_new = out.watchdog;
    return out;
  }
  const Measurement measured =
      in.frame ? perception_.Track(*in.frame) : perception_.Detected(*in.detection);
  out.detection = measured.detection;
  out.measured = measured.features;
  detect_ms_.Add(out.detection.time_us / 1000.0);
  ++counts_.steps;
  if (out.measured.found) ++counts_.frames_found;
  Act(in, ThroughPipeline(in.frame_stamp_s, out.measured), out);
  return out;
}

}  // namespace mdock::robot
