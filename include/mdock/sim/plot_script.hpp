// Runs one of the repo's plot scripts (tools/*.py) with Debian's /usr/bin/python3, which has
// matplotlib; the environment variable named may point to another copy of the script.
#pragma once

#include <string>

namespace mdock::sim {

// The script's path: $env_override, else PREFIX/share/mdock/tools/<name> when this binary
// runs installed in PREFIX/bin, else tools/<name> in the sources it was built from.
std::string PlotScriptPath(const char* name, const char* env_override);

// True when the script ran on dir and succeeded; its output goes to stderr.
bool RunPlotScript(const std::string& script, const std::string& dir);

// What writing a command's outputs came to. An error (a file could not be written) fails
// the command; a plot that failed is only a warning: the files are there, and the run's
// own result (docked or not) stands.
struct OutputsWritten {
  std::string error;
  std::string warning;
};

// The script run on dir, its failure as the warning.
OutputsWritten PlotOutputs(const std::string& script, const std::string& dir,
                           const char* what_is_there);

}  // namespace mdock::sim
