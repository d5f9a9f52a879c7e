#include "mdock/transport/child_node.hpp"

#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "mdock/transport/codec.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/team_codec.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::transport {

namespace {

// An image on the topic as a view of its pixels; the reason when it cannot be one.
std::string ViewOfImage(const wire::Image& m, vision::ImageView* view) {
  const std::string encoding = m.encoding ? m.encoding : "";
  if (encoding != "bgr8" && encoding != "rgb8")
    return "encoding '" + encoding + "' (expected bgr8 or rgb8)";
  if (m.step < m.width * 3 || static_cast<std::uint64_t>(m.step) * m.height != m.data._length) {
    return "step " + std::to_string(m.step) + " x height " + std::to_string(m.height) +
           " does not match the " + std::to_string(m.data._length) + " data bytes";
  }
  view->data = m.data._buffer;
  view->width_px = static_cast<int>(m.width);
  view->height_px = static_cast<int>(m.height);
  view->stride_bytes = m.step;
  view->format = encoding == "bgr8" ? vision::PixelFormat::kBgr888 : vision::PixelFormat::kRgb888;
  return "";
}

class ChildNode {
 public:
  ChildNode(const robot::RobotConfig& config, const control::Calibration& calibration,
            control::DockingMode mode, const ChildNodeOptions& options)
      : robot_(config, calibration, mode),
        options_(options),
        log_(options_.log_name.c_str()),
        id_(static_cast<std::uint32_t>(config.child_id)),
        cmd_vel_(MakeWriter(participant_, topics::kChildCmdVel, options.ns, id_)),
        features_(MakeWriter(participant_, topics::kChildFeatures, options.ns, id_)),
        state_(MakeWriter(participant_, topics::kChildTaskState, options.ns, id_)),
        odometry_in_(MakeReader(participant_, topics::kChildOdometry, options.ns, id_)),
        // A team child reads its own platform reading (whether the station holds it).
        platform_in_(MakeReader(participant_,
                                id_ != 0 ? topics::kChildPlatformState : topics::kPlatformState,
                                options.ns, id_)),
        proximity_in_(MakeReader(participant_, topics::kChildProximity, options.ns, id_)) {
    if (!options.camera)
      image_in_.emplace(MakeReader(participant_, topics::kCameraImage, options.ns, id_));
    // A team child hears her grant, waits and release; a child alone only her halt.
    status_in_.emplace(MakeReader(participant_, topics::kMotherStatus, options.ns));
  }

  void Run(ChildNodeReport* report) {
    const ZeroOnExit zero_on_exit(cmd_vel_);
    start_s_ = SteadySeconds();
    while (!StopRequested()) StepOnce();
    PublishState();
    state_.WaitForAcks(DDS_MSECS(100));
    Report(report);
    std::fprintf(stderr, "%s: stopped in %s; zero velocity\n", log_,
                 control::ToString(robot_.task().state));
  }

 private:
  // One pass of the loop: the newest frame (if any), the sensors, the robot's step.
  void StepOnce() {
    robot::ChildInputs in;
    vision::ImageView view;
    double stamp_s = 0.0;
    if (NextFrame(&view, &stamp_s)) {
      in.frame = &view;
      in.frame_stamp_s = stamp_s;
      had_frame_ = true;
    } else {
      SayWhatItWaitsFor();
    }
    DrainSensors();
    in.stamp_clock_s = WallSeconds();
    in.steady_s = SteadySeconds();
    if (odometry_ && odometry_used_)
      OdometryIncrement(*odometry_used_, *odometry_, &in.odometry.distance_m, &in.odometry.yaw_rad);
    SayIfNoOdometry(in.frame != nullptr);
    in.platform = platform_;
    in.proximity = proximity_;
    in.status_heard = status_heard_;
    in.status = status_;
    const robot::ChildOutputs out = robot_.Step(in);
    if (out.frame == robot::FrameUse::kActed) odometry_used_ = odometry_;
    Handle(out, view);
  }

