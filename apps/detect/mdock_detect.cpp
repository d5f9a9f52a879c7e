// mdock-detect: the detector alone, with nothing but the core (no OpenCV, no YAML, no
// DDS), so that the very same program runs on the host, on an ARM board and under
// qemu: frames from binary PPM (P6) images or raw frame files, one JSON line each, every
// number printed to the last bit (%.17g) so that two machines' outputs compare with cmp.
//
//   mdock-detect [--as rgb888|bgr888|rgb565|yuyv] [--impl fast|reference] [--portable]
//                [--stream] [--save-raw DIR] IMAGE.ppm ...
//   mdock-detect --raw FORMAT:WxH [--stream] FILE ...
//
// --stream feeds each frame row by row to the streaming detector (what the firmware runs)
// instead of the whole-frame one; --save-raw also writes each converted frame to
// DIR/<name>.raw (a corpus of raw frames for a board).
//
// --as converts each PPM's RGB to that format first (RGB565 by truncation, YUYV by BT.601
// limited range, the pair's chroma averaged), so one corpus exercises every decoder.
// Exit 0; 2 with one line on stderr for a bad argument or a bad file.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "mdock/robot/board_child.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/frame_spec.hpp"
#include "mdock/vision/streaming_detector.hpp"

namespace {

using mdock::vision::Detection;
using mdock::vision::Detector;
using mdock::vision::DetectorImpl;
using mdock::vision::DetectorParams;
using mdock::vision::ImageView;
using mdock::vision::PixelFormat;

// Files beyond this are refused: no camera frame is that large.
constexpr std::size_t kMaxFileBytes = 64u << 20;

struct Frame {
  std::vector<std::uint8_t> bytes;
  int width_px = 0, height_px = 0;
  PixelFormat format = PixelFormat::kRgb888;
};

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "mdock-detect: %s\n", message.c_str());
  std::exit(2);
}

std::vector<std::uint8_t> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path + ": cannot open (" + std::strerror(errno) + ")");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::size_t>(size) > kMaxFileBytes)
    Fail(path + ": larger than 64 MiB, or not a regular file");
  in.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    Fail(path + ": read error");
  return bytes;
}

// A binary PPM: "P6", width, height, maxval 255, one whitespace, then RGB rows.
Frame ReadPpm(const std::string& path) {
  const std::vector<std::uint8_t> file = ReadFile(path);
  std::size_t at = 0;
  auto token = [&]() {
    std::string t;
    while (at < file.size()) {
      if (file[at] == '#') {
        while (at < file.size() && file[at] != '\n') ++at;
      } else if (std::isspace(file[at])) {
        ++at;
      } else {
        break;
      }
    }
    while (at < file.size() && !std::isspace(file[at]) && t.size() < 16) t += char(file[at++]);
    return t;
  };
  if (token() != "P6") Fail(path + ": not a binary PPM (P6)");
  auto number = [&](const char* what) {
    const std::string t = token();
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end || v < 1 || v > mdock::vision::kMaxImageSidePx)
      Fail(path + ": bad " + what + " '" + t + "'");
    return static_cast<int>(v);
  };
  Frame f;
  f.width_px = number("width");
  f.height_px = number("height");
  if (number("maxval") != 255) Fail(path + ": maxval must be 255");
  ++at;  // the single whitespace before the pixels
  const std::size_t need = static_cast<std::size_t>(f.width_px) * f.height_px * 3;
  if (file.size() < at + need)
    Fail(path + ": " + std::to_string(file.size() - std::min(file.size(), at)) +
         " bytes of pixels, " + std::to_string(need) + " needed");
  f.bytes.assign(file.begin() + static_cast<std::ptrdiff_t>(at),
                 file.begin() + static_cast<std::ptrdiff_t>(at + need));
  return f;
}

using mdock::vision::image_view_detail::Clamp255;

