#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fixtures.hpp"

namespace mdock::testing::fixture_files {

namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("robot test fixtures: " + path + ": " + what);
}

// A double as C's hexadecimal float: read back to the bit.
std::string Exact(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

}  // namespace

std::string RobotPath(const std::string& dir) { return dir + "/robot.txt"; }
std::string StationPath(const std::string& dir) { return dir + "/station.txt"; }
std::string DockingDir(const std::string& dir) { return dir + "/docking"; }

std::string ViewPath(const std::string& dir, const ChildPose& pose) {
  char name[96];
  std::snprintf(name, sizeof name, "/views/child_%gm_%gdeg%s.raw", pose.distance_m, pose.angle_deg,
                pose.away ? "_away" : "");
  return dir + name;
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) Fail(path, "cannot write it");
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    Fail(path, std::string("cannot read it (") + std::strerror(errno) +
                   "): tools/embedded.sh writes it with the host's write_robot_fixtures");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void WriteStation(const std::string& path, const StationLayout& station) {
  WriteFile(path, "ih_x_m " + Exact(station.ih_x_m) + "\nentrance_x_m " +
                      Exact(station.entrance_x_m) + "\n");
}

StationLayout ReadStation(const std::string& path) {
  const std::string text = ReadFile(path);
  char ih[64], entrance[64];
  if (std::sscanf(text.c_str(), "ih_x_m %63s entrance_x_m %63s", ih, entrance) != 2) {
    Fail(path, "not 'ih_x_m X' and 'entrance_x_m X'");
  }
  StationLayout station;
  char* end = nullptr;
  station.ih_x_m = std::strtod(ih, &end);
  if (*end != '\0') Fail(path, "ih_x_m is not a number");
  station.entrance_x_m = std::strtod(entrance, &end);
  if (*end != '\0') Fail(path, "entrance_x_m is not a number");
  return station;
}

Frame ReadFrame(const std::string& path, int width_px, int height_px) {
  std::string bytes = ReadFile(path);
  Frame frame{width_px, height_px, {}};
  const std::size_t expected = std::size_t(width_px) * height_px * 3;
  if (bytes.size() != expected) {
    Fail(path, std::to_string(bytes.size()) + " bytes, not " + std::to_string(expected) +
                   " (BGR888 " + std::to_string(width_px) + "x" + std::to_string(height_px) + ")");
  }
  frame.bgr.assign(bytes.begin(), bytes.end());
  return frame;
}

}  // namespace mdock::testing::fixture_files