  // The camera's newest frame, or the newest image on the topic (older ones would steer
  // by the past).
  bool NextFrame(vision::ImageView* view, double* stamp_s) {
    if (options_.camera) {
      if (options_.camera->TakeNewest(view, stamp_s)) return true;
      if (options_.camera->ended() && !camera_ended_) {
        camera_ended_ = true;
        std::fprintf(stderr, "%s: --camera %s: %s\n", log_, options_.camera->name().c_str(),
                     options_.camera->end_reason().c_str());
      }
      SleepSeconds(0.005);
      return false;
    }
    if (!image_in_->Wait(DDS_MSECS(20))) return false;
    bool got = false;
    while (image_in_->Take(image_.get())) got = true;
    if (!got) return false;
    const std::string reject = ViewOfImage(*image_, view);
    if (reject.empty()) {
      *stamp_s = SecondsFromTime(image_->header.stamp);
      return true;
    }
    ++images_rejected_;
    LogRejectOnce("image on rt/" + TopicName(topics::kCameraImage, options_.ns, id_) +
                  " rejected: " + reject);
    return false;
  }

  void DrainSensors() {
    while (odometry_in_.Take(odom_.get())) odometry_ = OdometryFromWire(*odom_);
    while (platform_in_.Take(platform_msg_.get()))
      platform_ = PlatformReadingFromWire(*platform_msg_);
    while (proximity_in_.Take(proximity_msg_.get())) {
      if (!RangeScanFromWire(*proximity_msg_, &proximity_)) ++bad_messages_;
    }
    if (status_in_) {
      while (status_in_->Take(status_msg_.get())) {
        control::MotherStatus s;
        if (MotherStatusFromWire(*status_msg_, &s)) {
          status_ = s;
          status_heard_ = true;
        } else {
          ++bad_messages_;
        }
      }
    }
  }

  void Handle(const robot::ChildOutputs& out, const vision::ImageView& view) {
    if (out.restarted) {
      if (out.restarted_after_steps > 0) {
        std::fprintf(stderr, "%s: docking %u: starting afresh (was %s)\n", log_,
                     robot_.docking_id(), control::ToString(out.restarted_from));
      }
      odometry_used_.reset();
      PublishState();
    }
    if (out.frame == robot::FrameUse::kWrongSize) {
      const auto& camera = robot_.params().camera;
      LogRejectOnce("frame rejected: frame is " + std::to_string(view.width_px) + "x" +
                    std::to_string(view.height_px) + ", the configuration's camera " +
                    std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px));
    }
    if (out.transitioned) {
      std::fprintf(stderr, "%s: %s -> %s (%s)\n", log_, control::ToString(out.transition.from),
                   control::ToString(out.transition.to), out.transition.cause);
    }
    if (out.frame == robot::FrameUse::kActed) {
      // The features first: the link to the mother is the one the docking waits on, and
      // the base's command wakes another process that would compete for the CPU.
      features_.Write(WireFromFeatureMessage(out.message));
      cmd_vel_.Write(TwistFromChildCommand(out.command));
      PublishState();
      watchdog_logged_ = false;
      return;
    }
    const double now = SteadySeconds();
    if (out.watchdog && (!watchdog_logged_ || now - last_state_s_ > 0.1)) {
      if (!watchdog_logged_ && robot_.counts().steps > 0) {
        std::fprintf(stderr, "%s: no frame for %.2f s: zero velocity\n", log_, out.since_frame_s);
      }
      cmd_vel_.Write(TwistFromChildCommand(out.command));  // zero, repeated every 0.1 s
      watchdog_logged_ = true;
    }
    if (now - last_state_s_ > 0.1) PublishState();
  }

  void PublishState() {
    wire::TaskState w =
        WireFromChildTask(robot_.task(), robot_.mode(), robot_.last_cause(), robot_.counts().steps,
                          robot_.counts().steps, robot_.counts().frames_found, WallSeconds());
    w.peers = features_.MatchedReaders();
    w.docking_id = robot_.docking_id();
    state_.Write(w);
    last_state_s_ = SteadySeconds();
  }

