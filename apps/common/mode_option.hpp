// --mode, shared by every command that docks.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "mdock/control/child_task.hpp"

namespace mdock::app {

inline void AddModeOption(CLI::App* cmd, std::string& mode) {
  cmd->add_option("--mode", mode, "coordinated (the mother turns) or independent (she stays still)")
      ->check(CLI::IsMember({"coordinated", "independent"}));
}

inline control::DockingMode ParseMode(const std::string& mode) {
  return mode == "independent" ? control::DockingMode::kIndependent
                               : control::DockingMode::kCoordinated;
}

}  // namespace mdock::app
