// mdock-mother: the mother robot on her own computer (robot-only build).
#include "robot_main.hpp"
#include "robot_options.hpp"

int main(int argc, char** argv) {
  mdock::transport::InstallStopSignals();
  CLI::App app{"mdock-mother: the mother robot over DDS (until SIGINT/SIGTERM)", "mdock-mother"};
  mdock::app::RobotOptions robot;
  double feature_timeout_s = 0.0;
  mdock::app::AddRobotOptions(
      &app, robot,
      "On exit, print one JSON object of the mother's counts and the features' latency");
  mdock::app::AddFeatureTimeoutOption(&app, feature_timeout_s);
  return mdock::app::RobotMain(app, argc, argv, [&] {
    mdock::transport::MotherProcessOptions p;
    p.robot = mdock::app::RobotProcessOf(robot, "mdock-mother");
    p.feature_timeout_s = feature_timeout_s;
    return mdock::transport::RunMotherProcess(p);
  });
}
