#include "mdock/experiments/team_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "mdock/experiments/experiment_outputs.hpp"
#include "mdock/experiments/experiment_report.hpp"
#include "mdock/util/fixed_format.hpp"
#include "mdock/util/random.hpp"

namespace mdock::experiments {

std::uint64_t TeamTrialSeed(std::uint64_t seed, int n, int index) {
  return util::MixSeed(seed, 0x7E00000ull + static_cast<std::uint64_t>(n) * 100000u +
                                 static_cast<std::uint64_t>(index));
}

namespace {

struct Mission {
  int n, index;
  std::uint64_t seed;
};

TeamTrialRow RunOne(const sim::WorldConfig& world, const control::Calibration& calibration,
                    const TeamExperimentOptions& o, const Mission& m, bool sequential) {
  sim::TeamOptions team;
  team.children = sim::RandomTeamStarts(world, m.n, m.seed, o.min_clearance_m, o.max_clearance_m);
  team.mission.retrieve_mask = (1u << m.n) - 1u;
  team.mission.policy = o.policy;
  team.sequential = sequential;
  team.seed = m.seed;
  team.profile = o.profile;
  const sim::TeamSummary s = sim::RunTeam(world, calibration, team);
  TeamTrialRow r;
  r.index = m.index;
  r.children = m.n;
  r.sequential = sequential;
  r.seed = m.seed;
  r.success = s.success;
  r.failure = sim::ToString(s.failure);
  r.time_s = s.time_s;
  r.collisions = s.collisions;
  r.mother_rotation_rad = s.mother_rotation_rad;
  r.wall_time_s = s.wall_time_s;
  double wait_s = 0.0;
  for (const sim::TeamChildSummary& c : s.children) {
    r.stowed += c.job == control::ChildJob::kStowed ? 1 : 0;
    wait_s += c.wait_s;
  }
  r.mean_wait_s = s.children.empty() ? 0.0 : wait_s / static_cast<double>(s.children.size());
  return r;
}

}  // namespace

std::vector<TeamTrialRow> RunTeamExperiment(const sim::WorldConfig& world,
                                            const control::Calibration& calibration,
                                            const TeamExperimentOptions& o,
                                            const std::function<void(int, int)>& on_done) {
  std::vector<Mission> missions;
  int number = 0;
  for (int n : o.sizes) {
    for (int i = 0; i < o.trials; ++i, ++number) {
      if (number % std::max(1, o.shard_count) == o.shard_index)
        missions.push_back({n, i, TeamTrialSeed(o.seed, n, i)});
    }
  }
  std::vector<TeamTrialRow> rows(missions.size() * 2);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress;
  auto worker = [&] {
    for (std::size_t k = next++; k < missions.size(); k = next++) {
      rows[2 * k] = RunOne(world, calibration, o, missions[k], false);
      rows[2 * k + 1] = RunOne(world, calibration, o, missions[k], true);
      const int d = ++done;
      if (on_done) {
        std::lock_guard<std::mutex> lock(progress);
        on_done(d, static_cast<int>(missions.size()));
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  return rows;
}

std::string FormatTeamTrialCsv(const std::vector<TeamTrialRow>& rows) {
  using util::FixedDecimals;
  std::string out =
      "children,index,sequential,seed,success,failure,time_s,stowed,collisions,mean_wait_s,"
      "mother_rotation_rad\n";
  for (const TeamTrialRow& r : rows) {
    out += std::to_string(r.children) + ',' + std::to_string(r.index) + ',' +
           (r.sequential ? "1" : "0") + ',' + std::to_string(r.seed) + ',' +
           (r.success ? "1" : "0") + ',' + r.failure + ',' + FixedDecimals(r.time_s, 4) + ',' +
           std::to_string(r.stowed) + ',' + std::to_string(r.collisions) + ',' +
           FixedDecimals(r.mean_wait_s, 4) + ',' + FixedDecimals(r.mother_rotation_rad, 4) + '\n';
  }
  return out;
}

std::vector<TeamTrialRow> ParseTeamTrialCsv(const std::string& text,
                                            const std::string& source_name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line + '\n' != FormatTeamTrialCsv({})) {
    throw std::runtime_error(source_name + ": line 1: not a team trials.csv header");
  }
  std::vector<TeamTrialRow> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::string where = source_name + ": line " + std::to_string(line_no) + ": ";
    std::vector<std::string> f;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      f.push_back(line.substr(start, comma - start));
    f.push_back(line.substr(start));
    if (f.size() != 11)
      throw std::runtime_error(where + "expected 11 fields, got " + std::to_string(f.size()));
    auto integer = [&](const std::string& t, const char* name, long long lo, long long hi) {
      long long v = 0;
      const auto [end, err] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || err != std::errc() || end != t.data() + t.size() || v < lo || v > hi)
        throw std::runtime_error(where + name + ": not an integer in [" + std::to_string(lo) +
                                 ", " + std::to_string(hi) + "], '" + t + "'");
      return v;
    };
    auto number = [&](const std::string& t, const char* name) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
        throw std::runtime_error(where + name + ": not a finite number, '" + t + "'");
      return v;
    };
    TeamTrialRow r;
    r.children = static_cast<int>(integer(f[0], "children", 1, control::kMaxTeamChildren));
    r.index = static_cast<int>(integer(f[1], "index", 0, 2147483647LL));
    r.sequential = integer(f[2], "sequential", 0, 1) == 1;
    {
      const auto [end, err] = std::from_chars(f[3].data(), f[3].data() + f[3].size(), r.seed);
      if (f[3].empty() || err != std::errc() || end != f[3].data() + f[3].size())
        throw std::runtime_error(where + "seed: not an unsigned 64-bit integer, '" + f[3] + "'");
    }
    r.success = integer(f[4], "success", 0, 1) == 1;
    r.failure = f[5];
    r.time_s = number(f[6], "time_s");
    r.stowed = static_cast<int>(integer(f[7], "stowed", 0, control::kMaxTeamChildren));
    r.collisions = static_cast<int>(integer(f[8], "collisions", 0, 2147483647LL));
    r.mean_wait_s = number(f[9], "mean_wait_s");
    r.mother_rotation_rad = number(f[10], "mother_rotation_rad");
    rows.push_back(r);
  }
  return rows;
}

