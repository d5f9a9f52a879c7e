#include "mdock/sim/run_outputs.hpp"
#include "mdock/sim/plot_script.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fixed_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mdock::sim {

namespace {

using util::kPi;

// printf onto a string.
__attribute__((format(printf, 2, 3))) void Appendf(std::string& out, const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out.append(line, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof line) - 1)));
}

// Fixed formatting, so that the same run gives the same bytes.
std::string Num(double value, int decimals = 6) { return util::FixedDecimals(value, decimals); }

class CsvFile {
 public:
  CsvFile(const std::filesystem::path& path, const char* header) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error(path_.string() + ": cannot be written");
    out_ << header << "\n";
  }
  std::ofstream& out() { return out_; }
  void Close() {
    out_.close();
    if (!out_) throw std::runtime_error(path_.string() + ": write failed");
  }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace

int ChildStateCode(control::ChildState s) {
  switch (s) {
    case control::ChildState::kDocked: return 5;
    case control::ChildState::kUndocking: return 6;
    case control::ChildState::kUndocked: return 7;
    default: return control::PaperCState(s);
  }
}

int MotherStateCode(control::MotherState s) {
  switch (s) {
    case control::MotherState::kLifting: return 4;
    case control::MotherState::kHolding: return 5;
    case control::MotherState::kLowering: return 6;
    case control::MotherState::kIdle: return 7;
    default: return control::PaperMState(s);
  }
}

nlohmann::json SummaryJson(const WorldConfig& config, const RunOptions& options,
                           const RunSummary& s) {
  nlohmann::json j;
  j["success"] = s.success;
  j["failure"] = ToString(s.failure);
  j["failure_detail"] = s.failure_detail;
  j["time_s"] = s.time_s;
  j["child_path_m"] = s.child_path_m;
  j["mother_rotation_rad"] = s.mother_rotation_rad;
  j["entered_directed"] = s.entered_directed;
  j["final_dxe_cm"] = s.entered_directed ? nlohmann::json(s.final_dxe_cm) : nlohmann::json();
  j["final_dalpha_deg"] =
      s.entered_directed ? nlohmann::json(s.final_dalpha_deg) : nlohmann::json();
  j["entry_time_s"] = s.entered_directed ? nlohmann::json(s.entry_time_s) : nlohmann::json();
  j["entry_axis_offset_cm"] =
      s.entered_directed ? nlohmann::json(s.entry_axis_offset_cm) : nlohmann::json();
  j["entry_heading_error_deg"] =
      s.entered_directed ? nlohmann::json(s.entry_heading_error_deg) : nlohmann::json();
  j["c4_events"] = s.c4_events;
  j["retries"] = s.retries;
  j["frames"] = s.frames;
  j["frames_found"] = s.frames_found;
  j["mode"] = control::ToString(options.mode);
  j["profile"] = options.profile;
  j["seed"] = options.seed;
  j["start"] = {{"x_m", options.child_start_M.x_m},
                {"y_m", options.child_start_M.y_m},
                {"yaw_deg", options.child_start_M.yaw_rad * 180.0 / kPi}};
  // Each count is split exactly by the next: sent = lost + delivered + in_flight;
  // delivered = superseded + taken; taken = accepted + rejected + dropped_at_restart.
  j["link"] = {{"sent", s.link.sent},
               {"lost", s.link.lost},
               {"delivered", s.link.delivered},
               {"in_flight", s.link.in_flight}};
  const robot::MotherMessageCounts& m = s.mother_messages;
  if (s.mother_messages_counted) {
    j["mother_messages"] = {{"delivered", s.link.delivered},
                            {"superseded", s.mother_superseded},
                            {"taken", m.arrived},
                            {"accepted", m.accepted},
                            {"rejected", m.rejected},
                            {"dropped_at_restart", m.dropped_at_restart}};
  }
  j["trial"] = {{"gain", s.gain},
                {"cast_r", s.cast_r},
                {"cast_g", s.cast_g},
                {"cast_b", s.cast_b},
                {"blur_sigma_px", s.blur_sigma_px}};
  j["camera"] = {{"width_px", config.system.camera.width_px},
                 {"height_px", config.system.camera.height_px}};
  const WorldSpec& w = config.world;
  j["world"] = {{"body_length_m", w.mother.body_length_m},
                {"body_width_m", w.mother.body_width_m},
                {"station_depth_m", w.station.depth_m},
                {"entrance_width_m", w.station.entrance_width_m},
                {"wall_thickness_m", w.station.wall_thickness_m},
                {"child_length_m", w.child.length_m},
                {"child_width_m", w.child.width_m}};
  return j;
}

