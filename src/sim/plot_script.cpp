#include "mdock/sim/plot_script.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef MDOCK_SOURCE_DIR
#define MDOCK_SOURCE_DIR "."
#endif
#ifndef MDOCK_INSTALLED_TOOLS
#define MDOCK_INSTALLED_TOOLS "share/mdock/tools"
#endif

namespace mdock::sim {

namespace {

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string PlotScriptPath(const char* name, const char* env_override) {
  if (const char* env = std::getenv(env_override)) return env;
  // An installed mdock (PREFIX/bin/mdock) has its scripts in PREFIX/share/mdock/tools; a
  // built one, in the sources it was built from.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / MDOCK_INSTALLED_TOOLS / name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return std::string(MDOCK_SOURCE_DIR) + "/tools/" + name;
}

bool RunPlotScript(const std::string& script, const std::string& dir) {
  const std::string command =
      "/usr/bin/python3 " + ShellQuote(script) + " " + ShellQuote(dir) + " >&2";
  return std::system(command.c_str()) == 0;
}

OutputsWritten PlotOutputs(const std::string& script, const std::string& dir,
                           const char* what_is_there) {
  OutputsWritten w;
  if (!RunPlotScript(script, dir)) {
    w.warning = "plotting failed (" + script + "); the " + what_is_there + " are in " + dir;
  }
  return w;
}

}  // namespace mdock::sim
