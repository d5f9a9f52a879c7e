// mdock mother: the mother robot as her own process over DDS (transport::RunMotherProcess).
#include "commands.hpp"
#include "robot_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

void AddMotherCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "mother", "Run the mother robot as her own process over DDS (until SIGINT/SIGTERM)");
  struct Options {
    RobotOptions robot;
    double feature_timeout_s = 0.0;
  };
  auto o = std::make_shared<Options>();
  AddRobotOptions(
      cmd, o->robot,
      "On exit, print one JSON object of the mother's counts and the features' one-way latency");
  AddFeatureTimeoutOption(cmd, o->feature_timeout_s);
  cmd->callback([o, &exit_code] {
    transport::MotherProcessOptions p;
    p.robot = RobotProcessOf(o->robot, "mdock mother");
    p.robot.fallback_calibration = SimulatedCalibration;
    p.feature_timeout_s = o->feature_timeout_s;
    exit_code = transport::RunMotherProcess(p);
  });
}

}  // namespace mdock::app