void WriteRunOutputs(const std::string& dir, const WorldConfig& config, const RunOptions& options,
                     const RunSummary& summary, const RunRecord& record) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory: " + ec.message());
  const fs::path base(dir);
  {
    CsvFile f(base / "trajectory.csv",
              "t_s,child_x_m,child_y_m,child_yaw_rad,mother_yaw_rad,child_v_mps,"
              "child_omega_radps,mother_omega_radps,platform_raised");
    for (const TrajectoryRow& r : record.trajectory) {
      f.out() << Num(r.t_s, 4) << ',' << Num(r.X_WK.x_m) << ',' << Num(r.X_WK.y_m) << ','
              << Num(r.X_WK.yaw_rad) << ',' << Num(r.mother_yaw_rad) << ',' << Num(r.child_v_mps)
              << ',' << Num(r.child_omega_radps) << ',' << Num(r.mother_omega_radps) << ','
              << (r.platform_raised ? 1 : 0) << '\n';
    }
    f.Close();
  }
  {
    CsvFile f(base / "features.csv",
              "t_s,frame,found,uh_px,vh_px,kh,su_px,ng,fit_rms_px,true_alpha_rad,true_xe_m,"
              "true_ye_m,model_in_view,model_uh_px,model_vh_px,model_kh,model_su_px,"
              "kh_corrected");
    for (const FeatureRow& r : record.features) {
      f.out() << Num(r.t_s, 4) << ',' << r.frame << ',' << (r.found ? 1 : 0) << ','
              << Num(r.uh_px, 3) << ',' << Num(r.vh_px, 3) << ',' << Num(r.kh) << ','
              << Num(r.su_px, 1) << ',' << r.ng << ',' << Num(r.fit_rms_px, 3) << ','
              << Num(r.true_alpha_rad) << ',' << Num(r.true_xe_m) << ',' << Num(r.true_ye_m) << ','
              << (r.model_in_view ? 1 : 0) << ',' << Num(r.model_uh_px, 3) << ','
              << Num(r.model_vh_px, 3) << ',' << Num(r.model_kh) << ',' << Num(r.model_su_px, 1)
              << ',' << Num(r.kh_corrected) << '\n';
    }
    f.Close();
  }
  {
    CsvFile f(base / "states.csv", "t_s,child_state,mother_state,c_state,m_state,c_code,m_code");
    for (const StateRow& r : record.states) {
      f.out() << Num(r.t_s, 4) << ',' << control::ToString(r.child) << ','
              << control::ToString(r.mother) << ',' << control::PaperCState(r.child) << ','
              << control::PaperMState(r.mother) << ',' << ChildStateCode(r.child) << ','
              << MotherStateCode(r.mother) << '\n';
    }
    f.Close();
  }
  {
    CsvFile f(base / "events.csv", "t_s,robot,from,to,cause");
    for (const EventRow& r : record.events) {
      std::string cause = r.cause;
      for (char& c : cause) {
        if (c == ',' || c == '"' || c == '\n') c = ';';
      }
      f.out() << Num(r.t_s, 4) << ',' << r.robot << ',' << r.from << ',' << r.to << ',' << cause
              << '\n';
    }
    f.Close();
  }
  const fs::path summary_path = base / "summary.json";
  std::ofstream out(summary_path);
  if (!out) throw std::runtime_error(summary_path.string() + ": cannot be written");
  nlohmann::json j = SummaryJson(config, options, summary);
  // Which kh features.csv holds, for the plot's label: the runs in one process record the
  // detector's raw slope (and kh_corrected beside it), `mdock world` the child's message.
  j["features_kh"] = record.features_kh_raw ? "raw" : "roll_corrected";
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(summary_path.string() + ": write failed");
}

OutputsWritten WriteRunOutputsAndPlots(const std::string& dir, const WorldConfig& config,
                                       const RunOptions& options, const RunSummary& summary,
                                       const RunRecord& record) {
  try {
    WriteRunOutputs(dir, config, options, summary, record);
  } catch (const std::exception& e) {
    return {e.what(), ""};
  }
  return PlotOutputs(PlotScriptPath("plot_run.py", "MDOCK_PLOT_SCRIPT"), dir, "CSV files");
}

std::string FormatRunSummary(const RunOptions& options, const RunSummary& summary) {
  std::string out;
  Appendf(out, "%s docking from (%.2f m, %.2f m, %.0f deg), seed %llu, %s profile\n",
          control::ToString(options.mode), options.child_start_M.x_m, options.child_start_M.y_m,
          options.child_start_M.yaw_rad * 180.0 / kPi,
          static_cast<unsigned long long>(options.seed), options.profile.c_str());
  const std::string detail =
      summary.failure_detail.empty() ? "" : " (" + summary.failure_detail + ")";
  Appendf(out, "  result            %s%s%s\n",
          summary.success ? (options.undock ? "docked and undocked" : "docked") : "FAILED: ",
          summary.success ? "" : ToString(summary.failure), detail.c_str());
  Appendf(out, "  time              %.2f s (%d frames, benchmark found in %d)\n", summary.time_s,
          summary.frames, summary.frames_found);
  Appendf(out, "  child path        %.2f m\n", summary.child_path_m);
  Appendf(out, "  mother rotation   %.1f deg\n", summary.mother_rotation_rad * 180.0 / kPi);
  if (summary.entered_directed) {
    Appendf(out,
            "  entering directed dxe %.2f cm, dalpha %.2f deg (axis offset %.2f cm, heading %.2f "
            "deg)\n",
            summary.final_dxe_cm, summary.final_dalpha_deg, summary.entry_axis_offset_cm,
            summary.entry_heading_error_deg);
  }
  Appendf(out, "  C4 events %d, retries %d; link: %llu sent, %llu lost\n", summary.c4_events,
          summary.retries, static_cast<unsigned long long>(summary.link.sent),
          static_cast<unsigned long long>(summary.link.lost));
  Appendf(out, "  speed             %.0fx real time\n",
          summary.wall_time_s > 0 ? summary.time_s / summary.wall_time_s : 0.0);
  return out;
}

}  // namespace mdock::sim
