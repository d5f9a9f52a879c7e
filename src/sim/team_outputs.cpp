#include "mdock/sim/team_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mdock/sim/plot_script.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fixed_format.hpp"

namespace mdock::sim {

namespace {

std::string Num(double value, int decimals = 6) { return util::FixedDecimals(value, decimals); }

std::string Csv(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::ofstream Open(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
  return out;
}

void Close(std::ofstream& out, const std::filesystem::path& path) {
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

void WriteTeamOutputs(const std::string& dir, const TeamOptions& options,
                      const TeamSummary& summary, const TeamRecord& record) {
  namespace fs = std::filesystem;
  const fs::path base(dir);
  {
    const fs::path p = base / "trajectory.csv";
    std::ofstream f = Open(p);
    f << "t_s,id,x_m,y_m,yaw_rad,mother_yaw_rad,v_mps,omega_radps,on_floor\n";
    for (const TeamTrajectoryRow& r : record.trajectory) {
      f << Num(r.t_s, 4) << ',' << r.id << ',' << Num(r.X_WK.x_m) << ',' << Num(r.X_WK.y_m) << ','
        << Num(r.X_WK.yaw_rad) << ',' << Num(r.mother_yaw_rad) << ',' << Num(r.v_mps) << ','
        << Num(r.omega_radps) << ',' << (r.on_floor ? 1 : 0) << '\n';
    }
    Close(f, p);
  }
  {
    const fs::path p = base / "states.csv";
    std::ofstream f = Open(p);
    f << "t_s,id,state\n";
    for (const TeamStateRow& r : record.states)
      f << Num(r.t_s, 4) << ',' << r.id << ',' << Csv(r.state) << '\n';
    Close(f, p);
  }
  {
    const fs::path p = base / "events.csv";
    std::ofstream f = Open(p);
    f << "t_s,robot,from,to,cause\n";
    for (const EventRow& r : record.events) {
      f << Num(r.t_s, 4) << ',' << r.robot << ',' << r.from << ',' << r.to << ',' << Csv(r.cause)
        << '\n';
    }
    Close(f, p);
  }
  const fs::path p = base / "summary.json";
  std::ofstream f = Open(p);
  f << TeamSummaryJson(options, summary).dump(2) << "\n";
  Close(f, p);
}

}  // namespace

nlohmann::json TeamSummaryJson(const TeamOptions& options, const TeamSummary& s) {
  nlohmann::json j;
  j["success"] = s.success;
  j["failure"] = ToString(s.failure);
  j["failure_detail"] = s.failure_detail;
  j["time_s"] = s.time_s;
  nlohmann::json children = nlohmann::json::array();
  for (const TeamChildSummary& c : s.children) {
    nlohmann::json cj;
    cj["id"] = c.id;
    cj["success"] = c.success;
    cj["failure"] = ToString(c.failure);
    cj["failure_detail"] = c.failure_detail;
    cj["job"] = control::ToString(c.job);
    cj["time_s"] = c.time_s;
    cj["capsule"] = c.capsule + 1;
    cj["path_m"] = c.path_m;
    cj["wait_s"] = c.wait_s;
    cj["entered_directed"] = c.entered_directed;
    cj["final_dxe_cm"] = c.final_dxe_cm;
    cj["final_dalpha_deg"] = c.final_dalpha_deg;
    cj["retries"] = c.retries;
    if (c.park.given) {
      cj["park_target"] = {c.park.x_m, c.park.y_m, c.park.yaw_rad / util::kRadPerDeg};
      cj["park_error_m"] = c.park_error_m;
      cj["park_yaw_error_deg"] = c.park_yaw_error_deg;
    }
    children.push_back(cj);
  }
  j["children"] = children;
  j["mother_rotation_rad"] = s.mother_rotation_rad;
  j["collisions"] = s.collisions;
  j["frames"] = s.frames;
  j["sweep_hold_s"] = s.frames > 0 ? s.sweep_hold_steps * (s.time_s / s.frames) : 0.0;
  j["seed"] = options.seed;
  j["policy"] = control::ToString(options.mission.policy);
  j["sequential"] = options.sequential;
  j["profile"] = options.profile;
  j["mode"] = control::ToString(options.mode);
  j["realtime_factor"] = s.wall_time_s > 0 ? s.time_s / s.wall_time_s : 0.0;
  return j;
}

std::string FormatTeamSummary(const TeamOptions& options, const TeamSummary& s) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "team of %zu, %s policy%s, seed %llu, %s profile\n",
                options.children.size(), control::ToString(options.mission.policy),
                options.sequential ? ", one after another" : "",
                static_cast<unsigned long long>(options.seed), options.profile.c_str());
  out += line;
  std::snprintf(line, sizeof line, "  result            %s%s%s\n",
                s.success ? "done" : "FAILED: ", s.success ? "" : ToString(s.failure),
                s.failure_detail.empty() ? "" : (" (" + s.failure_detail + ")").c_str());
  out += line;
  std::snprintf(line, sizeof line, "  time              %.2f s (%d frames)\n", s.time_s, s.frames);
  out += line;
  std::snprintf(line, sizeof line, "  mother rotation   %.1f deg, collisions %d\n",
                s.mother_rotation_rad / util::kRadPerDeg, s.collisions);
  out += line;
  out += "  child  job          result      time_s  capsule  path_m  wait_s  dxe_cm  dalpha_deg\n";
  for (const TeamChildSummary& c : s.children) {
    std::snprintf(line, sizeof line,
                  "  %5u  %-11s  %-10s  %6.1f  %7d  %6.2f  %6.1f  %6.2f  %10.2f\n", c.id,
                  control::ToString(c.job), c.success ? "ok" : ToString(c.failure), c.time_s,
                  c.capsule + 1, c.path_m, c.wait_s, c.final_dxe_cm, c.final_dalpha_deg);
    out += line;
  }
  std::snprintf(line, sizeof line, "  speed             %.0fx real time\n",
                s.wall_time_s > 0 ? s.time_s / s.wall_time_s : 0.0);
  out += line;
  return out;
}

OutputsWritten WriteTeamOutputsAndPlots(const std::string& dir, const TeamOptions& options,
                                        const TeamSummary& summary, const TeamRecord& record) {
  try {
    WriteTeamOutputs(dir, options, summary, record);
  } catch (const std::exception& e) {
    return {e.what(), ""};
  }
  return PlotOutputs(PlotScriptPath("plot_team.py", "MDOCK_TEAM_PLOT_SCRIPT"), dir, "CSV files");
}

}  // namespace mdock::sim