namespace {

TeamExperimentOptions OptionsOfSummary(const nlohmann::json& s, const std::string& path) {
  TeamExperimentOptions o;
  try {
    o.seed = s.at("seed").get<std::uint64_t>();
    o.profile = s.at("profile").get<std::string>();
    if (!control::GrantPolicyFromString(s.at("policy").get<std::string>(), &o.policy))
      throw std::runtime_error(path + ": policy: not fifo, nearest or priority");
    o.trials = s.at("trials_per_size").get<int>();
    o.min_clearance_m = s.at("start_clearance_m").at(0).get<double>();
    o.max_clearance_m = s.at("start_clearance_m").at(1).get<double>();
    o.sizes.clear();
    for (const auto& z : s.at("sizes")) o.sizes.push_back(z.at("children").get<int>());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a team experiment's summary (" + e.what() + ")");
  }
  return o;
}

}  // namespace

TeamShards ReadTeamShards(const std::vector<std::string>& dirs) {
  TeamShards set;
  std::set<std::tuple<int, int, bool>> seen;
  nlohmann::json first;
  for (const std::string& dir : dirs) {
    const std::filesystem::path d(dir);
    const std::string path = (d / "summary.json").string();
    const nlohmann::json s = ReadShardSummary(dir);
    if (s.value("experiment", "") != "team")
      throw std::runtime_error(path + ": not a team experiment's shard");
    const TeamExperimentOptions o = OptionsOfSummary(s, path);
    if (first.is_null()) {
      first = s;
      set.options = o;
    } else if (o.seed != set.options.seed || o.profile != set.options.profile ||
               o.policy != set.options.policy || o.trials != set.options.trials ||
               o.sizes != set.options.sizes || o.min_clearance_m != set.options.min_clearance_m ||
               o.max_clearance_m != set.options.max_clearance_m) {
      throw std::runtime_error(path + ": another seed, profile, policy, trials or sizes than " +
                               dirs.front() + "'s");
    }
    const std::string csv_path = (d / "trials.csv").string();
    std::ifstream in(csv_path, std::ios::binary);
    if (!in) throw std::runtime_error(csv_path + ": cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    double shard_sim_s = 0.0;
    for (const TeamTrialRow& r : ParseTeamTrialCsv(text.str(), csv_path)) {
      if (!seen.insert({r.children, r.index, r.sequential}).second) {
        throw std::runtime_error(csv_path + ": mission " + std::to_string(r.index) + " of " +
                                 std::to_string(r.children) + " children is also in another shard");
      }
      shard_sim_s += r.time_s;
      set.rows.push_back(r);
    }
    const double rt = s.value("realtime_factor", 0.0);
    set.simulated_s += shard_sim_s;
    if (rt > 0) set.wall_s += shard_sim_s / rt;
  }
  for (int n : set.options.sizes) {
    for (int i = 0; i < set.options.trials; ++i) {
      for (bool seq : {false, true}) {
        if (!seen.count({n, i, seq})) {
          throw std::runtime_error("mission " + std::to_string(i) + " of " + std::to_string(n) +
                                   " children (" + (seq ? "baseline" : "team") +
                                   ") is in no shard: a shard is missing");
        }
      }
    }
  }
  std::sort(set.rows.begin(), set.rows.end(), [](const TeamTrialRow& x, const TeamTrialRow& y) {
    return std::tie(x.children, x.index, x.sequential) <
           std::tie(y.children, y.index, y.sequential);
  });
  return set;
}

namespace {

nlohmann::ordered_json Side(const std::vector<const TeamTrialRow*>& rows, int n) {
  nlohmann::ordered_json j;
  int done = 0, stowed = 0, collisions = 0;
  double time_s = 0.0, wait_s = 0.0;
  std::map<std::string, int> failures;
  for (const TeamTrialRow* r : rows) {
    stowed += r->stowed;
    collisions += r->collisions;
    wait_s += r->mean_wait_s;
    if (r->success) {
      ++done;
      time_s += r->time_s;
    } else {
      ++failures[r->failure];
    }
  }
  const int children = static_cast<int>(rows.size()) * n;
  double low = 0.0, high = 1.0;
  WilsonInterval(stowed, children, &low, &high);
  j["missions_done"] = done;
  j["children"] = children;
  j["children_stowed"] = stowed;
  j["child_rate"] = children > 0 ? static_cast<double>(stowed) / children : 0.0;
  j["wilson_low"] = low;
  j["wilson_high"] = high;
  j["collisions"] = collisions;
  j["mean_time_s"] = done > 0 ? time_s / done : 0.0;
  j["mean_wait_s"] = rows.empty() ? 0.0 : wait_s / static_cast<double>(rows.size());
  j["failures"] = failures;
  return j;
}

}  // namespace

nlohmann::ordered_json SummarizeTeamExperiment(const std::vector<TeamTrialRow>& rows,
                                               const TeamExperimentOptions& o,
                                               double realtime_factor) {
  nlohmann::ordered_json j;
  j["experiment"] = "team";
  j["seed"] = o.seed;
  j["profile"] = o.profile;
  j["policy"] = control::ToString(o.policy);
  j["trials_per_size"] = o.trials;
  j["start_clearance_m"] = {o.min_clearance_m, o.max_clearance_m};
  nlohmann::ordered_json sizes = nlohmann::ordered_json::array();
  double sim_s = 0.0, wall_s = 0.0;
  for (int n : o.sizes) {
    std::vector<const TeamTrialRow*> team, baseline;
    for (const TeamTrialRow& r : rows) {
      if (r.children != n) continue;
      (r.sequential ? baseline : team).push_back(&r);
      sim_s += r.time_s;
      wall_s += r.wall_time_s;
    }
    nlohmann::ordered_json s;
    s["children"] = n;
    s["missions"] = team.size();
    s["team"] = Side(team, n);
    s["baseline"] = Side(baseline, n);
    int both = 0;
    double team_s = 0.0, base_s = 0.0;
    for (std::size_t k = 0; k < team.size() && k < baseline.size(); ++k) {
      if (team[k]->success && baseline[k]->success) {
        ++both;
        team_s += team[k]->time_s;
        base_s += baseline[k]->time_s;
      }
    }
    s["both_done"] = both;
    s["team_mean_time_s"] = both > 0 ? team_s / both : 0.0;
    s["baseline_mean_time_s"] = both > 0 ? base_s / both : 0.0;
    s["time_ratio"] = base_s > 0 ? team_s / base_s : 0.0;
    sizes.push_back(s);
  }
  j["sizes"] = sizes;
  // Not part of the result (it depends on the machine): simulated over wall seconds, per core.
  j["realtime_factor"] =
      realtime_factor >= 0.0 ? realtime_factor : (wall_s > 0 ? sim_s / wall_s : 0.0);
  return j;
}

std::string FormatTeamReport(const nlohmann::ordered_json& s, const std::string& command) {
  using util::FixedDecimals;
  std::string out = "# Team experiment\n\n`" + command + "`\n\n";
  out += "Missions of N children from random starts (seed " +
         std::to_string(s["seed"].get<std::uint64_t>()) + ", " + s["profile"].get<std::string>() +
         " profile, " + s["policy"].get<std::string>() +
         " policy), each also run as the one-after-another baseline from the same starts.\n\n";
  out +=
      "| N | missions | team: stowed (rate, 95 % Wilson) | collisions | team done | baseline "
      "done | team mean s | baseline mean s | ratio (both done) | team wait s |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& z : s["sizes"]) {
    const auto& t = z["team"];
    const auto& b = z["baseline"];
    out += "| " + std::to_string(z["children"].get<int>()) + " | " +
           std::to_string(z["missions"].get<int>()) + " | " +
           std::to_string(t["children_stowed"].get<int>()) + "/" +
           std::to_string(t["children"].get<int>()) + " (" +
           FixedDecimals(100.0 * t["child_rate"].get<double>(), 1) + " %, " +
           FixedDecimals(100.0 * t["wilson_low"].get<double>(), 1) + "-" +
           FixedDecimals(100.0 * t["wilson_high"].get<double>(), 1) + " %) | " +
           std::to_string(t["collisions"].get<int>()) + " | " +
           std::to_string(t["missions_done"].get<int>()) + " | " +
           std::to_string(b["missions_done"].get<int>()) + " | " +
           FixedDecimals(z["team_mean_time_s"].get<double>(), 1) + " | " +
           FixedDecimals(z["baseline_mean_time_s"].get<double>(), 1) + " | " +
           FixedDecimals(z["time_ratio"].get<double>(), 3) + " | " +
           FixedDecimals(t["mean_wait_s"].get<double>(), 1) + " |\n";
  }
  out += "\nFailures (team): ";
  for (const auto& z : s["sizes"]) {
    out +=
        "N=" + std::to_string(z["children"].get<int>()) + " " + z["team"]["failures"].dump() + "  ";
  }
  out += "\nFailures (baseline): ";
  for (const auto& z : s["sizes"]) {
    out += "N=" + std::to_string(z["children"].get<int>()) + " " +
           z["baseline"]["failures"].dump() + "  ";
  }
  out +=
      "\n\nThe ratio is the team's total mission time over the baseline's, on the missions "
      "both completed.\n\n![children stowed and mission times](team_experiment.png)\n";
  return out;
}

}  // namespace mdock::experiments
