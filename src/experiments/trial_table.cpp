#include "mdock/experiments/trial_table.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fixed_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace mdock::experiments {

namespace {

using util::kPi;

std::string Num(double value, int decimals) { return util::FixedDecimals(value, decimals); }

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

const char* TrialCsvHeader() {
  return "index,seed,experiment,group,group_value,mode,profile,start_x_m,start_y_m,start_yaw_deg,"
         "success,failure,time_s,child_path_m,mother_rotation_rad,entered_directed,final_dxe_cm,"
         "final_dalpha_deg,retries,c4_events,frames";
}

TrialRow MakeRow(Experiment experiment, const TrialSpec& spec, const sim::RunSummary& s) {
  TrialRow r;
  r.index = spec.index;
  r.seed = spec.seed;
  r.experiment = ToString(experiment);
  r.group = spec.group;
  r.group_value = spec.group_value;
  r.mode = spec.options.mode;
  r.profile = spec.options.profile;
  r.start_x_m = spec.options.child_start_M.x_m;
  r.start_y_m = spec.options.child_start_M.y_m;
  r.start_yaw_deg = spec.options.child_start_M.yaw_rad * 180.0 / kPi;
  r.success = s.success;
  r.failure = s.failure;
  r.time_s = s.time_s;
  r.child_path_m = s.child_path_m;
  r.mother_rotation_rad = s.mother_rotation_rad;
  r.entered_directed = s.entered_directed;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.final_dxe_cm = s.entered_directed ? s.final_dxe_cm : nan;
  r.final_dalpha_deg = s.entered_directed ? s.final_dalpha_deg : nan;
  r.retries = s.retries;
  r.c4_events = s.c4_events;
  r.frames = s.frames;
  return r;
}

std::string FormatTrialCsv(const std::vector<TrialRow>& rows) {
  std::string out = std::string(TrialCsvHeader()) + "\n";
  for (const TrialRow& r : rows) {
    out += std::to_string(r.index) + ',' + std::to_string(r.seed) + ',' + r.experiment + ',' +
           std::to_string(r.group) + ',' + Num(r.group_value, 3) + ',' + control::ToString(r.mode) +
           ',' + r.profile + ',' + Num(r.start_x_m, 4) + ',' + Num(r.start_y_m, 4) + ',' +
           Num(r.start_yaw_deg, 3) + ',' + (r.success ? "1" : "0") + ',' +
           sim::ToString(r.failure) + ',' + Num(r.time_s, 4) + ',' + Num(r.child_path_m, 4) + ',' +
           Num(r.mother_rotation_rad, 4) + ',' + (r.entered_directed ? "1" : "0") + ',' +
           Num(r.final_dxe_cm, 4) + ',' + Num(r.final_dalpha_deg, 4) + ',' +
           std::to_string(r.retries) + ',' + std::to_string(r.c4_events) + ',' +
           std::to_string(r.frames) + '\n';
  }
  return out;
}

std::vector<TrialRow> ReadTrialCsv(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the file");
  std::ostringstream text;
  text << file.rdbuf();
  return ParseTrialCsv(text.str(), path);
}

std::vector<TrialRow> ParseTrialCsv(const std::string& csv_text, const std::string& path) {
  std::istringstream in(csv_text);
  std::string line;
  if (!std::getline(in, line) || line != TrialCsvHeader()) {
    throw std::runtime_error(path + ": line 1: not a trials.csv header");
  }
  std::vector<TrialRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsv(line);
    const std::string where = path + ": line " + std::to_string(line_no) + ": ";
    if (f.size() != 21)
      throw std::runtime_error(where + "expected 21 fields, got " + std::to_string(f.size()));
    auto number = [&](const std::string& text, const char* name) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size()) {
        throw std::runtime_error(where + name + ": not a number, '" + text + "'");
      }
      return v;
    };
    auto integer = [&](const std::string& text, const char* name) {
      long long v = 0;
      const char* last = text.data() + text.size();
      const auto [end, err] = std::from_chars(text.data(), last, v);
      if (text.empty() || err != std::errc() || end != last || v < 0 || v > 2147483647LL) {
        throw std::runtime_error(where + name + ": not an integer in [0, 2^31), '" + text + "'");
      }
      return static_cast<double>(v);
    };
    TrialRow r;
    r.index = static_cast<int>(integer(f[0], "index"));
    {
      const char* last = f[1].data() + f[1].size();
      const auto [end, err] = std::from_chars(f[1].data(), last, r.seed);
      if (f[1].empty() || err != std::errc() || end != last) {
        throw std::runtime_error(where + "seed: not an unsigned 64-bit integer, '" + f[1] + "'");
      }
    }
    r.experiment = f[2];
    r.group = static_cast<int>(integer(f[3], "group"));
    r.group_value = number(f[4], "group_value");
    if (f[5] == "coordinated" || f[5] == "independent") {
      r.mode = f[5] == "coordinated" ? control::DockingMode::kCoordinated
                                     : control::DockingMode::kIndependent;
    } else {
      throw std::runtime_error(where + "mode: not coordinated or independent, '" + f[5] + "'");
    }
    r.profile = f[6];
    r.start_x_m = number(f[7], "start_x_m");
    r.start_y_m = number(f[8], "start_y_m");
    r.start_yaw_deg = number(f[9], "start_yaw_deg");
    r.success = integer(f[10], "success") != 0;
    if (!sim::RunFailureFromString(f[11], &r.failure)) {
      throw std::runtime_error(where + "failure: not a failure cause, '" + f[11] + "'");
    }
    r.time_s = number(f[12], "time_s");
    r.child_path_m = number(f[13], "child_path_m");
    r.mother_rotation_rad = number(f[14], "mother_rotation_rad");
    r.entered_directed = integer(f[15], "entered_directed") != 0;
    r.final_dxe_cm = number(f[16], "final_dxe_cm");
    r.final_dalpha_deg = number(f[17], "final_dalpha_deg");
    r.retries = static_cast<int>(integer(f[18], "retries"));
    r.c4_events = static_cast<int>(integer(f[19], "c4_events"));
    r.frames = static_cast<int>(integer(f[20], "frames"));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace mdock::experiments
