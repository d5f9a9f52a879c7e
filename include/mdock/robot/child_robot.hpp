// The child robot: everything its own computer runs, as one step function. Each camera
// frame goes through the detector, the features (roll-corrected kh), the task machine of
// section 3.3 and its control laws; out come the wheel command and the features message
// for the mother. No I/O, no clock of its own (time comes in), nothing allocated per step:
// the simulator, the DDS process and a board call the same Step.
//
//   frame -> Detector -> FeaturesFromDetection -> [latency pipeline] -> StepChild -> command
//                                                                               -> features message
//
// Its watchdogs: no frame for input_timeout_s commands zero; a frame no newer than the last
// acted on, or older than input_timeout_s when it comes (a backlog), or of another size than
// the camera's, is not acted on. A new docking id on the platform starts it afresh.
#pragma once

#include <array>
#include <cstdint>

#include "mdock/control/calibration.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/features.hpp"
#include "mdock/robot/child_perception.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/util/bounded_window.hpp"
#include "mdock/vision/detection.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::robot {

struct ChildInputs {
  // A new camera frame, or null when none has come since the last step.
  const vision::ImageView* frame = nullptr;
  // Or, with no frame buffer (a board whose camera streams rows into a
  // vision::StreamingDetector): that frame's detection and its size, used when frame is null.
  const vision::Detection* detection = nullptr;
  int detection_width_px = 0, detection_height_px = 0;
  double frame_stamp_s = 0.0;  // when it was captured, on the stamp clock
  double stamp_clock_s = 0.0;  // now, on the stamp clock (to tell a backlog)
  double steady_s = 0.0;       // now, on a monotonic clock (the watchdog)
  // Time since the last frame acted on; negative: from the frames' stamps (StepInterval).
  // The simulator passes its exact step.
  double dt_s = -1.0;
  WheelOdometry odometry;  // the encoders since the last frame acted on
  PlatformReading platform;
  RangeScan proximity;  // its own ring (clearance from its footprint); beams 0: none
  // The mother's latest status, once one has come: a team child's grant, waits and
  // release; for every child her halt (a canceled mission).
  bool status_heard = false;
  control::MotherStatus status;
};

// What became of this step's frame.
enum class FrameUse : std::uint8_t {
  kNone,       // no frame came
  kActed,      // detected and acted on
  kWrongSize,  // not the configured camera's size
  kLate,       // no newer than the last acted on, or older than input_timeout_s
};
const char* ToString(FrameUse use);

struct ChildOutputs {
  FrameUse frame = FrameUse::kNone;
  // A command to send the base: after a frame acted on, and while the watchdog holds
  // (then zero). Otherwise the base keeps the last one.
  bool command_new = false;
  control::ChildCommand command;
  bool watchdog = false;       // no frame for input_timeout_s: the command is zero
  double since_frame_s = 0.0;  // time since the last frame acted on
  // After a frame acted on: the message for the mother (the features the task machine
  // acted on, with their capture stamp and the child's new state).
  control::FeatureMessage message;
  // This frame's own detection and features (before the latency pipeline), for records.
  vision::Detection detection;
  control::Features measured;
  bool transitioned = false;
  control::Transition transition;
  // A new docking id: started afresh, leaving this state after this many steps.
  bool restarted = false;
  control::ChildState restarted_from = control::ChildState::kLinking;
  std::uint32_t restarted_after_steps = 0;
};

// The child's counts for its task state report; per docking unless said.
struct ChildCounts {
  std::uint32_t steps = 0;          // frames acted on
  std::uint32_t frames_found = 0;   // ... with the benchmark found
  std::uint32_t features_sent = 0;  // messages since the start (lifetime), = the last seq
  std::uint64_t frames_wrong_size = 0, frames_late = 0;  // lifetime
};

// What the child robot is given each step: camera frames to detect in, or the detections
// of a detector outside it (streaming, on a board without a frame buffer).
enum class FrameSource : std::uint8_t { kPixels, kDetections };

// The sizes of the fixed buffers: the latency pipeline's depth and the detection-time window.
inline constexpr int kMaxPipelineLatencyFrames = 8;
inline constexpr std::size_t kDetectionTimeWindow = 1024;

class ChildRobot {
 public:
  // Throws std::invalid_argument naming every bad parameter (the configuration's or the
  // task machine's with this calibration). kDetections: it is given detections, not
  // frames (ChildInputs::detection), and holds no detector of its own.
  ChildRobot(const RobotConfig& config, const control::Calibration& calibration,
             control::DockingMode mode, FrameSource source = FrameSource::kPixels);

  ChildOutputs Step(const ChildInputs& in);

  const control::ChildTaskParams& params() const { return params_; }
  const control::ChildTaskState& task() const { return task_; }
  control::DockingMode mode() const { return params_.mode; }
  const ChildCounts& counts() const { return counts_; }
  std::uint32_t docking_id() const { return docking_id_; }
  std::uint32_t child_id() const { return child_id_; }
  // The cause of the latest transition ("" until the first).
  const char* last_cause() const { return last_cause_; }
  // Median (or any quantile) of the last kDetectionTimeWindow detections' wall time, ms.
  double DetectionTimeMs(double quantile) const { return detect_ms_.Quantile(quantile); }
  std::size_t detection_times() const { return detect_ms_.size(); }  // at most kDetectionTimeWindow
  const ChildPerception& perception() const { return perception_; }

 private:
  struct Captured {
    double stamp_s;
    control::Features features;
  };
  void StartAfresh(std::uint32_t docking_id);
  FrameUse Admit(const ChildInputs& in) const;
  // The latency pipeline: the features of the frame latency_frames back (not found, with
  // this frame's stamp, until it fills).
  Captured ThroughPipeline(double stamp_s, const control::Features& measured);
  // The task machine on the features acted on; the command and the message out.
  void Act(const ChildInputs& in, const Captured& acting, ChildOutputs& out);
  // The features message of the frame acted on, with the task's state as it now is.
  void SendFeatures(const Captured& acting, ChildOutputs& out);

  control::ChildTaskParams params_;
  double input_timeout_s_;
  double nominal_period_s_;
  int latency_frames_;
  ChildPerception perception_;

  control::ChildTaskState task_;
  std::array<Captured, kMaxPipelineLatencyFrames + 1> pipeline_{};
  int pipeline_size_ = 0;
  int pipeline_head_ = 0;
  bool have_stamp_ = false;
  double last_stamp_s_ = 0.0;
  bool have_steady_ = false;
  double last_frame_steady_s_ = 0.0;
  std::uint32_t docking_id_ = 0;
  std::uint32_t child_id_ = 0;
  std::int32_t priority_ = 0;
  std::uint32_t seq_ = 0;
  const char* last_cause_ = "";
  ChildCounts counts_;
  util::BoundedWindow<kDetectionTimeWindow> detect_ms_;
};

// The time between two steps (two frames by their stamps, or two ticks of a loop), clamped
// to [1 ms, 1 s] (a stalled camera must not make one step integrate a minute); nominal_s
// for the first.
double StepInterval(bool have_last, double last_stamp_s, double stamp_s, double nominal_s);

}  // namespace mdock::robot
