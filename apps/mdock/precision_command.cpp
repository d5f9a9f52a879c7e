// mdock precision: the precision analysis of section 3.4 (eqs. 9-16) and eq. 8.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "config_option.hpp"
#include "mdock/config/calibration_file.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::app {

namespace {

struct PrecisionOptions {
  std::string config, calibration;
  bool json = false;
};

void PrintJson(const geometry::PrecisionReport& r) {
  nlohmann::ordered_json j;
  j["Duf"] = r.duf_px2;
  j["Eu"] = r.eu_px;
  j["Dvi"] = r.dvi_px2;
  j["Ek"] = r.ek;
  j["dxe_cm"] = r.dxe_bound_cm;
  j["dalpha_deg"] = r.dalpha_bound_rad * 180.0 / util::kPi;
  j["eq8_lhs_cm"] = r.eq8_lhs_cm;
  j["eq8_rhs_cm"] = r.eq8_rhs_cm;
  j["feasible"] = r.feasible;
  std::printf("%s\n", j.dump().c_str());
}

void PrintText(const geometry::PrecisionReport& r, const std::string& config_path) {
  std::printf("precision analysis (section 3.4)%s\n",
              config_path.empty() ? ", Table 1" : (", " + config_path).c_str());
  std::printf("  eq. 9   Duf          = %.4f px^2\n", r.duf_px2);
  std::printf("  eq. 10  Eu          <= %.4f px\n", r.eu_px);
  std::printf("  eq. 13  Dvi          = %.4f px^2\n", r.dvi_px2);
  std::printf("  eq. 14  Ek          ~= %.6f\n", r.ek);
  std::printf("  eq. 11  |d_eps|     <= %.3f deg\n",
              r.heading_offset_bound_rad * 180.0 / util::kPi);
  std::printf("  eq. 12  |dxe|        < %.3f cm\n", r.dxe_bound_cm);
  std::printf("  eq. 16  |dalpha|     < %.3f deg   (the paper prints 0.96 deg; see README)\n",
              r.dalpha_bound_rad * 180.0 / util::kPi);
  std::printf("  eq. 8   be cos|dalpha|/2 = %.3f cm  %s  |dxe| + bc/2 = %.3f cm\n", r.eq8_lhs_cm,
              r.feasible ? ">" : "<=", r.eq8_rhs_cm);
  std::printf("  docking %s\n", r.feasible ? "feasible" : "NOT feasible");
}

int Precision(const PrecisionOptions& o) {
  auto cfg = LoadConfigOrReport(o.config, "precision");
  if (!cfg) return 2;
  if (!o.calibration.empty()) {
    try {
      const config::CalibrationFile file = config::LoadCalibrationFile(o.calibration);
      cfg->docking.criterion_su_px = static_cast<int>(std::lround(file.calibration.seu_px));
      cfg->docking.criterion_distance_cm = file.calibration.criterion_distance_m * 100.0;
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "mdock precision: %s\n", e.what());
      return 2;
    }
  }
  const geometry::PrecisionReport r = geometry::AnalysePrecision(cfg->precision_inputs());
  if (o.json) {
    PrintJson(r);
  } else {
    PrintText(r, o.config);
  }
  return 0;
}

}  // namespace

void AddPrecisionCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "precision", "Bounds on the docking offsets from the precision analysis (eqs. 9-16, 8)");
  auto o = std::make_shared<PrecisionOptions>();
  cmd->add_option("--config", o->config, "YAML configuration (default: Table 1 of the paper)");
  cmd->add_option("--calibration", o->calibration,
                  "Take seu and de from this calibration file (mdock calibrate)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, &exit_code] { exit_code = Precision(*o); });
}

}  // namespace mdock::app
