// Private: the pieces of the system-config loader that the simulator's world loader
// (src/sim/world_config.cpp) reuses, so a world file is read with one FieldReader and all
// its problems are reported in one message.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "mdock/config/system_config.hpp"
#include "yaml_fields.hpp"

namespace mdock::config {

// Top-level sections that belong to a world file; the system loader accepts them unread.
inline constexpr const char* kWorldSections[] = {"world", "simulation", "profiles", "control",
                                                  "calibration"};

// Parses YAML text whose top level is a mapping (or empty); throws ConfigError.
YAML::Node LoadYamlDocument(const std::string& yaml_text, const std::string& source_name);

// The whole file; throws ConfigError naming it when it cannot be opened.
std::string ReadTextFile(const std::string& path);

// Reads the camera, geometry, docking and detector sections into c.
void ReadSystemSections(FieldReader& r, const YAML::Node& root, SystemConfig& c);

}  // namespace mdock::config
