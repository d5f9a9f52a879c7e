// The --config option every subcommand shares.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "mdock/config/system_config.hpp"

namespace mdock::app {

// The built-in defaults are Table 1 (config/paper.yaml holds the same values).
inline std::optional<config::SystemConfig> LoadConfigOrReport(const std::string& path,
                                                              const char* command) {
  if (path.empty()) return config::SystemConfig{};
  try {
    return config::LoadSystemConfig(path);
  } catch (const config::ConfigError& e) {
    std::cerr << "mdock " << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace mdock::app
