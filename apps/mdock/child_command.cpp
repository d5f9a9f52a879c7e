// mdock child: the child robot as its own process. Each camera frame (from the world's
// image topic, or a real camera with --camera) goes through the detector and the child's
// task machine; the velocity command goes to its base, the features (never the image) to
// the mother. It runs until SIGINT or SIGTERM, and commands zero velocity when its frames
// stop coming and when it stops.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "commands.hpp"
#include "mdock/control/features.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/quantile.hpp"
#include "mdock/vision/detector.hpp"
#include "node_runtime.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"
#include "sensor_msgs/msg/Image.h"

namespace mdock::app {

namespace {

namespace tp = transport;

// A frame to process: a view of its pixels and when it was captured (wall clock).
struct Frame {
  vision::ImageView view;
  double stamp_s = 0.0;
};

// Frames from OpenCV's VideoCapture: a V4L2 device (a number or /dev/videoN) or a video
// file, paced at its frame rate. Read on a thread of its own, so that a stalled device
// never stalls the child's loop (and its watchdog): the loop takes the newest frame.
class CameraSource {
 public:
  ~CameraSource() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  bool Open(const std::string& spec, double fallback_rate_hz, std::string& error) {
    const bool is_index = !spec.empty() && std::all_of(spec.begin(), spec.end(), ::isdigit);
    const bool is_device = is_index || spec.rfind("/dev/", 0) == 0;
    if (is_index && (spec.size() > 4 || std::stoi(spec) > 1023)) {
      error = "--camera " + spec + ": a device number must be in [0, 1023]";
      return false;
    }
    if (is_index ? !capture_.open(std::stoi(spec), cv::CAP_V4L2) : !capture_.open(spec)) {
      error = "--camera " + spec + ": cannot open (not a V4L2 device or a video file OpenCV can read)";
      return false;
    }
    // A file plays at its own rate (as the camera recorded it); a device paces itself.
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    period_s_ = is_device ? 0.0 : 1.0 / (fps > 0 && fps < 1000 ? fps : fallback_rate_hz);
    spec_ = spec;
    thread_ = std::thread([this] { Run(); });
    return true;
  }

  // The newest frame since the last call, swapped into bgr, and when it was captured (wall
  // clock); false if none has come.
  bool TakeNewest(cv::Mat& bgr, double* stamp_s) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return false;
    std::swap(bgr, newest_);
    *stamp_s = newest_stamp_s_;
    fresh_ = false;
    return true;
  }
  // The file ended or the device failed.
  bool ended() const { return ended_; }
  const std::string& spec() const { return spec_; }

 private:
  void Run() {
    double next_s = SteadySeconds();
    cv::Mat reading;
    while (!stop_) {
      if (period_s_ > 0) {
        SleepSeconds(next_s - SteadySeconds());
        next_s += period_s_;
      }
      if (!capture_.read(reading) || reading.empty()) {
        ended_ = true;
        return;
      }
      const double stamp_s = WallSeconds();
      const std::lock_guard<std::mutex> lock(mutex_);
      std::swap(reading, newest_);  // the buffers rotate: no allocation once they are sized
      newest_stamp_s_ = stamp_s;
      fresh_ = true;
    }
  }

  cv::VideoCapture capture_;
  std::string spec_;
  double period_s_ = 0.0;
  std::thread thread_;
  std::atomic<bool> stop_{false}, ended_{false};
  std::mutex mutex_;
  cv::Mat newest_;
  double newest_stamp_s_ = 0.0;
  bool fresh_ = false;
};


}  // namespace

void AddChildCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("child", "Run the child robot as its own process over DDS (until SIGINT/SIGTERM)");
  struct Options {
    RobotCommandOptions robot;
    std::string camera;
    double input_timeout_s = 0.2;
  };
  auto o = std::make_shared<Options>();
  AddRobotOptions(cmd, o->robot, "On exit, print one JSON object of the child's counts");
  cmd->add_option("--camera", o->camera,
                  "Take frames from this V4L2 device (0, /dev/video0) or video file instead of the "
                  "image topic");
  cmd->add_option("--input-timeout", o->input_timeout_s,
                  "With no frame for this many seconds, command zero velocity")
      ->check(FiniteInRange(0.01, 10.0));
  cmd->callback([o, &exit_code] {
    // First of all: a signal during the set-up must not be lost (a background job of a
    // script starts with SIGINT ignored).
    InstallStopSignals();
    auto prepared = PrepareRobot(o->robot, "child");
    if (!prepared) {
      exit_code = 2;
      return;
    }
    const sim::WorldConfig* world = &prepared->world;
    const control::DockingMode mode = prepared->mode;
    const TaskParams& params = prepared->params;
    const geometry::CameraIntrinsics intrinsics = world->system.intrinsics();
    const double tilt_rad = world->system.camera.tilt_deg * util::kRadPerDeg;
    CameraSource camera;
    if (!o->camera.empty()) {
      std::string error;
      if (!camera.Open(o->camera, world->simulation.camera_rate_hz, error)) {
        std::cerr << "mdock child: " << error << "\n";
        exit_code = 2;
        return;
      }
    }
    if (!CheckDomainOrReport("child")) {
      exit_code = 2;
      return;
    }
    tp::UseLoopbackUnlessConfigured();
    try {
      const tp::Participant participant;
      const tp::Writer cmd_vel = tp::MakeWriter(participant, tp::topics::kChildCmdVel, o->robot.ns);
      const ZeroOnExit zero_on_exit(cmd_vel);
      const tp::Writer features_out = tp::MakeWriter(participant, tp::topics::kChildFeatures, o->robot.ns);
      const tp::Writer state_out = tp::MakeWriter(participant, tp::topics::kChildTaskState, o->robot.ns);
      std::optional<tp::Reader> image_in;
      if (o->camera.empty()) image_in.emplace(tp::MakeReader(participant, tp::topics::kCameraImage, o->robot.ns));
      const tp::Reader odometry_in = tp::MakeReader(participant, tp::topics::kChildOdometry, o->robot.ns);
      const tp::Reader platform_in = tp::MakeReader(participant, tp::topics::kPlatformState, o->robot.ns);

      vision::Detector detector(world->system.detector, vision::DetectorImpl::kFast);
      detector.Reserve(intrinsics.width_px, intrinsics.height_px);
      vision::Detection previous;
      bool have_previous = false;
      control::ChildTaskState task;
      const char* last_cause = "";
      std::uint32_t steps = 0, frames = 0, frames_found = 0, seq = 0;
      std::uint32_t docking_id = 0, seq_base = 0;  // the docking under way; seq at its start
      std::uint64_t frames_rejected = 0, frames_late = 0;
      std::string last_reject;
      std::optional<tp::PlanarOdometry> odometry, odometry_used;
      tp::PlatformReading platform;
      double last_frame_s = SteadySeconds();  // the input timeout runs from the start
      double last_stamp_s = 0.0;
      double last_report_s = -1.0;
      bool zero_sent = false;
      bool camera_ended = false;
      std::vector<double> detect_ms;
      tp::Sample<sensor_msgs_msg_dds__Image_> image(&sensor_msgs_msg_dds__Image__desc);
      tp::Sample<nav_msgs_msg_dds__Odometry_> odom(&nav_msgs_msg_dds__Odometry__desc);
      tp::Sample<mdock_msgs_msg_dds__PlatformState_> platform_msg(&mdock_msgs_msg_dds__PlatformState__desc);
      cv::Mat camera_frame;

      auto publish_state = [&](double stamp_s) {
        mdock_msgs_msg_dds__TaskState_ w =
            tp::WireFromChildTask(task, mode, last_cause, steps, seq - seq_base, frames_found, stamp_s);
        w.peers = features_out.MatchedReaders();
        w.docking_id = docking_id;
        state_out.Write(&w);
        last_report_s = SteadySeconds();
      };
      auto publish_zero = [&] {
        const geometry_msgs_msg_dds__Twist_ zero = tp::TwistFromChildCommand({});
        cmd_vel.Write(&zero);
      };

      while (!StopRequested()) {
        std::optional<Frame> frame;
        if (!o->camera.empty()) {
          double stamp_s = 0.0;
          if (camera.TakeNewest(camera_frame, &stamp_s)) {
            frame = Frame{vision::ImageView::Packed(camera_frame.data, camera_frame.cols, camera_frame.rows,
                                                    vision::PixelFormat::kBgr888),
                          stamp_s};
            frame->view.stride_bytes = static_cast<std::ptrdiff_t>(camera_frame.step[0]);
          } else {
            if (camera.ended() && !camera_ended) {
              camera_ended = true;
              std::cerr << "mdock child: --camera " << camera.spec() << ": no more frames\n";
            }
            SleepSeconds(0.005);
          }
        } else if (image_in->Wait(DDS_MSECS(20))) {
          // The newest frame only: older ones would steer by the past.
          bool got = false;
          while (image_in->Take(image.get())) got = true;
          if (got) {
            const auto& m = *image;
            const bool bgr = m.encoding && std::string(m.encoding) == "bgr8";
            const bool rgb = m.encoding && std::string(m.encoding) == "rgb8";
            std::string reject;
            if (!bgr && !rgb) {
              reject = std::string("encoding '") + (m.encoding ? m.encoding : "") + "' (expected bgr8 or rgb8)";
            } else if (m.step < m.width * 3 || static_cast<std::uint64_t>(m.step) * m.height != m.data._length) {
              reject = "step " + std::to_string(m.step) + " x height " + std::to_string(m.height) +
                       " does not match the " + std::to_string(m.data._length) + " data bytes";
            }
            if (reject.empty()) {
              vision::ImageView view;
              view.data = m.data._buffer;
              view.width_px = static_cast<int>(m.width);
              view.height_px = static_cast<int>(m.height);
              view.stride_bytes = m.step;
              view.format = bgr ? vision::PixelFormat::kBgr888 : vision::PixelFormat::kRgb888;
              frame = Frame{view, tp::SecondsFromTime(m.header.stamp)};
            }
            if (!reject.empty() && reject != last_reject) {
              std::cerr << "mdock child: image on rt/" << tp::TopicName(tp::topics::kCameraImage, o->robot.ns)
                        << " rejected: " << reject << "\n";
            }
            if (!reject.empty()) ++frames_rejected;
            last_reject = reject;
          }
        }
        if (frame && (frame->view.width_px != intrinsics.width_px || frame->view.height_px != intrinsics.height_px)) {
          const std::string reject = "frame is " + std::to_string(frame->view.width_px) + "x" +
                                     std::to_string(frame->view.height_px) + ", the configuration's camera " +
                                     std::to_string(intrinsics.width_px) + "x" + std::to_string(intrinsics.height_px);
          if (reject != last_reject) std::cerr << "mdock child: frame rejected: " << reject << "\n";
          last_reject = reject;
          ++frames_rejected;
          frame.reset();
        }
        while (odometry_in.Take(odom.get())) odometry = tp::OdometryFromWire(*odom);
        while (platform_in.Take(platform_msg.get())) platform = tp::PlatformReadingFromWire(*platform_msg);
        // A new docking (a new world): start afresh, whatever state the last one left.
        if (platform.docking_id != 0 && platform.docking_id != docking_id) {
          if (steps > 0) {
            std::fprintf(stderr, "mdock child: docking %u: starting afresh (was %s)\n", platform.docking_id,
                         control::ToString(task.state));
          }
          docking_id = platform.docking_id;
          task = control::ChildTaskState{};
          last_cause = "";
          have_previous = false;
          odometry_used.reset();
          last_stamp_s = 0.0;
          steps = frames = frames_found = 0;
          seq_base = seq;
          publish_state(WallSeconds());
        }

        // A frame no newer than the last one acted on (late, or sent twice), or older than
        // the input timeout (a backlog), is not acted on.
        if (frame && ((last_stamp_s > 0 && frame->stamp_s <= last_stamp_s) ||
                      WallSeconds() - frame->stamp_s > o->input_timeout_s)) {
          ++frames_late;
          frame.reset();
        }
        if (frame) {
          const vision::Detection detection =
              have_previous ? detector.DetectTracked(frame->view, previous) : detector.Detect(frame->view);
          previous = detection;
          have_previous = detection.status == vision::DetectStatus::kFound;
          detect_ms.push_back(detection.time_us / 1000.0);
          const control::Features features = control::FeaturesFromDetection(detection, intrinsics, tilt_rad);
          ++frames;
          if (features.found) ++frames_found;
          control::ChildInputs in;
          in.features = features;
          const double nominal_dt_s = 1.0 / world->simulation.camera_rate_hz;
          in.dt_s = last_stamp_s > 0 ? std::clamp(frame->stamp_s - last_stamp_s, 1e-3, 1.0) : nominal_dt_s;
          last_stamp_s = frame->stamp_s;
          if (odometry && odometry_used) {
            tp::OdometryIncrement(*odometry_used, *odometry, &in.odometry_distance_m, &in.odometry_yaw_rad);
          }
          if (odometry) odometry_used = odometry;
          in.on_platform = platform.child_on_platform;
          in.platform_raised = platform.raised;
          in.platform_lowered = platform.lowered;
          in.undock_request = platform.undock_request;
          const control::ChildStep step = control::StepChild(params.child, task, in);
          task = step.next;
          ++steps;
          if (step.transitioned) {
            last_cause = step.transition.cause;
            std::fprintf(stderr, "mdock child: %s -> %s (%s)\n", control::ToString(step.transition.from),
                         control::ToString(step.transition.to), step.transition.cause);
          }
          // The features first: the link to the mother is the one the docking waits on, and
          // the base's command wakes another process that would compete for the CPU.
          control::FeatureMessage message;
          message.seq = ++seq;
          message.capture_time_s = frame->stamp_s;
          message.features = features;
          message.child_state = task.state;
          const mdock_msgs_msg_dds__ImageFeatures_ wire = tp::WireFromFeatureMessage(message);
          features_out.Write(&wire);
          const geometry_msgs_msg_dds__Twist_ twist = tp::TwistFromChildCommand(step.command);
          cmd_vel.Write(&twist);
          publish_state(WallSeconds());
          last_frame_s = SteadySeconds();
          zero_sent = false;
        } else {
          // The watchdog: no frames, no motion.
          const double now = SteadySeconds();
          if (now - last_frame_s > o->input_timeout_s && (!zero_sent || now - last_report_s > 0.1)) {
            if (!zero_sent && steps > 0) {
              std::fprintf(stderr, "mdock child: no frame for %.2f s: zero velocity\n", now - last_frame_s);
            }
            publish_zero();
            zero_sent = true;
          }
          if (now - last_report_s > 0.1) publish_state(WallSeconds());
        }
      }
      publish_state(WallSeconds());
      state_out.WaitForAcks(DDS_MSECS(100));
      if (o->robot.json) {
        const nlohmann::json j = {{"robot", "child"},
                                  {"state", control::ToString(task.state)},
                                  {"failure", control::ToString(task.failure)},
                                  {"frames", frames},
                                  {"frames_found", frames_found},
                                  {"frames_rejected", frames_rejected},
                                  {"frames_late", frames_late},
                                  {"features_sent", seq},
                                  {"detect_ms_median", util::Quantile(detect_ms, 0.5)},
                                  {"features_writer", features_out.Statistics()}};
        std::printf("%s\n", j.dump().c_str());
      }
      std::fprintf(stderr, "mdock child: stopped in %s; zero velocity\n", control::ToString(task.state));
    } catch (const std::exception& e) {
      std::cerr << "mdock child: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace mdock::app
