// The --config option every subcommand shares.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "mdock/config/system_config.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

// The built-in defaults are Table 1 (config/paper.yaml holds the same values). A world
// file is validated whole, as `simulate` validates it (a misspelt key in its world-only
// sections is an error here too), and its system sections are what is used.
inline std::optional<config::SystemConfig> LoadConfigOrReport(const std::string& path,
                                                              const char* command) {
  if (path.empty()) return config::SystemConfig{};
  try {
    if (config::IsWorldFile(path)) return sim::LoadWorldConfig(path).system;
    return config::LoadSystemConfig(path);
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace mdock::app