  // Frames but no wheel encoders: its collision check would take every drive for a stall,
  // and its blind last stretch could not be measured; said once, so that a "collision"
  // that follows is not a mystery.
  void SayIfNoOdometry(bool frame) {
    constexpr double kQuietS = 1.0;
    if (!frame || odometry_ || no_odometry_said_) return;
    if (first_frame_s_ < 0.0) first_frame_s_ = SteadySeconds();
    if (SteadySeconds() - first_frame_s_ < kQuietS) return;
    no_odometry_said_ = true;
    std::fprintf(stderr,
                 "%s: frames but no odometry on rt/%s after %.0f s: its collision check and its "
                 "blind drive onto the platform need the wheel encoders\n",
                 log_, TopicName(topics::kChildOdometry, options_.ns, id_).c_str(), kQuietS);
  }

  // Started alone, it says once what it waits for, rather than nothing.
  void SayWhatItWaitsFor() {
    constexpr double kQuietS = 3.0;
    if (had_frame_ || waiting_said_ || SteadySeconds() - start_s_ < kQuietS) return;
    waiting_said_ = true;
    if (options_.camera) {
      std::fprintf(stderr, "%s: no frame from --camera %s after %.0f s; waiting (zero velocity)\n",
                   log_, options_.camera->name().c_str(), kQuietS);
    } else {
      std::fprintf(stderr,
                   "%s: waiting for frames on rt/%s (zero velocity): start `mdock world` on the "
                   "same ROS_DOMAIN_ID, or give --camera or --frames\n",
                   log_, TopicName(topics::kCameraImage, options_.ns, id_).c_str());
    }
  }

  void LogRejectOnce(const std::string& text) {
    if (text != last_reject_) std::fprintf(stderr, "%s: %s\n", log_, text.c_str());
    last_reject_ = text;
  }

  void Report(ChildNodeReport* report) const {
    if (!report) return;
    report->state = robot_.task().state;
    report->failure = robot_.task().failure;
    report->counts = robot_.counts();
    report->images_rejected = images_rejected_;
    report->detect_ms_median = robot_.DetectionTimeMs(0.5);
    report->features_writer = features_.Statistics();
    report->bad_messages = bad_messages_;
    report->child_id = id_;
  }

  robot::ChildRobot robot_;
  ChildNodeOptions options_;
  const char* log_;
  std::uint32_t id_;  // a team's child id; 0 a child alone
  Participant participant_;
  Writer<wire::Twist> cmd_vel_;
  Writer<wire::ImageFeatures> features_;
  Writer<wire::TaskState> state_;
  std::optional<Reader<wire::Image>> image_in_;
  Reader<wire::Odometry> odometry_in_;
  Reader<wire::PlatformState> platform_in_;
  Reader<wire::LaserScan> proximity_in_;
  std::optional<Reader<wire::MotherStatus>> status_in_;
  Sample<wire::LaserScan> proximity_msg_;
  Sample<wire::MotherStatus> status_msg_;
  robot::RangeScan proximity_;
  bool status_heard_ = false;
  control::MotherStatus status_;
  std::uint64_t bad_messages_ = 0;
  Sample<wire::Image> image_;
  Sample<wire::Odometry> odom_;
  Sample<wire::PlatformState> platform_msg_;
  std::optional<PlanarOdometry> odometry_, odometry_used_;
  PlatformReading platform_;
  std::uint64_t images_rejected_ = 0;
  std::string last_reject_;
  double last_state_s_ = -1.0;
  bool watchdog_logged_ = false;
  bool camera_ended_ = false;
  double start_s_ = 0.0;
  bool had_frame_ = false, waiting_said_ = false;
  double first_frame_s_ = -1.0;
  bool no_odometry_said_ = false;
};

}  // namespace

int RunChildNode(const robot::RobotConfig& config, const control::Calibration& calibration,
                 control::DockingMode mode, const ChildNodeOptions& options,
                 ChildNodeReport* report) {
  return RunNodeUntilStopped<ChildNode>(options.log_name, report, config, calibration, mode,
                                        options);
}

}  // namespace mdock::transport
