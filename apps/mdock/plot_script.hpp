// Runs one of the repo's plot scripts (tools/*.py) with Debian's /usr/bin/python3, which has
// matplotlib; the environment variable named may point to another copy of the script.
#pragma once

#include <cstdlib>
#include <string>

#ifndef MDOCK_SOURCE_DIR
#define MDOCK_SOURCE_DIR "."
#endif

namespace mdock::app {

inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The script's path: $env_override, else tools/<name> beside the sources.
inline std::string PlotScriptPath(const char* name, const char* env_override) {
  if (const char* env = std::getenv(env_override)) return env;
  return std::string(MDOCK_SOURCE_DIR) + "/tools/" + name;
}

// True when the script ran and succeeded; its output goes to stderr.
inline bool RunPlotScript(const std::string& script, const std::string& dir) {
  const std::string command = "/usr/bin/python3 " + ShellQuote(script) + " " + ShellQuote(dir) + " >&2";
  return std::system(command.c_str()) == 0;
}

}  // namespace mdock::app
