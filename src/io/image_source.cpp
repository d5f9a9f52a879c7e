#include "mdock/io/image_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "mdock/util/printable.hpp"

namespace mdock::io {

namespace fs = std::filesystem;

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path) {
  return Lower(fs::path(path).extension().string());
}

std::uint32_t Be32(const std::vector<std::uint8_t>& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 24) | (std::uint32_t{b[i + 1]} << 16) |
         (std::uint32_t{b[i + 2]} << 8) | b[i + 3];
}
std::uint32_t Be16(const std::vector<std::uint8_t>& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 8) | b[i + 1];
}
std::int64_t Le32(const std::vector<std::uint8_t>& b, std::size_t i) {
  return static_cast<std::int32_t>(std::uint32_t{b[i]} | (std::uint32_t{b[i + 1]} << 8) |
                                   (std::uint32_t{b[i + 2]} << 16) |
                                   (std::uint32_t{b[i + 3]} << 24));
}

struct Header {
  std::string kind;  // png, jpeg, bmp, pnm; empty if unrecognised
  long long width = 0, height = 0;
  bool size_known = false;  // width and height were read from the header
  std::string problem;      // truncation or a bad header
};

std::string CheckPngChunks(const std::vector<std::uint8_t>& b);

Header ParsePng(const std::vector<std::uint8_t>& b) {
  Header h;
  h.kind = "png";
  if (b.size() < 33 || std::string(b.begin() + 12, b.begin() + 16) != "IHDR") {
    h.problem = "truncated or corrupt PNG header";
    return h;
  }
  h.width = Be32(b, 16);
  h.height = Be32(b, 20);
  h.size_known = true;
  // A complete PNG ends with the IEND chunk (4-byte length, "IEND", CRC).
  if (b.size() < 45 || std::string(b.end() - 8, b.end() - 4) != "IEND") {
    h.problem = "truncated PNG (no IEND chunk at the end)";
  } else {
    h.problem = CheckPngChunks(b);
  }
  return h;
}

