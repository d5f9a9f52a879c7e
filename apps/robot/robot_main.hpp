// What both robot programs' main() do: catch the stop signals from the first instruction
// on, parse, and map a bad option to exit code 2 with one line on stderr.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>

#include "mdock/transport/node_runtime.hpp"

namespace mdock::app {

inline int RobotMain(CLI::App& app, int argc, char** argv, const std::function<int()>& run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", app.get_name().c_str(), e.what(),
                 app.get_name().c_str());
    return 2;
  }
  return run();
}

}  // namespace mdock::app
