// The output directory of a command, made and proved writable before any work starts: a
// folder that cannot take the files is found in a second, not after every trial has run.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace mdock::app {

// Creates dir (and its parents) and writes and removes a probe file in it. False, with one
// line on stderr ("WHO: OPTION DIR: ..."), when either fails. An empty dir is no output.
inline bool PrepareOutDir(const std::string& dir, const char* who, const char* option = "--out") {
  if (dir.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: %s %s: cannot create the directory: %s\n", who, option, dir.c_str(),
                 ec.message().c_str());
    return false;
  }
  const std::string probe =
      (std::filesystem::path(dir) / (".mdock_write_test_" + std::to_string(::getpid()))).string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  const bool written = f && std::fputc('\n', f) != EOF && std::fclose(f) == 0;
  const int error = errno;
  if (f && !written) std::fclose(f);
  std::remove(probe.c_str());
  if (!written) {
    std::fprintf(stderr, "%s: %s %s: cannot write there: %s\n", who, option, dir.c_str(),
                 std::strerror(error));
    return false;
  }
  return true;
}

}  // namespace mdock::app
