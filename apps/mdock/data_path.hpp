// Where mdock finds its data files (the real-world corpus's paint table and photo list), and
// loading them.
#pragma once

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "mdock/synth/real_world.hpp"

#ifndef MDOCK_SOURCE_DIR
#define MDOCK_SOURCE_DIR "."
#endif
#ifndef MDOCK_INSTALLED_DATA
#define MDOCK_INSTALLED_DATA "share/mdock"
#endif

namespace mdock::app {

// A data file of the real-world corpus: an installed mdock (PREFIX/bin/mdock) has them in
// PREFIX/share/mdock/real_world; a built one, in the sources it was built from.
inline std::string RealWorldDataPath(const char* name) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / MDOCK_INSTALLED_DATA / "real_world" / name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return std::string(MDOCK_SOURCE_DIR) + "/data/real_world/" + name;
}

// The real-world corpus's paints and photos; false after one line on stderr, "mdock
// COMMAND: ...", naming the file and what is wrong with it.
inline bool LoadRealWorldLibraryOrReport(const std::string& paints, const std::string& backgrounds,
                                         const char* command, synth::RealWorldLibrary* library) {
  std::string error;
  if (synth::LoadPaints(paints, library, &error) &&
      synth::LoadBackgrounds(backgrounds, library, &error)) {
    return true;
  }
  std::cerr << "mdock " << command << ": " << error << "\n";
  return false;
}

}  // namespace mdock::app
