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

// Where seu and de came from: a calibration file, or Table 1 / the configuration.
struct CriterionSource {
  std::string calibration;  // "" none: the configuration's docking.criterion_su_px
  int seu_px = 0;
  double criterion_distance_cm = 0.0;
};

void PrintJson(const geometry::PrecisionReport& r, const CriterionSource& source) {
  nlohmann::ordered_json j;
  j["calibration"] = source.calibration.empty() ? nlohmann::ordered_json()
                                                : nlohmann::ordered_json(source.calibration);
  j["seu_px"] = source.seu_px;
  j["criterion_distance_cm"] = source.criterion_distance_cm;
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

void PrintText(const geometry::PrecisionReport& r, const std::string& config_path,
               const CriterionSource& source) {
  std::printf("precision analysis (section 3.4)%s\n",
              config_path.empty() ? ", Table 1" : (", " + config_path).c_str());
  std::printf("  seu %d px at de %.1f cm, %s\n", source.seu_px, source.criterion_distance_cm,
              source.calibration.empty()
                  ? (config_path.empty() ? "Table 1's" : "the configuration's docking section")
                  : ("from " + source.calibration).c_str());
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
  auto loaded = LoadConfigOrReport(o.config, "precision");
  if (!loaded) return 2;
  config::SystemConfig* cfg = &loaded->system;
  // seu as docking uses it: --calibration, else a world file's simulation.calibration_file,
  // else the configuration's (Table 1's) docking.criterion_su_px.
  CriterionSource source;
  source.calibration = o.calibration;
  if (source.calibration.empty()) source.calibration = loaded->world_calibration;
  if (!source.calibration.empty()) {
    try {
      const config::CalibrationFile file = config::LoadCalibrationFile(source.calibration);
      cfg->docking.criterion_su_px = static_cast<int>(std::lround(file.calibration.seu_px));
      cfg->docking.criterion_distance_cm = file.calibration.criterion_distance_m * 100.0;
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "mdock precision: %s\n", e.what());
      return 2;
    }
  }
  source.seu_px = cfg->docking.criterion_su_px;
  source.criterion_distance_cm = cfg->docking.criterion_distance_cm;
  const geometry::PrecisionReport r = geometry::AnalysePrecision(cfg->precision_inputs());
  if (o.json) {
    PrintJson(r, source);
  } else {
    PrintText(r, o.config, source);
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
                  "Take seu and de from this calibration file (mdock calibrate; default: a world "
                  "file's simulation.calibration_file)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, &exit_code] { exit_code = Precision(*o); });
}

}  // namespace mdock::app
