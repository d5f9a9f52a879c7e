// mdock: coordinated docking of a marsupial robot team from embedded vision.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>

#include "commands.hpp"
#ifdef MDOCK_HAVE_DDS
#include "mdock/transport/node_runtime.hpp"
#endif
#include "mdock/io/image_source.hpp"

int main(int argc, char** argv) {
#ifdef MDOCK_HAVE_DDS
  // The processes that run until a signal catch it from the first instruction on: one
  // sent while they load their configuration must not be lost.
  if (argc > 1 && (std::strcmp(argv[1], "world") == 0 || std::strcmp(argv[1], "child") == 0 ||
                   std::strcmp(argv[1], "mother") == 0)) {
    mdock::transport::InstallStopSignals();
  }
#endif
  mdock::io::ConfigureOpenCvDecoding();
  CLI::App app{"mdock: coordinated docking of a marsupial robot team from embedded vision"};
  app.require_subcommand(1);
  int exit_code = 0;
  mdock::app::AddFeaturesCommand(app, exit_code);
  mdock::app::AddPrecisionCommand(app, exit_code);
  mdock::app::AddSynthCommand(app, exit_code);
  mdock::app::AddCalibrateCommand(app, exit_code);
  mdock::app::AddSimulateCommand(app, exit_code);
  mdock::app::AddTeamCommand(app, exit_code);
  mdock::app::AddExperimentCommand(app, exit_code);
  mdock::app::AddConfigCommand(app, exit_code);
#ifdef MDOCK_HAVE_DDS
  mdock::app::AddWorldCommand(app, exit_code);
  mdock::app::AddChildCommand(app, exit_code);
  mdock::app::AddMotherCommand(app, exit_code);
  mdock::app::AddTopicsCommand(app, exit_code);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, and the exit code of every other bad input.
    std::fprintf(stderr, "mdock: %s (see mdock --help)\n", e.what());
    return 2;
  }
  return exit_code;
}
