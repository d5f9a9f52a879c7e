// mdock: coordinated docking of a marsupial robot team from embedded vision.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "mdock/io/image_source.hpp"

int main(int argc, char** argv) {
  mdock::io::ConfigureOpenCvDecoding();
  CLI::App app{"mdock: coordinated docking of a marsupial robot team from embedded vision"};
  app.require_subcommand(1);
  int exit_code = 0;
  mdock::app::AddFeaturesCommand(app, exit_code);
  mdock::app::AddPrecisionCommand(app, exit_code);
  mdock::app::AddSynthCommand(app, exit_code);
  mdock::app::AddCalibrateCommand(app, exit_code);
  mdock::app::AddSimulateCommand(app, exit_code);
  mdock::app::AddExperimentCommand(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
