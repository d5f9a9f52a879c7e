// The --config option every subcommand shares.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "mdock/config/system_config.hpp"
#include "mdock/config/team_config.hpp"
#include "mdock/config/yaml_archive.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

struct LoadedConfig {
  config::SystemConfig system;
  std::string world_calibration;  // a world file's simulation.calibration_file, resolved
};

// The built-in defaults are Table 1 (config/paper.yaml holds the same values). A world
// file is validated whole, as `simulate` validates it (a misspelt key in its world-only
// sections is an error here too), and its system sections are what is used. The file is
// read and parsed once, however it turns out.
inline std::optional<LoadedConfig> LoadConfigOrReport(const std::string& path,
                                                      const char* command) {
  if (path.empty()) return LoadedConfig{};
  try {
    const YAML::Node root = config::LoadYamlDocument(config::ReadTextFile(path), path);
    if (config::IsWorldDocument(root)) {
      const sim::WorldConfig world = sim::ParseWorldDocument(root, path, config::DirectoryOf(path));
      return LoadedConfig{world.system, world.CalibrationPath()};
    }
    return LoadedConfig{config::ParseSystemDocument(root, path), ""};
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace mdock::app