// RGB888 to another format, pixel by pixel, in integers (the same on every machine).
Frame Convert(const Frame& rgb, PixelFormat to) {
  Frame out;
  out.width_px = rgb.width_px;
  out.height_px = rgb.height_px;
  out.format = to;
  const std::size_t n = static_cast<std::size_t>(rgb.width_px) * rgb.height_px;
  const std::uint8_t* p = rgb.bytes.data();
  switch (to) {
    case PixelFormat::kRgb888: out.bytes = rgb.bytes; break;
    case PixelFormat::kBgr888:
      out.bytes.resize(3 * n);
      for (std::size_t i = 0; i < n; ++i) {
        out.bytes[3 * i] = p[3 * i + 2];
        out.bytes[3 * i + 1] = p[3 * i + 1];
        out.bytes[3 * i + 2] = p[3 * i];
      }
      break;
    case PixelFormat::kRgb565:
      out.bytes.resize(2 * n);
      for (std::size_t i = 0; i < n; ++i) {
        const int x = ((p[3 * i] >> 3) << 11) | ((p[3 * i + 1] >> 2) << 5) | (p[3 * i + 2] >> 3);
        out.bytes[2 * i] = static_cast<std::uint8_t>(x & 0xFF);
        out.bytes[2 * i + 1] = static_cast<std::uint8_t>(x >> 8);
      }
      break;
    case PixelFormat::kYuyv: {
      if (rgb.width_px % 2 != 0) Fail("--as yuyv: the width must be even");
      out.bytes.resize(2 * n);
      for (std::size_t i = 0; i < n; i += 2) {
        int y[2], u = 0, v = 0;
        for (int k = 0; k < 2; ++k) {
          const int r = p[3 * (i + k)], g = p[3 * (i + k) + 1], b = p[3 * (i + k) + 2];
          y[k] = ((66 * r + 129 * g + 25 * b + 128) >> 8) + 16;
          u += ((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128;
          v += ((112 * r - 94 * g - 18 * b + 128) >> 8) + 128;
        }
        out.bytes[2 * i] = Clamp255(y[0]);
        out.bytes[2 * i + 1] = Clamp255(u / 2);
        out.bytes[2 * i + 2] = Clamp255(y[1]);
        out.bytes[2 * i + 3] = Clamp255(v / 2);
      }
      break;
    }
  }
  return out;
}

void PrintJson(const std::string& file, const char* kernel, const Detection& d) {
  std::printf(
      "{\"file\":\"%s\",\"simd\":\"%s\",\"status\":\"%s\",\"found\":%s,\"uh_px\":%.17g,"
      "\"vh_px\":%.17g,\"kh\":%.17g,\"su_px\":%.17g,\"ng\":%d,\"num_candidates\":%d,"
      "\"num_groups\":%d,\"border_left\":%d,\"border_right\":%d,\"fit_rms_px\":%.17g,"
      "\"kv\":%.17g,\"kv_measured\":%s,\"vertical_points\":%d,\"vertical_fit_rms_px\":%.17g,"
      "\"kh_roll_corrected\":%.17g,\"capacity_exceeded\":%s}\n",
      file.c_str(), kernel, mdock::vision::ToString(d.status), d.found() ? "true" : "false",
      d.uh_px, d.vh_px, d.kh, d.su_px, d.ng, d.num_candidates, d.num_groups, d.border_left,
      d.border_right, d.fit_rms_px, d.kv, d.kv_measured ? "true" : "false", d.vertical_points,
      d.vertical_fit_rms_px, d.kh_roll_corrected, d.capacity_exceeded ? "true" : "false");
}

void SaveRaw(const std::string& dir, const std::string& path, const Frame& f) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  name = name.substr(0, name.find_last_of('.')) + ".raw";
  const std::string out = dir + "/" + name;
  std::FILE* file = std::fopen(out.c_str(), "wb");
  if (file == nullptr) Fail("--save-raw: " + out + ": cannot write (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(f.bytes.data(), 1, f.bytes.size(), file) == f.bytes.size();
  if (std::fclose(file) != 0 || !ok) Fail("--save-raw: " + out + ": write error");
}

// Frame k at 15 Hz through the child robot (the board's child, whole), one JSON line: what
// the firmware's --child prints for the same frames.
void StepChild(mdock::robot::ChildRobot& child, const std::string& file, std::uint32_t k,
               const ImageView& view) {
  mdock::robot::ChildInputs in;
  in.frame = &view;
  in.frame_stamp_s = in.stamp_clock_s = in.steady_s = k / 15.0;
  const mdock::robot::ChildOutputs out = child.Step(in);
  std::printf(
      "{\"file\":\"%s\",\"frame\":%u,\"use\":\"%s\",\"found\":%s,\"state\":\"%s\","
      "\"transition\":\"%s\",\"v_mps\":%.17g,\"omega_radps\":%.17g}\n",
      file.c_str(), k, mdock::robot::ToString(out.frame), out.measured.found ? "true" : "false",
      mdock::control::ToString(child.task().state), out.transitioned ? out.transition.cause : "",
      out.command.v_mps, out.command.omega_radps);
}

// What a board must hold: the most runs and samples any frame needed, against the limits.
void ReportStreamingPeaks(const mdock::vision::StreamingDetector& s) {
  std::fprintf(stderr, "mdock-detect: stream %dx%d: peak %d runs, %d samples; memory %zu B\n",
               s.width_px(), s.height_px(), s.peak_runs(), s.peak_samples(), s.memory().total());
}

struct Options {
  PixelFormat as = PixelFormat::kRgb888;
  bool raw = false;
  mdock::vision::FrameSpec raw_spec;  // with --raw
  DetectorImpl impl = DetectorImpl::kFast;
  bool portable = false, stream = false, child = false;
  std::string save_raw_dir;
  std::vector<std::string> files;
};

void PrintUsage() {
  std::printf(
      "usage: mdock-detect [--as FORMAT] [--impl fast|reference] [--portable] [--stream]\n"
      "                    [--save-raw DIR] IMAGE.ppm ...\n"
      "       mdock-detect --raw FORMAT:WxH [--stream] FILE ...\n"
      "One JSON line per frame; FORMAT: rgb888, bgr888, rgb565, yuyv; --portable: the\n"
      "portable kernel instead of the CPU's best SIMD one; --stream: the streaming\n"
      "detector, fed row by row; --save-raw: write each converted frame to DIR/NAME.raw;\n"
      "--child: the frames, 15 a second, through the board's child robot (its task\n"
      "machine and control laws; config/child-m7.yaml's detector), one line each.\n");
}

// The command line; a bad one ends the program (Fail), --help with exit 0.
Options ParseArguments(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) {
      if (i + 1 >= argc) Fail(std::string(name) + ": needs a value");
      return std::string(argv[++i]);
    };
    if (a == "--as") {
      const std::string f = value("--as");
      if (!mdock::vision::PixelFormatFromString(f.c_str(), &o.as))
        Fail("--as: '" + f + "' is not rgb888, bgr888, rgb565 or yuyv");
    } else if (a == "--raw") {
      const std::string spec = value("--raw");
      const std::string problem = mdock::vision::ParseFrameSpec(spec.c_str(), &o.raw_spec);
      if (!problem.empty()) Fail("--raw: " + problem);
      o.raw = true;
    } else if (a == "--impl") {
      const std::string v = value("--impl");
      if (v == "fast") {
        o.impl = DetectorImpl::kFast;
      } else if (v == "reference") {
        o.impl = DetectorImpl::kReference;
      } else {
        Fail("--impl: '" + v + "' is not fast or reference");
      }
    } else if (a == "--portable") {
      o.portable = true;
    } else if (a == "--stream") {
      o.stream = true;
    } else if (a == "--child") {
      o.child = true;
    } else if (a == "--save-raw") {
      o.save_raw_dir = value("--save-raw");
    } else if (a == "-h" || a == "--help") {
      PrintUsage();
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      Fail("unknown option '" + a +
           "' (--as, --raw, --impl, --portable, --stream, --save-raw, --child, --help)");
    } else {
      o.files.push_back(a);
    }
  }
  if (o.files.empty()) Fail("no frames given (IMAGE.ppm ..., or --raw FORMAT:WxH FILE ...)");
  return o;
}

