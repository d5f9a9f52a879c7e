#include "mdock/experiments/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace mdock::experiments {

namespace {

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A JSON number, or null for NaN (no successful trial).
nlohmann::ordered_json NumberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

struct Tally {
  int trials = 0, successes = 0;
  double time_sum_s = 0.0, path_sum_m = 0.0;
  std::map<std::string, int> failures;
  void Add(const TrialRow& r) {
    ++trials;
    if (r.success) {
      ++successes;
      time_sum_s += r.time_s;
      path_sum_m += r.child_path_m;
    } else {
      ++failures[sim::ToString(r.failure)];
    }
  }
  double MeanTime() const { return successes ? time_sum_s / successes : NAN; }
  double MeanPath() const { return successes ? path_sum_m / successes : NAN; }
};

nlohmann::ordered_json FailuresJson(const std::map<std::string, int>& failures) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [cause, count] : failures) j[cause] = count;
  return j;
}

nlohmann::ordered_json Distribution(std::vector<double> v) {
  nlohmann::ordered_json j;
  j["n"] = v.size();
  if (v.empty()) return j;
  double sum = 0.0;
  for (double x : v) sum += x;
  const double count = static_cast<double>(v.size());
  const double mean = sum / count;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  std::vector<double> a;
  for (double x : v) a.push_back(std::fabs(x));
  std::sort(a.begin(), a.end());
  j["mean"] = mean;
  j["std"] = v.size() > 1 ? std::sqrt(ss / (count - 1.0)) : 0.0;
  j["max_abs"] = a.back();
  j["p95_abs"] = a[static_cast<std::size_t>(std::ceil(0.95 * count)) - 1];
  return j;
}

}  // namespace

void WilsonInterval(int successes, int trials, double* low, double* high) {
  if (trials <= 0) {
    *low = 0.0;
    *high = 1.0;
    return;
  }
  constexpr double z = 1.96;
  const double n = trials, p = successes / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  *low = std::max(0.0, centre - half);
  *high = std::min(1.0, centre + half);
}

