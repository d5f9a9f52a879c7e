#include "run_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "mdock/util/angles.hpp"
#include "option_checks.hpp"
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

void AddModeOption(CLI::App* cmd, std::string& mode) {
  cmd->add_option("--mode", mode, "coordinated (the mother turns) or independent (she stays still)")
      ->check(CLI::IsMember({"coordinated", "independent"}));
}

void AddRunOptions(CLI::App* cmd, RunCommandOptions& o) {
  cmd->add_option("--config", o.config, "World file (default: the built-in config/world.yaml values)");
  AddModeOption(cmd, o.mode);
  cmd->add_option("--child", o.child,
                  "Child start X,Y,YAW in the mother's frame (m, m, deg; +x her forward, +y her "
                  "left, the station entrance faces -x); use --child=-1.2,0.4,150 for negatives")
      ->allow_extra_args(false);
  cmd->add_option("--seed", o.seed, "Seed of every random draw of the run");
  cmd->add_option("--profile", o.profile, "Noise profile from the world file: realistic or ideal");
  cmd->add_option("--max-time", o.max_time_s, "Give up after this many simulated seconds")
      ->check(FiniteInRange(1e-3, 36000.0));
  cmd->add_flag("--json", o.json, "Print one JSON summary object");
}

control::DockingMode ParseMode(const std::string& mode) {
  return mode == "independent" ? control::DockingMode::kIndependent : control::DockingMode::kCoordinated;
}

std::optional<PreparedRun> PrepareRun(const RunCommandOptions& o, const char* command) {
  auto world = LoadWorldOrReport(o.config, command);
  if (!world) return std::nullopt;
  if (!world->profiles.count(o.profile)) {
    std::cerr << "mdock " << command << ": --profile: '" << o.profile << "' is not a profile of "
              << (o.config.empty() ? "the built-in world" : o.config) << "\n";
    return std::nullopt;
  }
  PreparedRun run{std::move(*world), {}};
  std::string error;
  if (!ParsePose(o.child, run.options.child_start_M, error)) {
    std::cerr << "mdock " << command << ": " << error << "\n";
    return std::nullopt;
  }
  const std::vector<std::string> start_problems = sim::CheckStartPose(run.world, run.options.child_start_M);
  if (!start_problems.empty()) {
    std::cerr << "mdock " << command << ": --child " << o.child << ": " << start_problems.front() << "\n";
    return std::nullopt;
  }
  run.options.mode = ParseMode(o.mode);
  run.options.seed = o.seed;
  run.options.profile = o.profile;
  run.options.max_time_s = o.max_time_s;
  return run;
}

void AddRobotOptions(CLI::App* cmd, RobotCommandOptions& o, const char* json_help) {
  cmd->add_option("--config", o.config, "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", o.calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  AddModeOption(cmd, o.mode);
  cmd->add_option("--namespace", o.ns, "Prefix of every topic (as a ROS 2 namespace), e.g. robots/a");
  cmd->add_flag("--json", o.json, json_help);
}

std::optional<PreparedRobot> PrepareRobot(const RobotCommandOptions& o, const char* command) {
  auto world = LoadWorldOrReport(o.config, command);
  if (!world) return std::nullopt;
  const auto calibration = LoadCalibrationOrReport(*world, o.config, o.calibration, command);
  if (!calibration) return std::nullopt;
  const control::DockingMode mode = ParseMode(o.mode);
  const robot::RobotConfig robot = world->robot();
  PreparedRobot prepared{std::move(*world), mode, {}};
  prepared.params.child = robot::ChildTaskParamsFor(robot, *calibration, mode);
  prepared.params.mother = robot::MotherTaskParamsFor(robot, *calibration, mode);
  return prepared;
}

void PrintRunSummary(const RunCommandOptions& o, const sim::RunOptions& options,
                     const sim::RunSummary& summary) {
  std::printf("%s docking from (%.2f m, %.2f m, %.0f deg), seed %llu, %s profile\n", o.mode.c_str(),
              options.child_start_M.x_m, options.child_start_M.y_m,
              options.child_start_M.yaw_rad * 180.0 / kPi, static_cast<unsigned long long>(options.seed),
              o.profile.c_str());
  std::printf("  result            %s%s%s\n",
              summary.success ? (options.undock ? "docked and undocked" : "docked") : "FAILED: ",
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
}

}  // namespace mdock::app
