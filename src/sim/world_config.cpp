#include "mdock/sim/world_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mdock/config/yaml_archive.hpp"

namespace mdock::sim {

namespace {

// The room's default clutter: furniture-like boxes along the walls (beyond 3.3 m from the
// mother, clear of every start up to 2.6 m from her), some of them red or green, so the
// detector sees the benchmark's colours where the benchmark is not.
std::vector<ClutterBox> DefaultClutter() {
  struct Item {
    double x, y, yaw_deg, l, w, h;
    Rgb c;
  };
  const Item items[] = {
      {-3.6, 1.5, 10, 0.5, 0.4, 0.45, {185, 35, 35}},     // red box
      {-3.5, -1.8, -20, 0.4, 0.4, 0.6, {40, 150, 60}},    // green box
      {-2.2, 3.65, 0, 0.9, 0.4, 0.7, {120, 85, 55}},      // brown cabinet
      {1.0, 3.6, 30, 0.35, 0.35, 0.35, {200, 40, 40}},    // red crate
      {3.3, 3.3, 0, 0.6, 0.6, 0.8, {60, 60, 160}},        // blue shelf
      {3.6, -0.5, 0, 0.4, 0.8, 0.5, {45, 160, 70}},       // green bin
      {1.6, -3.65, -15, 0.7, 0.4, 0.4, {170, 160, 150}},  // grey box
      {-1.2, -3.6, 5, 0.5, 0.5, 0.3, {190, 60, 40}},      // orange-red box
      {-3.5, -3.5, 0, 0.5, 0.5, 1.0, {50, 140, 50}},      // green plant stand
  };
  std::vector<ClutterBox> out;
  for (const Item& it : items)
    out.push_back({it.x, it.y, it.yaw_deg, it.l, it.w, it.h, 0.0, {it.c.r, it.c.g, it.c.b}});
  return out;
}

}  // namespace

WorldConfig WorldConfig::Defaults() {
  WorldConfig c;
  const config::TeamConfig team = config::TeamConfig::Defaults();
  c.system = team.system;
  static_cast<config::TeamSpec&>(c.world) = team.world;
  c.simulation = team.simulation;
  c.child = team.child;
  c.mother = team.mother;
  c.margins = team.margins;
  c.input_timeout_s = team.input_timeout_s;
  c.world.room.clutter = DefaultClutter();
  c.profiles["realistic"] = RealisticProfile();
  c.profiles["harsh"] = HarshProfile();
  c.profiles["ideal"] = IdealProfile();
  return c;
}

const NoiseProfile& WorldConfig::Profile(const std::string& name) const {
  const auto it = profiles.find(name);
  if (it == profiles.end()) throw std::invalid_argument("unknown profile '" + name + "'");
  return it->second;
}

std::string WorldConfig::ProfileNames() const {
  std::string names;
  for (const auto& [name, profile] : profiles) names += (names.empty() ? "" : ", ") + name;
  return names;
}

std::vector<std::string> WorldConfig::Validate() const {
  std::vector<std::string> p = util::ValidateFields(*this);
  for (const char* name : {"realistic", "harsh", "ideal"}) {
    if (!profiles.count(name)) p.push_back(std::string("profiles.") + name + ": missing");
  }
  for (std::string& q : config::CheckTeamConsistency(system, world)) p.push_back(std::move(q));
  // Across fields, once each is in its range.
  const bool control_ok = std::none_of(
      p.begin(), p.end(), [](const std::string& q) { return q.rfind("control.", 0) == 0; });
  if (control_ok) {
    for (std::string& q : robot::MarginProblems(margins, child, "control.margins.")) {
      p.push_back(std::move(q));
    }
  }
  return p;
}

robot::RobotConfig WorldConfig::robot() const {
  return config::MakeRobotConfig(system, world, simulation, child, mother, margins,
                                 input_timeout_s);
}

std::string WorldConfig::CalibrationPath() const {
  return config::ResolvePath(source_dir, simulation.calibration_file);
}

WorldConfig ParseWorldConfig(const std::string& yaml_text, const std::string& source_name,
                             const std::string& source_dir) {
  return config::ParseWorldFile<WorldConfig>(yaml_text, source_name, source_dir);
}

WorldConfig ParseWorldDocument(const YAML::Node& root, const std::string& source_name,
                               const std::string& source_dir) {
  return config::ParseWorldDocument<WorldConfig>(root, source_name, source_dir);
}

WorldConfig LoadWorldConfig(const std::string& path) {
  return ParseWorldConfig(config::ReadTextFile(path), path, config::DirectoryOf(path));
}

std::string DumpWorldConfig(const WorldConfig& config) {
  WorldConfig effective = config;
  // Where the file said, wherever the dump is put.
  const std::string calibration = config.CalibrationPath();
  if (!config.source_dir.empty() && !calibration.empty()) {
    effective.simulation.calibration_file =
        std::filesystem::absolute(calibration).lexically_normal().string();
  }
  return config::WriteYaml(effective);
}

}  // namespace mdock::sim
