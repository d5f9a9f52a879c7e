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
#include "run_options.hpp"
#include "world_option.hpp"

namespace mdock::app {


void AddSimulateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("simulate", "Run one docking in the simulated world");
  struct Options {
    RunCommandOptions run;
    std::string calibration, out, video;
    bool undock = false;
  };
  auto o = std::make_shared<Options>();
  AddRunOptions(cmd, o->run);
  cmd->add_option("--calibration", o->calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  cmd->add_option("--out", o->out, "Write trajectory/features/states/events CSV, summary.json and plots here");
  cmd->add_option("--video", o->video, "Write the camera view beside a top-down view (.mp4 or .avi)");
  cmd->add_flag("--undock", o->undock, "After docking, lower the platform and reverse out");
  cmd->callback([o, &exit_code] {
    auto prepared = PrepareRun(o->run, "simulate");
    if (!prepared) {
      exit_code = 2;
      return;
    }
    const sim::WorldConfig* world = &prepared->world;
    sim::RunOptions& options = prepared->options;
    const auto calibration = LoadCalibrationOrReport(*world, o->run.config, o->calibration, "simulate");
    if (!calibration) {
      exit_code = 2;
      return;
    }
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
    if (o->run.json) {
      std::printf("%s\n", j.dump().c_str());
    } else {
      PrintRunSummary(o->run, options, summary);
      if (!o->out.empty()) std::printf("  outputs           %s\n", o->out.c_str());
      if (!o->video.empty()) std::printf("  video             %s (%d frames)\n", o->video.c_str(), video.frames_written());
    }
    if (exit_code == 0 && !summary.success) exit_code = 3;
  });
}

}  // namespace mdock::app
