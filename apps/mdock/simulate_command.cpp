// mdock simulate: one docking in the simulated world, closed through the real vision code.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/run_video.hpp"
#include "out_dir.hpp"
#include "run_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

struct SimulateOptions {
  RunCommandOptions run;
  std::string calibration, out, video;
  bool undock = false;
  bool record_frames = false;
};

int Simulate(const SimulateOptions& o) {
  auto run = PrepareRun(o.run, "simulate");
  const auto calibration =
      run ? LoadCalibrationOrReport(run->world, o.run.config, o.calibration, "simulate")
          : std::nullopt;
  if (!run || !calibration || !PrepareOutDir(o.out, "mdock simulate")) return 2;
  if (o.record_frames && o.out.empty()) {
    std::cerr << "mdock simulate: --record-frames needs --out DIR\n";
    return 2;
  }
  if (o.record_frames) run->options.replay_dir = (std::filesystem::path(o.out) / "replay").string();
  run->options.undock = o.undock;
  sim::RunVideo video(run->world);
  if (!o.video.empty() && !video.Open(o.video)) {
    std::cerr << "mdock simulate: " << video.error() << "\n";
    return 2;
  }
  sim::RunRecord record;
  sim::RunSummary summary;
  try {
    summary = sim::RunDocking(
        run->world, *calibration, run->options, o.out.empty() ? nullptr : &record,
        o.video.empty() ? sim::FrameObserver()
                        : [&](const sim::FrameView& f) { video.Observe(f); });
  } catch (const std::exception& e) {
    std::cerr << "mdock simulate: " << e.what() << "\n";
    return 1;
  }
  video.Close();
  const double realtime = summary.wall_time_s > 0 ? summary.time_s / summary.wall_time_s : 0.0;
  const int code =
      ReportRun(o.run, *run, summary, record, o.out, {{"realtime_factor", realtime}}, "simulate");
  if (!o.video.empty() && !o.run.json) {
    std::printf("  video             %s (%d frames)\n", o.video.c_str(), video.frames_written());
  }
  return code;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("simulate", "Run one docking in the simulated world");
  auto o = std::make_shared<SimulateOptions>();
  AddRunOptions(cmd, o->run);
  cmd->add_option("--calibration", o->calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  cmd->add_option("--out", o->out,
                  "Write trajectory/features/states/events CSV, summary.json and plots here");
  cmd->add_option("--video", o->video,
                  "Write the camera view beside a top-down view (.mp4 or .avi)");
  cmd->add_flag("--undock", o->undock, "After docking, lower the platform and reverse out");
  cmd->add_flag("--record-frames", o->record_frames,
                "Also write OUT/replay: the child's camera frames (raw BGR888), its inputs and "
                "outputs each step, and its configuration, to replay it elsewhere (the "
                "Cortex-M7 firmware's --replay)");
  cmd->callback([o, &exit_code] { exit_code = Simulate(*o); });
}

}  // namespace mdock::app