nlohmann::ordered_json SummarizeExperiment(const std::string& experiment,
                                           const std::vector<TrialRow>& rows,
                                           const PrecisionBounds& bounds, std::uint64_t seed,
                                           const std::string& profile,
                                           const std::vector<int>& recorded_indices) {
  nlohmann::ordered_json j;
  Tally all;
  for (const TrialRow& r : rows) all.Add(r);
  j["experiment"] = experiment;
  j["seed"] = seed;
  j["profile"] = profile;
  j["trials"] = all.trials;
  j["successes"] = all.successes;
  j["success_rate"] = all.trials ? static_cast<double>(all.successes) / all.trials : 0.0;
  j["mean_time_s"] = NumberOrNull(all.MeanTime());
  j["failures"] = FailuresJson(all.failures);
  auto run_dir = [](int index) { return "runs/" + std::to_string(index); };

  if (experiment == "repeatability") {
    std::map<int, std::pair<double, Tally>> grades;
    for (const TrialRow& r : rows) {
      grades[r.group].first = r.group_value;
      grades[r.group].second.Add(r);
    }
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& [g, entry] : grades) {
      const Tally& t = entry.second;
      double lo = 0, hi = 1;
      WilsonInterval(t.successes, t.trials, &lo, &hi);
      list.push_back({{"distance_m", entry.first},
                      {"trials", t.trials},
                      {"successes", t.successes},
                      {"rate", t.trials ? static_cast<double>(t.successes) / t.trials : 0.0},
                      {"wilson_low", lo},
                      {"wilson_high", hi},
                      {"mean_time_s", NumberOrNull(t.MeanTime())},
                      {"failures", FailuresJson(t.failures)},
                      {"room_moved_out_m", RepeatabilityRoomMovedOutM(g)}});
    }
    j["grades"] = list;
  } else if (experiment == "comparison") {
    std::map<int, std::pair<Tally, Tally>> locations;  // coordinated, independent
    for (const TrialRow& r : rows) {
      (r.mode == control::DockingMode::kCoordinated ? locations[r.group].first
                                                    : locations[r.group].second)
          .Add(r);
    }
    const std::vector<double> bearings = ComparisonBearingsDeg();
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    int faster = 0;
    for (const auto& [loc, pair] : locations) {
      const double tc = pair.first.MeanTime(), ti = pair.second.MeanTime();
      if (std::isfinite(tc) && (!std::isfinite(ti) || tc < ti)) ++faster;
      list.push_back(
          {{"location", loc + 1},
           {"bearing_deg", loc < static_cast<int>(bearings.size()) ? bearings[loc] : NAN},
           {"trials", pair.first.trials},
           {"coordinated_successes", pair.first.successes},
           {"independent_successes", pair.second.successes},
           {"coordinated_mean_time_s", NumberOrNull(tc)},
           {"independent_mean_time_s", NumberOrNull(ti)},
           {"coordinated_mean_path_m", NumberOrNull(pair.first.MeanPath())},
           {"independent_mean_path_m", NumberOrNull(pair.second.MeanPath())}});
    }
    j["locations"] = list;
    j["coordinated_faster_locations"] = faster;
    nlohmann::ordered_json runs = nlohmann::ordered_json::object();
    for (int index : recorded_indices) {
      for (const TrialRow& r : rows) {
        if (r.index == index) runs[control::ToString(r.mode)] = run_dir(index);
      }
    }
    j["trajectory_runs"] = runs;
  } else if (experiment == "precision") {
    std::vector<double> dxe, dalpha;
    int inside_dxe = 0, inside_dalpha = 0, inside_both = 0, eq8 = 0;
    for (const TrialRow& r : rows) {
      if (!r.entered_directed) continue;
      dxe.push_back(r.final_dxe_cm);
      dalpha.push_back(r.final_dalpha_deg);
      const bool a = std::fabs(r.final_dxe_cm) < bounds.dxe_cm;
      const bool b = std::fabs(r.final_dalpha_deg) < bounds.dalpha_deg;
      inside_dxe += a;
      inside_dalpha += b;
      inside_both += a && b;
      // Eq. 8 with the measured offsets: be cos|dalpha| / 2 > |dxe| + bc / 2.
      const double half_be = bounds.eq8_lhs_cm / std::cos(bounds.dalpha_deg * M_PI / 180.0);
      const double half_bc = bounds.eq8_rhs_cm - bounds.dxe_cm;
      eq8 += half_be * std::cos(r.final_dalpha_deg * M_PI / 180.0) >
             std::fabs(r.final_dxe_cm) + half_bc;
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, dxe.size()));
    j["bounds"] = {{"dxe_cm", bounds.dxe_cm},
                   {"dalpha_deg", bounds.dalpha_deg},
                   {"eq8_lhs_cm", bounds.eq8_lhs_cm},
                   {"eq8_rhs_cm", bounds.eq8_rhs_cm}};
    j["dxe_cm"] = Distribution(dxe);
    j["dalpha_deg"] = Distribution(dalpha);
    j["fraction_inside_dxe"] = inside_dxe / n;
    j["fraction_inside_dalpha"] = inside_dalpha / n;
    j["fraction_inside_both"] = inside_both / n;
    j["fraction_eq8"] = eq8 / n;
  } else if (!recorded_indices.empty()) {
    j["run"] = run_dir(recorded_indices.front());
  }
  return j;
}

