// mdock simulate: one docking in the simulated world, closed through the real vision code.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/run_outputs.hpp"
#include "mdock/sim/topdown_view.hpp"
#include "mdock/sim/video_recorder.hpp"
#include "mdock/util/angles.hpp"
#include "option_checks.hpp"
#include "plot_script.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

using util::kPi;

// "X,Y,YAW": metres, metres, degrees, in the mother's frame.
bool ParsePose(const std::string& text, sim::Pose2& pose, std::string& error) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (items.size() != 3) {
    error = "--child: expected X,Y,YAW (m, m, deg), got '" + text + "'";
    return false;
  }
  double v[3];
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(items[i].c_str(), &end);
    if (items[i].empty() || end != items[i].c_str() + items[i].size() || !std::isfinite(v[i]) ||
        std::fabs(v[i]) > 1e6) {
      error = "--child: '" + items[i] + "' is not a finite number (expected X,Y,YAW in m, m, deg)";
      return false;
    }
  }
  pose = {v[0], v[1], v[2] * kPi / 180.0};
  return true;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("simulate", "Run one docking in the simulated world");
  struct Options {
    std::string config, calibration, mode = "coordinated", child = "-1.6,0.6,160",
                                     profile = "realistic", out, video;
    std::uint64_t seed = 1;
    double max_time_s = 0.0;
    bool json = false, undock = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--config", o->config, "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", o->calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  cmd->add_option("--mode", o->mode, "coordinated (the mother turns) or independent (she stays still)")
      ->check(CLI::IsMember({"coordinated", "independent"}));
  cmd->add_option("--child", o->child,
                  "Child start X,Y,YAW in the mother's frame (m, m, deg; +x her forward, +y her "
                  "left, the station entrance faces -x); use --child=-1.2,0.4,150 for negatives")
      ->allow_extra_args(false);
  cmd->add_option("--seed", o->seed, "Seed of every random draw of the run");
  cmd->add_option("--profile", o->profile, "Noise profile from the world file: realistic or ideal");
  cmd->add_option("--max-time", o->max_time_s, "Give up after this many simulated seconds")
      ->check(FiniteInRange(1e-3, 36000.0));
  cmd->add_option("--out", o->out, "Write trajectory/features/states/events CSV, summary.json and plots here");
  cmd->add_option("--video", o->video, "Write the camera view beside a top-down view (.mp4 or .avi)");
  cmd->add_flag("--json", o->json, "Print one JSON summary object");
  cmd->add_flag("--undock", o->undock, "After docking, lower the platform and reverse out");
  cmd->callback([o, &exit_code] {
    const auto world = LoadWorldOrReport(o->config, "simulate");
    if (!world) {
      exit_code = 2;
      return;
    }
    if (!world->profiles.count(o->profile)) {
      std::cerr << "mdock simulate: --profile: '" << o->profile << "' is not a profile of "
                << (o->config.empty() ? "the built-in world" : o->config) << "\n";
      exit_code = 2;
      return;
    }
    sim::RunOptions options;
    std::string error;
    if (!ParsePose(o->child, options.child_start_M, error)) {
      std::cerr << "mdock simulate: " << error << "\n";
      exit_code = 2;
      return;
    }
    const std::vector<std::string> start_problems = sim::CheckStartPose(*world, options.child_start_M);
    if (!start_problems.empty()) {
      std::cerr << "mdock simulate: --child " << o->child << ": " << start_problems.front() << "\n";
      exit_code = 2;
      return;
    }
    const auto calibration = LoadCalibrationOrReport(*world, o->config, o->calibration, "simulate");
    if (!calibration) {
      exit_code = 2;
      return;
    }
    options.mode = o->mode == "independent" ? control::DockingMode::kIndependent
                                             : control::DockingMode::kCoordinated;
    options.seed = o->seed;
    options.profile = o->profile;
    options.max_time_s = o->max_time_s;
    options.undock = o->undock;

    if (!o->out.empty()) {
      // Made first, so that --video may point into it.
      std::error_code ec;
      std::filesystem::create_directories(o->out, ec);
      if (ec) {
        std::cerr << "mdock simulate: --out " << o->out << ": cannot create the directory: "
                  << ec.message() << "\n";
        exit_code = 2;
        return;
      }
    }
    sim::VideoRecorder video;
    sim::FrameObserver observer;
    const sim::MotherParts parts = sim::BuildMotherParts(world->world);
    std::vector<sim::Point2> trail;
    cv::Mat topdown;
    sim::TopDownStyle style;
    const geometry::CameraIntrinsics intrinsics = world->system.intrinsics();
    style.camera_half_fov_rad = std::atan((intrinsics.width_px - 1) / 2.0 / intrinsics.kx_px);
    if (!o->video.empty()) {
      const cv::Size camera_px(intrinsics.width_px, intrinsics.height_px);
      const cv::Size frame_px = sim::SideBySideFrameSize(camera_px, {style.width_px, style.height_px});
      if (!video.Open(o->video, world->simulation.camera_rate_hz, frame_px)) {
        std::cerr << "mdock simulate: " << video.error() << "\n";
        exit_code = 2;
        return;
      }
      observer = [&](const sim::FrameView& f) {
        trail.push_back({f.X_WK.x_m, f.X_WK.y_m});
        char caption[160];
        std::snprintf(caption, sizeof caption, "t %.1f s | child %s | mother %s | %s", f.t_s,
                      control::ToString(f.child), control::ToString(f.mother),
                      f.found ? "seen" : "not seen");
        style.caption = caption;
        sim::DrawTopDown(world->world, parts, f.X_WM, f.X_WK, trail, style, topdown);
        video.Write(f.camera_bgr, topdown);
      };
    }

    sim::RunRecord record;
    sim::RunSummary summary;
    try {
      summary = sim::RunDocking(*world, *calibration, options, o->out.empty() ? nullptr : &record,
                                observer);
    } catch (const std::exception& e) {
      std::cerr << "mdock simulate: " << e.what() << "\n";
      exit_code = 1;
      return;
    }
    video.Close();
    nlohmann::json j = sim::SummaryJson(*world, options, summary);
    j["realtime_factor"] = summary.wall_time_s > 0 ? summary.time_s / summary.wall_time_s : 0.0;
    if (!o->out.empty()) {
      try {
        sim::WriteRunOutputs(o->out, *world, options, summary, record);
      } catch (const std::exception& e) {
        std::cerr << "mdock simulate: " << e.what() << "\n";
        exit_code = 1;
        return;
      }
      const std::string script = PlotScriptPath("plot_run.py", "MDOCK_PLOT_SCRIPT");
      if (!RunPlotScript(script, o->out)) {
        std::cerr << "mdock simulate: plotting failed (" << script << "); the CSV files are in "
                  << o->out << "\n";
        exit_code = 1;
      }
    }
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("%s docking from (%.2f m, %.2f m, %.0f deg), seed %llu, %s profile\n",
                  o->mode.c_str(), options.child_start_M.x_m, options.child_start_M.y_m,
                  options.child_start_M.yaw_rad * 180.0 / kPi,
                  static_cast<unsigned long long>(options.seed), o->profile.c_str());
      std::printf("  result            %s%s%s\n", summary.success ? "docked" : "FAILED: ",
                  summary.success ? "" : summary.failure.c_str(),
                  summary.failure_detail.empty() ? "" : (" (" + summary.failure_detail + ")").c_str());
      std::printf("  time              %.2f s (%d frames, benchmark found in %d)\n", summary.time_s,
                  summary.frames, summary.frames_found);
      std::printf("  child path        %.2f m\n", summary.child_path_m);
      std::printf("  mother rotation   %.1f deg\n", summary.mother_rotation_rad * 180.0 / kPi);
      if (summary.entered_directed) {
        std::printf("  entering directed dxe %.2f cm, dalpha %.2f deg (axis offset %.2f cm, heading %.2f deg)\n",
                    summary.final_dxe_cm, summary.final_dalpha_deg, summary.entry_axis_offset_cm,
                    summary.entry_heading_error_deg);
      }
      std::printf("  C4 events %d, retries %d; link: %llu sent, %llu lost\n", summary.c4_events,
                  summary.retries, static_cast<unsigned long long>(summary.link.sent),
                  static_cast<unsigned long long>(summary.link.lost));
      std::printf("  speed             %.0fx real time\n",
                  summary.wall_time_s > 0 ? summary.time_s / summary.wall_time_s : 0.0);
      if (!o->out.empty()) std::printf("  outputs           %s\n", o->out.c_str());
      if (!o->video.empty()) std::printf("  video             %s (%d frames)\n", o->video.c_str(), video.frames_written());
    }
    if (exit_code == 0 && !summary.success) exit_code = 3;
  });
}

}  // namespace mdock::app
