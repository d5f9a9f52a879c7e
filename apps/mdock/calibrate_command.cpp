// mdock calibrate: flist (Remark 2) and seu (eq. 7) measured in the simulated world.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "world_option.hpp"

namespace mdock::app {

void AddCalibrateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Measure flist and seu in the simulated world, as the paper pre-measures them");
  auto config_path = std::make_shared<std::string>();
  auto out_path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--config", *config_path, "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--out", *out_path, "Write the calibration YAML here (default: print it)");
  cmd->add_flag("--json", *json, "Print the samples as one JSON object instead of a table");
  cmd->callback([=, &exit_code] {
    const auto world = LoadWorldOrReport(*config_path, "calibrate");
    if (!world) {
      exit_code = 2;
      return;
    }
    std::vector<sim::CalibrationSample> samples;
    config::CalibrationFile file;
    try {
      file = sim::CalibrateInSimulation(*world, &samples);
    } catch (const std::exception& e) {
      std::cerr << "mdock calibrate: " << e.what() << "\n";
      exit_code = 1;
      return;
    }
    const std::string header =
        "Written by `mdock calibrate" + (config_path->empty() ? "" : " --config " + *config_path) +
        "`: the child's camera put at calibration.matching_distance_m from Ih at each angle from\n"
        "the entry axis, looking at Ih (flist, Remark 2), and head-on at de (seu, eq. 7); ideal\n"
        "images, fast detector. A calibration measured with real images uses the same format.";
    const std::string text = config::FormatCalibrationFile(file, header);
    int missing = 0;
    std::string missing_angles;
    for (const sim::CalibrationSample& s : samples) {
      if (s.found) continue;
      ++missing;
      missing_angles += (missing_angles.empty() ? "" : ", ") + std::to_string(static_cast<int>(std::lround(s.angle_deg)));
    }
    if (missing > 0) {
      std::cerr << "mdock calibrate: warning: the benchmark was not found at " << missing
                << " angle(s) (" << missing_angles << " deg); flist has no entry there\n";
    }
    if (!out_path->empty()) {
      std::ofstream out(*out_path);
      out << text;
      out.close();
      if (!out) {
        std::cerr << "mdock calibrate: --out " << *out_path << ": cannot be written: "
                  << std::strerror(errno) << "\n";
        exit_code = 2;
        return;
      }
    }
    if (*json) {
      nlohmann::ordered_json j;
      j["seu_px"] = file.calibration.seu_px;
      j["criterion_distance_m"] = file.calibration.criterion_distance_m;
      j["matching_distance_m"] = file.calibration.matching_distance_m;
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const sim::CalibrationSample& s : samples) {
        list.push_back({{"angle_deg", s.angle_deg}, {"distance_m", s.distance_m},
                        {"found", s.found}, {"kh", s.kh}, {"su_px", s.su_px},
                        {"model_kh", s.model_kh}, {"model_su_px", s.model_su_px}});
      }
      j["samples"] = list;
      std::printf("%s\n", j.dump().c_str());
    } else if (out_path->empty()) {
      std::printf("%s", text.c_str());
    } else {
      std::printf("calibration: seu = %.1f px at de = %.3f m; flist of %zu entries at %.3f m -> %s\n",
                  file.calibration.seu_px, file.calibration.criterion_distance_m,
                  file.calibration.flist.size(), file.calibration.matching_distance_m,
                  out_path->c_str());
      std::printf("  %9s %8s %10s %10s %9s %9s\n", "angle_deg", "found", "kh", "model_kh", "su_px",
                  "model_su");
      for (const sim::CalibrationSample& s : samples) {
        std::printf("  %9.1f %8s %10.5f %10.5f %9.1f %9.1f\n", s.angle_deg, s.found ? "yes" : "NO",
                    s.kh, s.model_kh, s.su_px, s.model_su_px);
      }
    }
  });
}

}  // namespace mdock::app
