// mdock_child_m7: the child's vision on a Cortex-M7, without a frame buffer. Each frame is
// read a row at a time (semihosting here, a camera's DMA on a board) into the streaming
// detector, and printed as `mdock features --raw FORMAT:WxH FILE... --json` prints it on
// the host: the same keys, the same numbers (time_us is this board's own).
//
//   qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native
//     -kernel mdock_child_m7.elf -append "--raw rgb565:640x480 a.raw b.raw --json"
//
// Its detector's parameters are config/child-m7.yaml's, built in: the host gives the same
// lines with `mdock features --config config/child-m7.yaml --raw ... --json`.
//
// Exit 0; 2 with one line on stderr for a bad argument or frame file. On stderr at the
// end, one summary line: frames, pixels, the detector's SysTick ticks (instructions under
// -icount shift=0: ticks x 40), the stack's high-water mark and what start-up allocated.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/detail/conversions/to_chars.hpp>
#include <string>
#include <vector>

#include "board.hpp"
#include "frame_file.hpp"
#include "mdock/config/system_config.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/features.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/robot/board_child.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fail.hpp"
#include "mdock/vision/frame_spec.hpp"
#include "mdock/vision/streaming_detector.hpp"
#include "replay.hpp"
#include "semihosting.hpp"

namespace mdock::firmware {
namespace {

constexpr int kMaxArgs = 512;
char g_command_line[8192];  // the semihosting command line (file names)

// newlib-nano's printf has no 64-bit conversions: decimal digits by hand.
const char* FormatInt(long long v, char (&buf)[24]) {
  char* p = buf + sizeof buf;
  *--p = '\0';
  unsigned long long u = v < 0 ? 0ull - static_cast<unsigned long long>(v) : v;
  do {
    *--p = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (v < 0) *--p = '-';
  return p;
}

// One JSON object, as nlohmann::ordered_json::dump() writes it: no spaces, strings
// escaped as it escapes them, doubles as its shortest round-trip form (its to_chars).
class JsonLine {
 public:
  void Key(const char* key) {
    Put(first_ ? "{\"" : ",\"");
    first_ = false;
    Put(key);
    Put("\":");
  }
  void String(const char* s) {
    Put("\"");
    for (const char* p = s; *p != '\0'; ++p) {
      const unsigned char c = static_cast<unsigned char>(*p);
      char esc[8] = {0};
      switch (c) {
        case '"': Put("\\\""); continue;
        case '\\': Put("\\\\"); continue;
        case '\b': Put("\\b"); continue;
        case '\f': Put("\\f"); continue;
        case '\n': Put("\\n"); continue;
        case '\r': Put("\\r"); continue;
        case '\t': Put("\\t"); continue;
        default:
          if (c < 0x20) {
            std::snprintf(esc, sizeof esc, "\\u%04x", c);
          } else {
            esc[0] = static_cast<char>(c);
          }
          Put(esc);
      }
    }
    Put("\"");
  }
  void Int(long long v) {
    char buf[24];
    Put(FormatInt(v, buf));
  }
  void Bool(bool v) { Put(v ? "true" : "false"); }
  void Null() { Put("null"); }
  void Double(double v) {
    if (!std::isfinite(v)) return Null();
    char buf[64];
    char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, v);
    *end = '\0';
    Put(buf);
  }
  // The line, with "}\n", for the console.
  const char* Finish(std::size_t* size) {
    Put("}\n");
    *size = size_;
    return buf_;
  }

 private:
  void Put(const char* s) {
    const std::size_t n = std::strlen(s);
    if (size_ + n + 1 >= sizeof buf_) return;  // a file name too long for one line: cut
    std::memcpy(buf_ + size_, s, n);
    size_ += n;
    buf_[size_] = '\0';
  }
  char buf_[1024];
  std::size_t size_ = 0;
  bool first_ = true;
};

void PrintDetection(const char* file, const vision::Detection& d, const control::Features& f,
                    double time_us) {
  JsonLine j;
  j.Key("file"), j.String(file);
  j.Key("frame"), j.Int(0);
  j.Key("found"), j.Bool(d.found());
  if (d.found()) {
    j.Key("uh"), j.Double(d.uh_px);
    j.Key("vh"), j.Double(d.vh_px);
    j.Key("kh"), j.Double(d.kh);
    j.Key("su"), j.Double(d.su_px);
    j.Key("kh_corrected"), j.Double(f.kh);
  } else {
    for (const char* key : {"uh", "vh", "kh", "su", "kh_corrected"}) j.Key(key), j.Null();
  }
  j.Key("ng"), j.Int(d.ng);
  j.Key("status"), j.String(vision::ToString(d.status));
  j.Key("groups"), j.Int(d.num_groups);
  j.Key("border_left"), j.Int(d.border_left);
  j.Key("border_right"), j.Int(d.border_right);
  j.Key("fit_rms_px"), j.Double(d.fit_rms_px);
  j.Key("su_subpixel"), j.Bool(d.su_subpixel);
  j.Key("check_offset_px"), j.Int(d.check_offset_px);
  j.Key("second_look"), j.Bool(d.second_look);
  j.Key("tracked"), j.Bool(d.tracked);
  j.Key("time_us"), j.Double(time_us);
  std::size_t size = 0;
  const char* line = j.Finish(&size);
  semihosting::WriteOut(line, size);
}

struct Options {
  bool have_raw = false;
  vision::PixelFormat format = vision::PixelFormat::kRgb565;
  int width_px = 0, height_px = 0;
  bool child = false;  // the child's whole computer on the frames, not the detector alone
  const char* replay_dir = nullptr;
  std::vector<const char*> files;
};

// Start-up only: a std::string allocates.
[[noreturn]] void FailWith(const std::string& message) { Fail(message.c_str()); }

// Frame k at 15 Hz through the child robot; one line of what it did, with the keys of
// mdock-detect --child.
void StepChild(robot::ChildRobot& child, const char* file, std::uint32_t k,
               const vision::Detection& d, const Options& opt) {
  robot::ChildInputs in;
  in.detection = &d;
  in.detection_width_px = opt.width_px;
  in.detection_height_px = opt.height_px;
  in.frame_stamp_s = in.stamp_clock_s = in.steady_s = k / 15.0;
  const robot::ChildOutputs out = child.Step(in);
  JsonLine j;
  j.Key("file"), j.String(file);
  j.Key("frame"), j.Int(k);
  j.Key("use"), j.String(robot::ToString(out.frame));
  j.Key("found"), j.Bool(out.measured.found);
  j.Key("state"), j.String(control::ToString(child.task().state));
  j.Key("transition"), j.String(out.transitioned ? out.transition.cause : "");
  j.Key("v_mps"), j.Double(out.command.v_mps);
  j.Key("omega_radps"), j.Double(out.command.omega_radps);
  std::size_t size = 0;
  const char* line = j.Finish(&size);
  semihosting::WriteOut(line, size);
}

// FORMAT:WxH, as mdock features --raw reads it.
void ParseRaw(const char* spec, Options& opt) {
  vision::FrameSpec fs;
  const std::string problem = vision::ParseFrameSpec(spec, &fs);
  if (!problem.empty()) FailWith("--raw: " + problem);
  opt.format = fs.format;
  opt.width_px = fs.width_px;
  opt.height_px = fs.height_px;
  opt.have_raw = true;
}

Options ParseArguments(int argc, char** argv) {
  Options opt;
  for (int i = 0; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strcmp(a, "--raw") == 0) {
      if (++i >= argc) Fail("--raw: needs FORMAT:WxH");
      ParseRaw(argv[i], opt);
    } else if (std::strcmp(a, "--replay") == 0) {
      if (++i >= argc) Fail("--replay: needs DIR (mdock simulate --out DIR --record-frames)");
      opt.replay_dir = argv[i];
    } else if (std::strcmp(a, "--child") == 0) {
      opt.child = true;
    } else if (std::strcmp(a, "--json") == 0) {
      // JSON lines are the firmware's only output.
    } else if (a[0] == '-') {
      FailWith(std::string("unknown option '") + a + "' (--raw FORMAT:WxH FILE... --json)");
    } else {
      opt.files.push_back(a);
    }
  }
  if (opt.replay_dir == nullptr && (!opt.have_raw || opt.files.empty())) {
    Fail("give --raw FORMAT:WxH FILE... (e.g. --raw rgb565:640x480 a.raw --json), or --replay DIR");
  }
  return opt;
}

// The semihosting command line as argv; QEMU puts the image's name first.
int SplitCommandLine(char* line, char** argv) {
  int argc = 0;
  for (char* p = line; *p != '\0' && argc < kMaxArgs;) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    argv[argc++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  return argc;
}

int RunFeatures(const Options& opt) {
  const vision::DetectorParams params = robot::BoardDetectorParams();
  const std::vector<std::string> problems =
      vision::StreamingDetector::Validate(params, opt.width_px, opt.height_px, opt.format, {});
  if (!problems.empty()) FailWith("--raw: " + problems.front());
  vision::StreamingDetector detector(params, opt.width_px, opt.height_px, opt.format);
  // The host's defaults (Table 1): what `mdock features` uses without --config.
  const config::CameraConfig camera_config;
  const geometry::CameraIntrinsics camera =
      geometry::IntrinsicsFromDiagonalFov(camera_config.width_px, camera_config.height_px,
                                          camera_config.fov_diagonal_deg * util::kRadPerDeg);
  const double tilt_rad = camera_config.tilt_deg * util::kRadPerDeg;
  // --child: the frames, 15 a second, through the child robot (its task machine and control
  // laws), fed the streaming detector's detections; Table 1's robot and its model
  // calibration, as mdock-detect --child on the host.
  std::unique_ptr<robot::ChildRobot> child;  // start-up's heap, not the stack (8 KiB of it)
  if (opt.child) {
    child = std::make_unique<robot::ChildRobot>(
        robot::BoardChildConfig(), robot::BoardChildCalibration(),
        control::DockingMode::kCoordinated, robot::FrameSource::kDetections);
  }
  SealHeap();

  std::uint64_t detector_ticks = 0;
  std::uint64_t pixels = 0;
  std::uint32_t frame_index = 0;
  for (const char* file : opt.files) {
    std::uint64_t frame_ticks = 0;
    const vision::Detection d = StreamFrameFile(file, detector, &frame_ticks);
    const control::Features f = control::FeaturesFromDetection(d, camera, tilt_rad);
    detector_ticks += frame_ticks;
    pixels += static_cast<std::uint64_t>(opt.width_px) * opt.height_px;
    if (child) {
      StepChild(*child, file, frame_index++, d, opt);
    } else {
      PrintDetection(file, d, f, 1e6 * static_cast<double>(frame_ticks) / kTicksPerSecond);
    }
  }
  char summary[400] = "mdock_child_m7: summary";
  const auto field = [&summary](const char* name, long long value) {
    char digits[24];
    std::strncat(summary, " ", sizeof summary - std::strlen(summary) - 1);
    std::strncat(summary, name, sizeof summary - std::strlen(summary) - 1);
    std::strncat(summary, "=", sizeof summary - std::strlen(summary) - 1);
    std::strncat(summary, FormatInt(value, digits), sizeof summary - std::strlen(summary) - 1);
  };
  field("frames", static_cast<long long>(opt.files.size()));
  field("pixels", static_cast<long long>(pixels));
  field("ticks", static_cast<long long>(detector_ticks));
  field("instructions", static_cast<long long>(detector_ticks * kInstructionsPerTick));
  field("stack_bytes", static_cast<long long>(StackUsedBytes()));
  field("heap_bytes", static_cast<long long>(HeapUsedBytes()));
  field("detector_bytes", static_cast<long long>(detector.memory().total()));
  field("peak_runs", detector.peak_runs());
  std::strncat(summary, "\n", sizeof summary - std::strlen(summary) - 1);
  semihosting::WriteErr(summary);
  return 0;
}

}  // namespace
}  // namespace mdock::firmware

extern "C" int FirmwareMain() {
  using namespace mdock::firmware;
  mdock::util::SetFatalHandler([](const char* message) { Fail(message); });
  static char* argv[kMaxArgs];
  if (!semihosting::CommandLine(g_command_line, sizeof g_command_line)) {
    Fail(
        "no command line (run under qemu-system-arm -semihosting-config enable=on ... -append "
        "ARGS)");
  }
  const int argc = SplitCommandLine(g_command_line, argv);
  // argv[0] is the image's name when QEMU gives it (-kernel FILE -append ARGS).
  const int first = argc > 0 && std::strstr(argv[0], ".elf") != nullptr ? 1 : 0;
  const Options opt = ParseArguments(argc - first, argv + first);
  if (opt.replay_dir != nullptr) return RunReplay(opt.replay_dir);
  return RunFeatures(opt);
}
