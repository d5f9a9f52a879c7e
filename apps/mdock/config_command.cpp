// mdock config dump: the effective configuration (a world file's, defaults included) as
// YAML that loads back to the same values.
#include <cstdio>

#include "commands.hpp"
#include "mdock/sim/world_config.hpp"
#include "world_option.hpp"

namespace mdock::app {

void AddConfigCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("config", "Show the configuration");
  cmd->require_subcommand(1);
  auto* dump = cmd->add_subcommand("dump",
                                   "Print the effective configuration, defaults included, as a "
                                   "world file that loads back to the same values");
  auto path = std::make_shared<std::string>();
  dump->add_option("--config", *path,
                   "World file (default: the built-in config/world.yaml values)");
  dump->callback([path, &exit_code] {
    const auto world = LoadWorldOrReport(*path, "config dump");
    if (!world) {
      exit_code = 2;
      return;
    }
    std::printf("# mdock config dump%s%s: every key, defaults included (units in the key names)\n",
                path->empty() ? "" : " --config ", path->c_str());
    std::printf("%s", sim::DumpWorldConfig(*world).c_str());
    exit_code = 0;
  });
}

}  // namespace mdock::app
