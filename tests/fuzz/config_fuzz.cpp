// Fuzz target: the configuration loaders on any text. The first byte chooses the loader: a
// system file, a world file (the simulator's WorldConfig), a team file or a calibration
// file. Any text must either load or throw config::ConfigError (one line naming the
// source); anything else escaping (a yaml-cpp exception, std::bad_alloc, a crash) is a
// finding. What loads must write back and load again to the same thing.
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "mdock/config/calibration_file.hpp"
#include "mdock/config/config_error.hpp"
#include "mdock/config/system_config.hpp"
#include "mdock/config/team_config.hpp"
#include "mdock/sim/world_config.hpp"

namespace {

using mdock::fuzz::Check;

void WorldFile(const std::string& text) {
  const mdock::sim::WorldConfig world = mdock::sim::ParseWorldConfig(text, "fuzz.yaml", ".");
  const std::string dumped = mdock::sim::DumpWorldConfig(world);
  const mdock::sim::WorldConfig again = mdock::sim::ParseWorldConfig(dumped, "dumped.yaml", ".");
  Check(mdock::sim::DumpWorldConfig(again) == dumped, "a dumped world file loads differently");
}

void CalibrationFile(const std::string& text) {
  const mdock::config::CalibrationFile file =
      mdock::config::ParseCalibrationFile(text, "fuzz.yaml");
  const std::string written = mdock::config::FormatCalibrationFile(file, "# fuzz");
  const mdock::config::CalibrationFile again =
      mdock::config::ParseCalibrationFile(written, "written.yaml");
  Check(mdock::config::FormatCalibrationFile(again, "# fuzz") == written,
        "a written calibration file loads differently");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mdock::fuzz::FuzzInput in(data, size);
  const std::uint8_t loader = in.Byte() % 4;
  const std::string text = in.RestAsString();
  try {
    switch (loader) {
      case 0: mdock::config::ParseSystemConfig(text, "fuzz.yaml"); break;
      case 1: WorldFile(text); break;
      case 2: mdock::config::ParseTeamConfig(text, "fuzz.yaml", "."); break;
      default: CalibrationFile(text); break;
    }
  } catch (const mdock::config::ConfigError& e) {
    mdock::fuzz::CheckOneLine(e.what(), "a config error of two lines");
  }
  return 0;
}
