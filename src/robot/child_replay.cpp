#include "mdock/robot/child_replay.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <type_traits>

#include "mdock/util/fields.hpp"

namespace mdock::robot {

namespace {

// A line built in a caller's buffer with no printf (whose float and growable-string paths
// could allocate): *at becomes -1 once it does not fit.
struct Line {
  char* buf;
  std::size_t size;
  int at = 0;

  void Char(char c) {
    if (at < 0) return;
    if (static_cast<std::size_t>(at) + 1 >= size) {
      at = -1;
      return;
    }
    buf[at++] = c;
    buf[at] = '\0';
  }
  void Text(const char* s) {
    for (; *s != '\0'; ++s) Char(*s);
  }
  void Unsigned(unsigned long long v) {
    char digits[24];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) Char(digits[--n]);
  }
  void Signed(long long v) {
    if (v < 0) Char('-');
    Unsigned(v < 0 ? 0ull - static_cast<unsigned long long>(v)
                   : static_cast<unsigned long long>(v));
  }
  // " " then the 64 bits of x, 16 hex digits.
  void Double(double x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    Char(' ');
    for (int shift = 60; shift >= 0; shift -= 4) Char("0123456789abcdef"[(bits >> shift) & 15u]);
  }
  void Field(unsigned long long v) {
    Char(' ');
    Unsigned(v);
  }
};

std::string DoubleBits(double x) {
  char buf[24];
  Line line{buf, sizeof buf};
  line.Double(x);
  return std::string(buf + 1);
}

// One line's fields, in order; ok turns false at the first malformed one.
struct Fields {
  const char* p;
  bool ok = true;

  void Skip() {
    while (*p == ' ') ++p;
  }
  unsigned long long Unsigned() {
    Skip();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(p, &end, 10);
    if (end == p || *p == '-') ok = false;
    p = end;
    return v;
  }
  long long Signed() {
    Skip();
    char* end = nullptr;
    const long long v = std::strtoll(p, &end, 10);
    if (end == p) ok = false;
    p = end;
    return v;
  }
  bool Bool() {
    const unsigned long long v = Unsigned();
    if (v > 1) ok = false;
    return v == 1;
  }
  double Double() {
    Skip();
    std::uint64_t bits = 0;
    int digits = 0;
    for (; digits < 16; ++digits, ++p) {
      const char c = *p;
      const int d = c >= '0' && c <= '9' ? c - '0' : (c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1);
      if (d < 0) break;
      bits = bits << 4 | static_cast<std::uint64_t>(d);
    }
    if (digits != 16) ok = false;
    double x = 0.0;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
  bool AtEnd() {
    Skip();
    return *p == '\0' || *p == '\n' || *p == '\r';
  }
};

// robot.txt, written: "path value" a line (the fields' own Serialize lists drive it).
class KeyValueWriter {
 public:
  explicit KeyValueWriter(std::string& out, std::string prefix = "")
      : out_(out), prefix_(std::move(prefix)) {}
  template <class T>
  void Field(const char* name, const T& value, const util::Range& = {}) {
    out_ += util::JoinField(prefix_, name) + " " + Text(value) + "\n";
  }
  template <class S>
  void Section(const char* name, S&& section) {
    KeyValueWriter sub(out_, util::JoinField(prefix_, name));
    util::VisitFields(section, sub);
  }
  void Skip(const char*) {}

  template <class T>
  static std::string Text(const T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      return value ? "1" : "0";
    } else if constexpr (std::is_floating_point_v<T>) {
      return DoubleBits(value);
    } else if constexpr (std::is_enum_v<T>) {
      return std::to_string(static_cast<long long>(value));
    } else if constexpr (std::is_integral_v<T>) {
      return std::to_string(static_cast<long long>(value));
    } else if constexpr (std::is_same_v<T, std::string>) {
      return value;  // a name from a field's choices: one word
    } else {
      static_assert(sizeof(T) == 0, "a field type robot.txt does not write");
    }
  }

 private:
  std::string& out_;
  std::string prefix_;
};

// robot.txt, read back: every field must be there (a recording is never partial).
class KeyValueReader {
 public:
  KeyValueReader(const std::map<std::string, std::string>& values, std::string& problem,
                 std::string prefix = "")
      : values_(values), problem_(problem), prefix_(std::move(prefix)) {}
  template <class T>
  void Field(const char* name, T& value, const util::Range& = {}) {
    if (!problem_.empty()) return;
    const std::string key = util::JoinField(prefix_, name);
    const auto it = values_.find(key);
    if (it == values_.end()) {
      problem_ = "robot.txt: no '" + key + "'";
      return;
    }
    if constexpr (std::is_same_v<T, std::string>) {
      value = it->second;
      if (value.empty() || value.find_first_of(" \t") != std::string::npos) {
        problem_ = "robot.txt: '" + key + "' is not a value";
      }
      return;
    }
    Fields f{it->second.c_str()};
    if constexpr (std::is_same_v<T, bool>) {
      value = f.Bool();
    } else if constexpr (std::is_floating_point_v<T>) {
      value = static_cast<T>(f.Double());
    } else if constexpr (std::is_enum_v<T>) {
      value = static_cast<T>(f.Signed());
    } else if constexpr (std::is_integral_v<T>) {
      value = static_cast<T>(f.Signed());
    }
    if (!f.ok || !f.AtEnd()) problem_ = "robot.txt: '" + key + "' is not a value";
  }
  template <class S>
  void Section(const char* name, S&& section) {
    KeyValueReader sub(values_, problem_, util::JoinField(prefix_, name));
    util::VisitFields(section, sub);
  }
  void Skip(const char*) {}