// One frame: a raw file of the --raw size, or a PPM converted to --as.
Frame LoadFrame(const std::string& path, const Options& o) {
  if (!o.raw) return Convert(ReadPpm(path), o.as);
  Frame f;
  f.bytes = ReadFile(path);
  f.width_px = o.raw_spec.width_px;
  f.height_px = o.raw_spec.height_px;
  f.format = o.raw_spec.format;
  const std::size_t need = o.raw_spec.FrameBytes();
  if (f.bytes.size() != need)
    Fail(path + ": " + std::to_string(f.bytes.size()) + " bytes, a " + std::to_string(f.width_px) +
         "x" + std::to_string(f.height_px) + " " + mdock::vision::ToString(f.format) +
         " frame is " + std::to_string(need));
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = ParseArguments(argc, argv);
  Detector detector = o.portable
                          ? Detector(DetectorParams{}, o.impl, mdock::vision::SimdLevel::kScalar)
                          : Detector(DetectorParams{}, o.impl);
  std::unique_ptr<mdock::vision::StreamingDetector> streaming;
  std::unique_ptr<mdock::robot::ChildRobot> child_robot;
  if (o.child) {
    child_robot = std::make_unique<mdock::robot::ChildRobot>(
        mdock::robot::BoardChildConfig(), mdock::robot::BoardChildCalibration(),
        mdock::control::DockingMode::kCoordinated);
  }
  std::uint32_t frame_index = 0;
  for (const std::string& path : o.files) {
    const Frame f = LoadFrame(path, o);
    const ImageView view = ImageView::Packed(f.bytes.data(), f.width_px, f.height_px, f.format);
    if (!o.save_raw_dir.empty()) SaveRaw(o.save_raw_dir, path, f);
    if (child_robot) {
      StepChild(*child_robot, path, frame_index++, view);
      continue;
    }
    if (!o.stream) {
      PrintJson(path, mdock::vision::ToString(detector.simd_level()), detector.Detect(view));
      continue;
    }
    // One streaming detector per frame size and format, made when it first appears.
    if (!streaming || streaming->width_px() != f.width_px ||
        streaming->height_px() != f.height_px || streaming->format() != f.format) {
      if (streaming) ReportStreamingPeaks(*streaming);
      streaming = std::make_unique<mdock::vision::StreamingDetector>(
          mdock::vision::StreamingParams({}), f.width_px, f.height_px, f.format);
    }
    PrintJson(path, "stream", streaming->Detect(view));
  }
  if (streaming) ReportStreamingPeaks(*streaming);
  return 0;
}
