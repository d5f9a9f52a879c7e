// Runs the mdock binary and captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mdock::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The guard against a run that hangs: 120 s, times MDOCK_TEST_TIME_SCALE when that is a whole
// number above 1 (tools/sanitize.sh: a simulation runs about 20 times slower under ASan and
// UBSan). No test asserts how long a run takes; a run the guard stops exits 124.
inline int RunGuardSeconds() {
  const char* scale = std::getenv("MDOCK_TEST_TIME_SCALE");
  const int factor = scale ? std::atoi(scale) : 1;
  return 120 * (factor > 1 && factor <= 100 ? factor : 1);
}

// args is appended to the binary's path as shell words (quote them yourself); env, when
// given, as NAME=VALUE words before it.
inline CliResult RunMdockWithEnv(const std::string& env, const std::string& args) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("mdock_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string cmd = std::string("env ") + env + " timeout " +
                          std::to_string(RunGuardSeconds()) + " " + MDOCK_EXE + " " + args + " >" +
                          out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = ReadAll(out);
  r.err = ReadAll(err);
  return r;
}

inline CliResult RunMdock(const std::string& args) { return RunMdockWithEnv("", args); }

inline int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace mdock::testing
