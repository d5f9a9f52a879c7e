#include "mdock/sim/plot_script.hpp"

#include <cstdlib>

#ifndef MDOCK_SOURCE_DIR
#define MDOCK_SOURCE_DIR "."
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