std::uint32_t Crc32(const std::uint8_t* data, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ data[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// Walks the chunks: each must fit in the file and match its CRC.
std::string CheckPngChunks(const std::vector<std::uint8_t>& b) {
  std::size_t i = 8;
  while (i + 12 <= b.size()) {
    const std::size_t length = Be32(b, i);
    const std::string type(b.begin() + static_cast<std::ptrdiff_t>(i + 4),
                           b.begin() + static_cast<std::ptrdiff_t>(i + 8));
    if (length > b.size() - i - 12) return "truncated PNG (chunk " + type + " runs past the end)";
    if (Crc32(&b[i + 4], length + 4) != Be32(b, i + 8 + length)) {
      return "corrupt PNG (CRC mismatch in chunk " + type + ")";
    }
    if (type == "IEND") return "";
    i += length + 12;
  }
  return "truncated PNG (no IEND chunk)";
}

Header ParseJpeg(const std::vector<std::uint8_t>& b) {
  Header h;
  h.kind = "jpeg";
  std::size_t i = 2;
  while (i + 9 < b.size()) {
    if (b[i] != 0xFF) {
      h.problem = "corrupt JPEG (bad marker before the frame header)";
      return h;
    }
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      h.height = Be16(b, i + 5);
      h.width = Be16(b, i + 7);
      h.size_known = true;
      break;
    }
    i += 2 + Be16(b, i + 2);
  }
  if (h.width == 0) {
    h.problem = "truncated or corrupt JPEG (no frame header)";
    return h;
  }
  // A complete JPEG ends with EOI (FF D9); allow a little padding after it.
  std::size_t end = b.size();
  while (end > 2 && b.size() - end < 64 &&
         (b[end - 1] == 0x00 || b[end - 1] == 0xFF || b[end - 1] == '\n' || b[end - 1] == '\r')) {
    if (b[end - 2] == 0xFF && b[end - 1] == 0xD9) break;
    --end;
  }
  if (end < 4 || b[end - 2] != 0xFF || b[end - 1] != 0xD9) {
    h.problem = "truncated JPEG (no end-of-image marker)";
  }
  return h;
}

Header ParseBmp(const std::vector<std::uint8_t>& b) {
  Header h;
  h.kind = "bmp";
  if (b.size() < 26) {
    h.problem = "truncated BMP header";
    return h;
  }
  const std::int64_t declared = Le32(b, 2);
  h.width = std::llabs(Le32(b, 18));
  h.height = std::llabs(Le32(b, 22));
  h.size_known = true;
  if (declared > static_cast<std::int64_t>(b.size()))
    h.problem = "truncated BMP (file shorter than its header says)";
  return h;
}

// The next number of a PNM header, read as OpenCV 4.6's PxM decoder reads it (so that the
// sizes checked here are the ones it will allocate): whitespace and '#' comments (to the end
// of the line) are skipped before the digits, and the one character after them is consumed,
// even a '#' ("882#85" is 882, then 85). Anything else, or past the end: -1. A number
// beyond int64 saturates (no overflow; the side check below refuses it).
long long ReadPnmNumber(const std::vector<std::uint8_t>& b, std::size_t& at) {
  const auto space = [](int c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  while (at < b.size() && !std::isdigit(b[at])) {
    if (b[at] == '#') {
      while (at < b.size() && b[at] != '\n' && b[at] != '\r') ++at;
      ++at;  // the end of the comment
    } else if (space(b[at])) {
      ++at;
    } else {
      return -1;
    }
  }
  if (at >= b.size()) return -1;
  long long value = 0;
  constexpr long long kMax = std::numeric_limits<long long>::max();
  for (; at < b.size() && std::isdigit(b[at]); ++at) {
    const int digit = b[at] - '0';
    value = value > (kMax - digit) / 10 ? kMax : value * 10 + digit;
  }
  ++at;  // the character after the digits, whatever it is
  return value;
}

Header ParsePnm(const std::vector<std::uint8_t>& b) {
  Header h;
  h.kind = "pnm";
  const char magic = static_cast<char>(b[1]);  // '1'..'6', checked by the caller
  const bool bitmap = magic == '1' || magic == '4';
  std::size_t at = 2;
  if (at < b.size() && !std::isspace(b[at]) && b[at] != '#') {
    h.problem = "corrupt PPM/PGM header";
    return h;
  }
  h.width = ReadPnmNumber(b, at);
  h.height = ReadPnmNumber(b, at);
  const long long maxval = bitmap ? 1 : ReadPnmNumber(b, at);
  // A side beyond 2^24 px is no camera's, and bounds the byte count below well inside
  // int64 (2^24 * 2^24 * 3 * 2 < 2^63): nothing can overflow.
  constexpr long long kMaxSidePx = 1LL << 24;
  if (h.width <= 0 || h.height <= 0 || maxval <= 0 || maxval > 65535) {
    h.problem = "corrupt PPM/PGM header";
    return h;
  }
  if (h.width > kMaxSidePx || h.height > kMaxSidePx) {
    h.problem = "PPM/PGM header: " + std::to_string(h.width) + " x " + std::to_string(h.height) +
                " px is beyond 16777216 px a side";
    return h;
  }
  h.size_known = true;
  // The raw formats' pixel data has a known size: a file shorter than that is refused
  // before anything is allocated for it (a 50-byte file must not claim 60 Mpx).
  long long bytes = 0;
  if (magic == '6' || magic == '5') {
    const long long channels = magic == '6' ? 3 : 1;
    bytes = h.width * h.height * channels * (maxval > 255 ? 2 : 1);
  } else if (magic == '4') {
    bytes = (h.width + 7) / 8 * h.height;
  } else {
    bytes = h.width * h.height * (magic == '3' ? 3 : 1);  // ASCII: at least a digit each
  }
  if (static_cast<long long>(b.size()) - static_cast<long long>(std::min(at, b.size())) < bytes)
    h.problem = "truncated PPM/PGM (pixel data short)";
  return h;
}

Header ParseHeader(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (b.size() >= 8 && std::equal(kPng, kPng + 8, b.begin())) return ParsePng(b);
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return ParseJpeg(b);
  if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M') return ParseBmp(b);
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') return ParsePnm(b);
  return Header{};
}

// Redirects file descriptor 2 to /dev/null for its lifetime (single-threaded use).
class StderrMuted {
 public:
  StderrMuted() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null_fd >= 0) ::dup2(null_fd, 2);
    if (null_fd >= 0) ::close(null_fd);
  }
  ~StderrMuted() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  StderrMuted(const StderrMuted&) = delete;
  StderrMuted& operator=(const StderrMuted&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

void ConfigureOpenCvDecoding() {
  // OpenCV reads these once, at its first decode; a user's own setting wins.
  setenv("OPENCV_IO_MAX_IMAGE_WIDTH", std::to_string(kMaxFrameSidePx).c_str(), 0);
  setenv("OPENCV_IO_MAX_IMAGE_HEIGHT", std::to_string(kMaxFrameSidePx).c_str(), 0);
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(kMaxFramePixels).c_str(), 0);
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
  setenv("OPENCV_VIDEOIO_DEBUG", "0", 0);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
}

bool IsImagePath(const std::string& path) {
  static const char* kExt[] = {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".pnm"};
  const std::string ext = Extension(path);
  return std::any_of(std::begin(kExt), std::end(kExt), [&](const char* e) { return ext == e; });
}

bool IsVideoPath(const std::string& path) {
  static const char* kExt[] = {".mp4", ".avi", ".mkv", ".mov", ".webm", ".mjpeg", ".mjpg", ".m4v"};
  const std::string ext = Extension(path);
  return std::any_of(std::begin(kExt), std::end(kExt), [&](const char* e) { return ext == e; });
}

namespace {
LoadedImage DecodeBytes(const std::vector<std::uint8_t>& bytes, const std::string& path);

LoadedImage ReadAndDecode(const std::string& path) {
  LoadedImage out;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    out.error = path + ": no such file";
    return out;
  }
  if (!fs::is_regular_file(path, ec)) {
    out.error = path + ": not a regular file";
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.error = path + ": cannot open the file";
    return out;
  }
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  return DecodeBytes(bytes, path);
}

LoadedImage DecodeBytes(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  LoadedImage out;
  if (bytes.empty()) {
    out.error = path + ": empty file";
    return out;
  }
  const Header h = ParseHeader(bytes);
  if (h.kind.empty()) {
    out.error = path + ": not a PNG, JPEG, BMP or PPM image";
    return out;
  }
  // The size comes first: a file claiming an absurd size is rejected for that, whatever
  // else is wrong with it.
  if (!h.size_known) {
    out.error = path + ": " + h.problem;
    return out;
  }
  if (h.width <= 0 || h.height <= 0) {
    out.error = path + ": image has zero size (" + std::to_string(h.width) + "x" +
                std::to_string(h.height) + ")";
    return out;
  }
  if (h.width > kMaxFrameSidePx || h.height > kMaxFrameSidePx ||
      h.width * h.height > kMaxFramePixels) {
    out.error = path + ": image too large (" + std::to_string(h.width) + "x" +
                std::to_string(h.height) + "; at most " + std::to_string(kMaxFrameSidePx) +
                " px a side and " + std::to_string(kMaxFramePixels) + " px)";
    return out;
  }
  if (!h.problem.empty()) {
    out.error = path + ": " + h.problem;
    return out;
  }
  {
    // libpng and libjpeg print their own complaints straight to stderr; ours is the one
    // line below, so theirs are muted while decoding.
    const StderrMuted muted;
    try {
      out.bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
      out.bgr.release();
    }
  }
  if (out.bgr.empty() || out.bgr.type() != CV_8UC3) {
    out.bgr.release();
    out.error = path + ": cannot decode the " + h.kind + " data (corrupt file)";
  }
  return out;
}
}  // namespace

