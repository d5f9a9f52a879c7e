#include "mdock/sim/video_recorder.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace mdock::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxFrameSidePx = 8192;

struct Encoder {
  const char* fourcc;
  int api;  // cv::VideoCaptureAPIs
};

int FourCc(const char* code) { return cv::VideoWriter::fourcc(code[0], code[1], code[2], code[3]); }

std::string LowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Encoders to try for an extension, best first. H.264 files are a fraction of the size of
// MPEG-4 part 2 ones and play in browsers; 'mp4v' is there for builds without libx264.
// OpenCV's own MJPEG writer needs no FFmpeg at all.
std::vector<Encoder> EncodersFor(const std::string& ext) {
  if (ext == ".mp4") return {{"avc1", cv::CAP_FFMPEG}, {"mp4v", cv::CAP_FFMPEG}};
  if (ext == ".avi") return {{"MJPG", cv::CAP_FFMPEG}, {"MJPG", cv::CAP_OPENCV_MJPEG}};
  return {};
}

cv::Mat AsBgr(const cv::Mat& image) {
  if (image.type() == CV_8UC3) return image;
  cv::Mat bgr;
  if (image.type() == CV_8UC1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    image.convertTo(bgr, CV_8U);
    if (bgr.channels() == 1) cv::cvtColor(bgr, bgr, cv::COLOR_GRAY2BGR);
  }
  return bgr;
}

