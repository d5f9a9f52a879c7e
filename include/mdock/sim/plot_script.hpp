// Runs one of the repo's plot scripts (tools/*.py) with Debian's /usr/bin/python3, which has
// matplotlib; the environment variable named may point to another copy of the script.
#pragma once

#include <string>

namespace mdock::sim {

// The script's path: $env_override, else tools/<name> beside the sources.
std::string PlotScriptPath(const char* name, const char* env_override);

// True when the script ran on dir and succeeded; its output goes to stderr.
bool RunPlotScript(const std::string& script, const std::string& dir);

}  // namespace mdock::sim
