// mdock calibrate: flist (Remark 2) and seu (eq. 7) measured in the simulated world.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

struct CalibrateOptions {
  std::string config, out;
  bool json = false;
};

int Calibrate(const CalibrateOptions& o) {
  const auto world = LoadWorldOrReport(o.config, "calibrate");
  if (!world) return 2;
  std::vector<sim::CalibrationSample> samples;
  config::CalibrationFile file;
  try {
    file = sim::CalibrateInSimulation(*world, &samples);
  } catch (const std::exception& e) {
    std::cerr << "mdock calibrate: " << e.what() << "\n";
    return 1;
  }
  const std::string text = config::FormatCalibrationFile(file, sim::CalibrationHeader(o.config));
  const std::string missing = sim::MissingAngles(samples);
  if (!missing.empty()) {
    std::cerr << "mdock calibrate: warning: the benchmark was not found at " << missing
              << " deg; flist has no entry there\n";
  }
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    out << text;
    out.close();
    if (!out) {
      std::cerr << "mdock calibrate: --out " << o.out
                << ": cannot be written: " << std::strerror(errno) << "\n";
      return 2;
    }
  }
  if (o.json) {
    std::printf("%s\n", sim::CalibrationJson(file, samples).dump().c_str());
  } else {
    std::printf("%s", o.out.empty() ? text.c_str()
                                    : sim::FormatCalibrationTable(file, samples, o.out).c_str());
  }
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "calibrate", "Measure flist and seu in the simulated world, as the paper pre-measures them");
  auto o = std::make_shared<CalibrateOptions>();
  cmd->add_option("--config", o->config,
                  "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--out", o->out, "Write the calibration YAML here (default: print it)");
  cmd->add_flag("--json", o->json, "Print the samples as one JSON object instead of a table");
  CLI::App* colours = AddCalibrateColoursCommand(*cmd, exit_code);
  // `calibrate colours` is its own command: the world's calibration does not run after it.
  cmd->callback([o, colours, &exit_code] {
    if (!colours->parsed()) exit_code = Calibrate(*o);
  });
}

}  // namespace mdock::app