cv::Mat ResizeTo(const cv::Mat& image, cv::Size size_px) {
  if (image.size() == size_px) return image;
  cv::Mat out;
  const bool shrinking = size_px.area() < image.size().area();
  cv::resize(image, out, size_px, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

int ScaledWidth(cv::Size image_px, int height_px) {
  return std::max(1, static_cast<int>(std::lround(static_cast<double>(image_px.width) * height_px /
                                                  image_px.height)));
}

}  // namespace

cv::Size SideBySideFrameSize(cv::Size camera_px, cv::Size topdown_px, int caption_strip_px) {
  const int height_px = std::max(camera_px.height, 1);
  const int topdown_w = topdown_px.height > 0 ? ScaledWidth(topdown_px, height_px) : 0;
  int width = std::max(camera_px.width, 0) + topdown_w;
  int height = height_px + std::max(caption_strip_px, 0);
  width += width % 2;
  height += height % 2;
  return {width, height};
}

cv::Mat ComposeSideBySide(const cv::Mat& camera_bgr, const cv::Mat& topdown_bgr, cv::Size frame_px,
                          int caption_strip_px, const std::string& caption) {
  cv::Mat frame(frame_px, CV_8UC3, cv::Scalar(0, 0, 0));
  const int strip_px = std::clamp(caption_strip_px, 0, frame_px.height - 1);
  const int content_h = frame_px.height - strip_px;

  const cv::Mat left = AsBgr(camera_bgr);
  const cv::Mat right = AsBgr(topdown_bgr);
  int height_px = content_h;
  int left_w = left.empty() ? 0 : ScaledWidth(left.size(), height_px);
  int right_w = right.empty() ? 0 : ScaledWidth(right.size(), height_px);
  if (left_w + right_w > frame_px.width) {
    // Too wide for the frame at full height: shrink both alike.
    const double k = static_cast<double>(frame_px.width) / (left_w + right_w);
    height_px = std::max(1, static_cast<int>(std::floor(height_px * k)));
    left_w = left.empty() ? 0 : std::min(ScaledWidth(left.size(), height_px), frame_px.width);
    right_w =
        right.empty() ? 0 : std::min(ScaledWidth(right.size(), height_px), frame_px.width - left_w);
  }
  const int x0 = (frame_px.width - left_w - right_w) / 2;
  const int y0 = (content_h - height_px) / 2;
  if (left_w > 0) {
    ResizeTo(left, {left_w, height_px}).copyTo(frame(cv::Rect(x0, y0, left_w, height_px)));
  }
  if (right_w > 0) {
    ResizeTo(right, {right_w, height_px})
        .copyTo(frame(cv::Rect(x0 + left_w, y0, right_w, height_px)));
  }

  if (strip_px > 0) {
    frame(cv::Rect(0, content_h, frame_px.width, strip_px)).setTo(cv::Scalar(40, 40, 40));
    if (!caption.empty()) {
      const double scale = std::clamp(strip_px / 40.0, 0.35, 1.0);
      int baseline = 0;
      const cv::Size text = cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
      cv::putText(frame, caption, {8, content_h + (strip_px + text.height) / 2},
                  cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(240, 240, 240), 1, cv::LINE_AA);
    }
  }
  return frame;
}

VideoRecorder::~VideoRecorder() { Close(); }

bool VideoRecorder::Open(const std::string& path, double fps, cv::Size frame_px,
                         int caption_strip_px) {
  Close();
  path_ = path;
  codec_.clear();
  error_.clear();
  frames_written_ = 0;
  const auto fail = [&](const std::string& why) {
    error_ = path + ": " + why;
    return false;
  };

  const std::string ext = LowerExtension(path);
  const std::vector<Encoder> encoders = EncodersFor(ext);
  if (encoders.empty()) {
    return fail("unsupported video extension '" + ext + "' (use .mp4 or .avi)");
  }
  if (!(fps > 0.0 && fps <= 1000.0)) return fail("frame rate must be in (0, 1000] fps");
  if (frame_px.width <= 0 || frame_px.height <= 0 || frame_px.width > kMaxFrameSidePx ||
      frame_px.height > kMaxFrameSidePx) {
    return fail("frame size " + std::to_string(frame_px.width) + "x" +
                std::to_string(frame_px.height) + " must be in 1.." +
                std::to_string(kMaxFrameSidePx));
  }
  if (frame_px.width % 2 != 0 || frame_px.height % 2 != 0) {
    return fail("frame size " + std::to_string(frame_px.width) + "x" +
                std::to_string(frame_px.height) + " must have even sides");
  }
  if (caption_strip_px < 0 || caption_strip_px >= frame_px.height / 2) {
    return fail("caption strip must be in [0, half the frame height)");
  }

  // OpenCV's writers only say "not opened"; check the directory and create the file
  // ourselves first so that the usual mistakes get their real reason.
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    return fail(fs::exists(parent, ec) ? "'" + parent.string() + "' is not a directory"
                                       : "directory '" + parent.string() + "' does not exist");
  }
  {
    std::ofstream probe(path, std::ios::binary | std::ios::trunc);
    if (!probe) return fail(std::string("cannot create the file: ") + std::strerror(errno));
  }

  std::string tried;
  for (const Encoder& e : encoders) {
    if (writer_.open(path, e.api, FourCc(e.fourcc), fps, frame_px, true)) {
      codec_ = e.fourcc;
      frame_px_ = frame_px;
      caption_strip_px_ = caption_strip_px;
      return true;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(e.fourcc);
  }
  fs::remove(path, ec);
  return fail("no video encoder available for " + ext + " in this OpenCV build (tried " + tried +
              ")");
}

bool VideoRecorder::Write(const cv::Mat& camera_bgr, const cv::Mat& topdown_bgr,
                          const std::string& caption) {
  if (!writer_.isOpened()) {
    error_ = (path_.empty() ? std::string("video") : path_) + ": not open";
    return false;
  }
  if (camera_bgr.empty() && topdown_bgr.empty()) {
    error_ = path_ + ": frame " + std::to_string(frames_written_) + ": both images are empty";
    return false;
  }
  writer_.write(ComposeSideBySide(camera_bgr, topdown_bgr, frame_px_, caption_strip_px_, caption));
  ++frames_written_;
  return true;
}

void VideoRecorder::Close() {
  if (writer_.isOpened()) writer_.release();
}

}  // namespace mdock::sim
