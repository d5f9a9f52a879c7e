// Starts the mdock binary as a background process (its own ROS_DOMAIN_ID, stdout and
// stderr to files), signals it, and reaps it with a deadline; killed if still running at
// the end, so a failing test never leaves processes behind.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

extern char** environ;

namespace mdock::testing {

class MdockProcess {
 public:
  // args: the subcommand and its options, one per element.
  MdockProcess(const std::vector<std::string>& args, int domain_id, const std::string& log_stem)
      : MdockProcess(MDOCK_EXE, args, domain_id, log_stem) {}
  // Another program (mdock-child of the robot-only build).
  MdockProcess(const std::string& exe, const std::vector<std::string>& args, int domain_id,
               const std::string& log_stem) {
    out_path_ = log_stem + ".out";
    err_path_ = log_stem + ".err";
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
      const std::string entry(*e);
      if (entry.rfind("ROS_DOMAIN_ID=", 0) != 0) env_strings.push_back(entry);
    }
    env_strings.push_back("ROS_DOMAIN_ID=" + std::to_string(domain_id));
    std::vector<char*> env;
    for (auto& s : env_strings) env.push_back(s.data());
    env.push_back(nullptr);
    std::vector<std::string> argv_strings{exe};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : argv_strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    if (posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), env.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~MdockProcess() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  MdockProcess(const MdockProcess&) = delete;
  MdockProcess& operator=(const MdockProcess&) = delete;

  bool started() const { return pid_ > 0; }
  void Signal(int signal) const {
    if (pid_ > 0 && !exit_code_) ::kill(pid_, signal);
  }
  // The exit code (128 + signal if killed), or nothing if it is still running after timeout_s.
  std::optional<int> Wait(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!exit_code_) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > until) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return exit_code_;
  }
  std::string out() const { return ReadAll(out_path_); }
  std::string err() const { return ReadAll(err_path_); }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string out_path_, err_path_;
};

// A file stem for a process's logs under a directory of this test process's own.
inline std::string LogStem(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("mdock_dds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// The first JSON object on a line of text.
inline nlohmann::json FirstJsonLine(const std::string& text) {
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty() && line.front() == '{') return nlohmann::json::parse(line);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return nlohmann::json();
}

}  // namespace mdock::testing