 private:
  const std::map<std::string, std::string>& values_;
  std::string& problem_;
  std::string prefix_;
};

// Every field of what the child robot is built from, for both archives.
template <class Archive>
void VisitReplayRobot(ReplayRobot& r, Archive& a) {
  RobotConfig& c = r.config;
  a.Section("camera", [&c](auto& s) {
    s.Field("kx_px", c.camera.kx_px);
    s.Field("ky_px", c.camera.ky_px);
    s.Field("u0_px", c.camera.u0_px);
    s.Field("v0_px", c.camera.v0_px);
    s.Field("width_px", c.camera.width_px);
    s.Field("height_px", c.camera.height_px);
  });
  a.Field("tilt_rad", c.tilt_rad);
  a.Field("tolerance_u_px", c.tolerance_u_px);
  a.Field("tolerance_k", c.tolerance_k);
  a.Field("criterion_distance_m", c.criterion_distance_m);
  a.Section("detector", c.detector);
  a.Section("team", [&c](auto& s) {
    TeamGeometry& t = c.team;
    s.Field("mother_body_length_m", t.mother_body_length_m);
    s.Field("mother_body_width_m", t.mother_body_width_m);
    s.Field("station_depth_m", t.station_depth_m);
    s.Field("station_entrance_width_m", t.station_entrance_width_m);
    s.Field("station_wall_thickness_m", t.station_wall_thickness_m);
    s.Field("benchmark_width_m", t.benchmark_width_m);
    s.Field("benchmark_standoff_m", t.benchmark_standoff_m);
    s.Field("hgs_height_m", t.hgs_height_m);
    s.Field("child_length_m", t.child_length_m);
    s.Field("child_width_m", t.child_width_m);
    s.Field("child_camera_forward_m", t.child_camera_forward_m);
    s.Field("child_camera_height_m", t.child_camera_height_m);
  });
  a.Section("margins", c.margins);
  a.Field("camera_rate_hz", c.camera_rate_hz);
  a.Field("max_task_time_s", c.max_task_time_s);
  a.Field("input_timeout_s", c.input_timeout_s);
  a.Field("child_id", c.child_id);
  a.Field("child_priority", c.child_priority);
  a.Field("pipeline_latency_frames", c.pipeline_latency_frames);
  a.Section("child", c.child);
  a.Section("mother", c.mother);
  a.Section("calibration", [&r](auto& s) {
    s.Field("matching_distance_m", r.calibration.matching_distance_m);
    s.Field("criterion_distance_m", r.calibration.criterion_distance_m);
    s.Field("seu_px", r.calibration.seu_px);
  });
  a.Field("mode", r.mode);
  a.Field("frame_format", r.frame_format);
}

}  // namespace

int FormatReplayInputs(char* buf, std::size_t size, std::uint32_t step, bool has_frame,
                       const ChildInputs& in) {
  Line l{buf, size};
  l.Unsigned(step);
  l.Field(has_frame);
  for (double x : {in.frame_stamp_s, in.stamp_clock_s, in.steady_s, in.dt_s, in.odometry.distance_m,
                   in.odometry.yaw_rad, in.platform.position}) {
    l.Double(x);
  }
  const PlatformReading& p = in.platform;
  for (unsigned long long v :
       {static_cast<unsigned long long>(p.raised), 0ull + p.lowered, 0ull + p.child_on_platform,
        0ull + p.undock_request, 0ull + p.docking_id, 0ull + p.child_held}) {
    l.Field(v);
  }
  for (std::uint8_t c : p.capsule_child) l.Field(c);
  l.Field(static_cast<unsigned long long>(in.proximity.beams));
  for (int i = 0; i < in.proximity.beams; ++i) l.Double(in.proximity.range_m[i]);
  const control::MotherStatus& s = in.status;
  l.Field(in.status_heard);
  l.Field(s.seq);
  l.Double(s.stamp_s);
  l.Field(static_cast<unsigned long long>(s.state));
  l.Field(s.served_child_id);
  l.Field(s.release_child_id);
  l.Field(s.release_park.given);
  for (double x : {s.release_park.x_m, s.release_park.y_m, s.release_park.yaw_rad}) l.Double(x);
  l.Field(s.sweep_blocked);
  l.Field(s.station_state);
  l.Field(s.halted);
  l.Char('\n');
  return l.at;
}