// The file's own bytes (a chunk type) and its name go into the error: one line whatever
// they hold.
LoadedImage LoadImageFile(const std::string& path) {
  LoadedImage out = ReadAndDecode(path);
  out.error = util::Printable(out.error);
  return out;
}

LoadedImage DecodeImageBytes(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  LoadedImage out = DecodeBytes(bytes, path);
  out.error = util::Printable(out.error);
  return out;
}

namespace {

void EmitVideo(const std::string& path, const std::function<void(const FrameRef&)>& on_frame,
               bool& ok) {
  cv::VideoCapture cap;
  try {
    cap.open(path);
  } catch (const cv::Exception&) {
  }
  if (!cap.isOpened()) {
    on_frame(FrameRef{path, 0, {}, path + ": cannot open as a video"});
    ok = false;
    return;
  }
  cv::Mat frame;
  int index = 0;
  while (true) {
    bool got = false;
    try {
      got = cap.read(frame);
    } catch (const cv::Exception&) {
      got = false;
    }
    if (!got || frame.empty()) break;
    if (frame.type() != CV_8UC3) {
      on_frame(FrameRef{
          path, index, {}, path + ": frame " + std::to_string(index) + " is not 8-bit colour"});
      ok = false;
    } else {
      on_frame(FrameRef{path, index, frame, ""});
    }
    ++index;
  }
  if (index == 0) {
    on_frame(FrameRef{path, 0, {}, path + ": video has no readable frames"});
    ok = false;
  }
}

void EmitFile(const std::string& path, const std::function<void(const FrameRef&)>& on_frame,
              bool& ok) {
  if (IsVideoPath(path)) {
    EmitVideo(path, on_frame, ok);
    return;
  }
  LoadedImage img = LoadImageFile(path);
  if (!img.error.empty()) ok = false;
  on_frame(FrameRef{path, 0, img.bgr, img.error});
}

}  // namespace

bool ForEachFrame(const std::vector<std::string>& paths,
                  const std::function<void(const FrameRef&)>& on_frame) {
  bool ok = true;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : fs::directory_iterator(path, ec)) {
        const std::string p = entry.path().string();
        if (entry.is_regular_file() && (IsImagePath(p) || IsVideoPath(p))) files.push_back(p);
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) {
        on_frame(FrameRef{path, 0, {}, path + ": directory holds no image or video files"});
        ok = false;
      }
      for (const std::string& f : files) EmitFile(f, on_frame, ok);
    } else if (!fs::exists(path, ec)) {
      on_frame(FrameRef{path, 0, {}, path + ": no such file or directory"});
      ok = false;
    } else {
      EmitFile(path, on_frame, ok);
    }
  }
  return ok;
}

}  // namespace mdock::io