std::string FormatReport(const nlohmann::ordered_json& s, const std::string& command_line) {
  const std::string experiment = s["experiment"];
  std::string out = "# mdock experiment " + experiment + "\n\n";
  out += "```\n" + command_line + "\n```\n\n";
  out += "Profile `" + s["profile"].get<std::string>() + "`, seed " +
         std::to_string(s["seed"].get<std::uint64_t>()) +
         "; every trial's seed is derived from it " +
         "and the trial's index (trials.csv lists them). " +
         std::to_string(s["successes"].get<int>()) + " of " +
         std::to_string(s["trials"].get<int>()) + " trials docked";
  if (!s["mean_time_s"].is_null())
    out += ", in " + Fmt("%.1f", s["mean_time_s"].get<double>()) + " s on average";
  out += ".";
  if (!s["failures"].empty()) {
    out += " Failures:";
    for (const auto& [cause, count] : s["failures"].items())
      out += " " + cause + " " + std::to_string(count.get<int>());
    out += ".";
  }
  out += "\n\n";
  auto cell = [](const nlohmann::ordered_json& v, const char* format) {
    return v.is_null() ? std::string("-") : Fmt(format, v.get<double>());
  };
  if (experiment == "repeatability") {
    out += "One-time success rate per mother-child distance (Fig. 18), 95 % Wilson interval:\n\n";
    out += "| distance (m) | trials | docked | rate | 95 % interval | mean time (s) | failures |\n";
    out += "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& g : s["grades"]) {
      std::string failures;
      for (const auto& [cause, count] : g["failures"].items()) {
        failures += (failures.empty() ? "" : ", ") + cause + " " + std::to_string(count.get<int>());
      }
      out += "| " + Fmt("%.1f", g["distance_m"].get<double>()) + " | " +
             std::to_string(g["trials"].get<int>()) + " | " +
             std::to_string(g["successes"].get<int>()) + " | " +
             Fmt("%.1f %%", 100.0 * g["rate"].get<double>()) + " | " +
             Fmt("%.1f", 100.0 * g["wilson_low"].get<double>()) + "-" +
             Fmt("%.1f %%", 100.0 * g["wilson_high"].get<double>()) + " | " +
             cell(g["mean_time_s"], "%.1f") + " | " + (failures.empty() ? "-" : failures) + " |\n";
    }
    for (const auto& g : s["grades"]) {
      const double moved_m = g.value("room_moved_out_m", 0.0);
      if (moved_m <= 0.0) continue;
      out += "\nThe " + Fmt("%.1f", g["distance_m"].get<double>()) +
             " m grade (beyond the paper's) runs in the room moved out by " + Fmt("%g", moved_m) +
             " m: its walls that much farther on every side, each clutter box as far away "
             "from the mother. Replay one of its trials with `mdock simulate --room-moved-out " +
             Fmt("%g", moved_m) + " --child=X,Y,YAW --seed SEED`.\n";
    }
    out += "\nThe paper's lowest grade: 26/30 = 86.7 %.\n\n![repeatability](repeatability.png)\n";
  } else if (experiment == "comparison") {
    out +=
        "Coordinated against independent docking from 10 departure locations (Fig. 17); "
        "locations 5 and 6 lie nearest the entry axis. Times and paths are means over the "
        "docked trials.\n\n";
    out +=
        "| location | bearing (deg) | coordinated docked | independent docked | coordinated time "
        "(s) | independent time (s) | coordinated path (m) | independent path (m) |\n";
    out += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& l : s["locations"]) {
      out += "| " + std::to_string(l["location"].get<int>()) + " | " +
             cell(l["bearing_deg"], "%.0f") + " | " +
             std::to_string(l["coordinated_successes"].get<int>()) + "/" +
             std::to_string(l["trials"].get<int>()) + " | " +
             std::to_string(l["independent_successes"].get<int>()) + "/" +
             std::to_string(l["trials"].get<int>()) + " | " +
             cell(l["coordinated_mean_time_s"], "%.1f") + " | " +
             cell(l["independent_mean_time_s"], "%.1f") + " | " +
             cell(l["coordinated_mean_path_m"], "%.2f") + " | " +
             cell(l["independent_mean_path_m"], "%.2f") + " |\n";
    }
    out += "\nCoordinated is faster at " +
           std::to_string(s["coordinated_faster_locations"].get<int>()) + " of " +
           std::to_string(s["locations"].size()) + " locations.\n\n" +
           "![times](comparison_times.png)\n\n![trajectories](comparison_trajectories.png)\n";
  } else if (experiment == "precision") {
    const auto& b = s["bounds"];
    out +=
        "The offsets when the child enters the directed state, against section 3.4's bounds "
        "for this world (|dxe| < " +
        Fmt("%.3f cm", b["dxe_cm"].get<double>()) + ", eq. 12; |dalpha| < " +
        Fmt("%.3f deg", b["dalpha_deg"].get<double>()) + ", eq. 16):\n\n";
    out +=
        "| | n | mean | std | max abs | p95 abs | inside the bound |\n| --- | --- | --- | --- | "
        "--- | --- | --- |\n";
    for (const char* key : {"dxe_cm", "dalpha_deg"}) {
      const auto& d = s[key];
      const double inside =
          s[std::string(key) == "dxe_cm" ? "fraction_inside_dxe" : "fraction_inside_dalpha"];
      out += std::string("| ") + key + " | " + std::to_string(d["n"].get<int>()) + " | " +
             cell(d.value("mean", nlohmann::ordered_json()), "%.3f") + " | " +
             cell(d.value("std", nlohmann::ordered_json()), "%.3f") + " | " +
             cell(d.value("max_abs", nlohmann::ordered_json()), "%.3f") + " | " +
             cell(d.value("p95_abs", nlohmann::ordered_json()), "%.3f") + " | " +
             Fmt("%.1f %%", 100.0 * inside) + " |\n";
    }
    out += "\nBoth inside: " + Fmt("%.1f %%", 100.0 * s["fraction_inside_both"].get<double>()) +
           "; eq. 8 holds with the measured offsets in " +
           Fmt("%.1f %%", 100.0 * s["fraction_eq8"].get<double>()) +
           " of the entries.\n\n![precision](precision.png)\n";
  } else {
    out += "The run's records are in `" + s.value("run", std::string("-")) + "/`.\n\n" +
           "![trajectory](trajectory.png)\n\n![features](features.png)\n\n![states](states.png)\n";
  }
  return out;
}

}  // namespace mdock::experiments