bool ParseReplayInputs(const char* line, std::uint32_t* step, bool* has_frame, ChildInputs* in) {
  Fields f{line};
  *step = static_cast<std::uint32_t>(f.Unsigned());
  *has_frame = f.Bool();
  in->frame_stamp_s = f.Double();
  in->stamp_clock_s = f.Double();
  in->steady_s = f.Double();
  in->dt_s = f.Double();
  in->odometry.distance_m = f.Double();
  in->odometry.yaw_rad = f.Double();
  PlatformReading& p = in->platform;
  p.position = f.Double();
  p.raised = f.Bool();
  p.lowered = f.Bool();
  p.child_on_platform = f.Bool();
  p.undock_request = f.Bool();
  p.docking_id = static_cast<std::uint32_t>(f.Unsigned());
  p.child_held = f.Bool();
  for (std::uint8_t& c : p.capsule_child) c = static_cast<std::uint8_t>(f.Unsigned());
  const unsigned long long beams = f.Unsigned();
  if (!f.ok || beams > static_cast<unsigned long long>(RangeScan::kMaxBeams)) return false;
  in->proximity.beams = static_cast<int>(beams);
  for (int i = 0; i < in->proximity.beams; ++i) in->proximity.range_m[i] = f.Double();
  control::MotherStatus& s = in->status;
  in->status_heard = f.Bool();
  s.seq = static_cast<std::uint32_t>(f.Unsigned());
  s.stamp_s = f.Double();
  s.state = static_cast<control::MotherState>(f.Unsigned());
  s.served_child_id = static_cast<std::uint32_t>(f.Unsigned());
  s.release_child_id = static_cast<std::uint32_t>(f.Unsigned());
  s.release_park.given = f.Bool();
  s.release_park.x_m = f.Double();
  s.release_park.y_m = f.Double();
  s.release_park.yaw_rad = f.Double();
  s.sweep_blocked = f.Bool();
  s.station_state = static_cast<std::uint8_t>(f.Unsigned());
  s.halted = f.Bool();
  return f.ok && f.AtEnd();
}

int FormatReplayOutputs(char* buf, std::size_t size, std::uint32_t step, const ChildOutputs& out,
                        control::ChildState state) {
  Line l{buf, size};
  l.Unsigned(step);
  l.Char(' ');
  l.Text(ToString(out.frame));
  l.Field(static_cast<unsigned long long>(state));
  l.Field(out.transitioned);
  l.Char(' ');
  l.Signed(out.transitioned ? static_cast<long long>(out.transition.to) : -1);
  l.Field(out.command_new);
  l.Double(out.command.v_mps);
  l.Double(out.command.omega_radps);
  l.Field(out.measured.found);
  l.Char('\n');
  return l.at;
}

std::string FormatReplayRobot(const ReplayRobot& robot) {
  std::string out;
  KeyValueWriter w(out);
  VisitReplayRobot(const_cast<ReplayRobot&>(robot), w);  // the writer only reads
  out += "calibration.flist " + std::to_string(robot.calibration.flist.size()) + "\n";
  for (const control::CalibrationEntry& e : robot.calibration.flist) {
    out += "calibration.flist.entry " + DoubleBits(e.kh) + " " + DoubleBits(e.su_px) + "\n";
  }
  return out;
}

std::string ParseReplayRobot(const std::string& text, ReplayRobot* robot) {
  std::map<std::string, std::string> values;
  ReplayRobot r;
  std::size_t entries = 0;
  bool have_count = false;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line.empty()) continue;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) return "robot.txt: '" + line + "' has no value";
    const std::string key = line.substr(0, space), value = line.substr(space + 1);
    if (key == "calibration.flist") {
      Fields f{value.c_str()};
      entries = static_cast<std::size_t>(f.Unsigned());
      if (!f.ok || !f.AtEnd() || entries > 100000) return "robot.txt: bad calibration.flist count";
      have_count = true;
    } else if (key == "calibration.flist.entry") {
      Fields f{value.c_str()};
      control::CalibrationEntry e;
      e.kh = f.Double();
      e.su_px = f.Double();
      if (!f.ok || !f.AtEnd()) return "robot.txt: bad calibration.flist.entry";
      r.calibration.flist.push_back(e);
    } else {
      values[key] = value;
    }
  }
  std::string problem;
  KeyValueReader reader(values, problem);
  VisitReplayRobot(r, reader);
  if (!problem.empty()) return problem;
  if (!have_count || r.calibration.flist.size() != entries) {
    return "robot.txt: calibration.flist does not hold the entries it counts";
  }
  control::PrepareLookup(r.calibration);
  *robot = std::move(r);
  return "";
}

}  // namespace mdock::robot
