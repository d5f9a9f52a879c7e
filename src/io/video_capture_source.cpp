#include "mdock/io/video_capture_source.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace mdock::io {

std::unique_ptr<VideoCaptureSource> VideoCaptureSource::Open(const std::string& spec,
                                                             double fallback_rate_hz,
                                                             std::string* error) {
  const bool is_index = !spec.empty() && std::all_of(spec.begin(), spec.end(), ::isdigit);
  const bool is_device = is_index || spec.rfind("/dev/", 0) == 0;
  if (is_index && (spec.size() > 4 || std::stoi(spec) > 1023)) {
    *error = "--camera " + spec + ": a device number must be in [0, 1023]";
    return nullptr;
  }
  std::unique_ptr<VideoCaptureSource> source(new VideoCaptureSource(spec));
  if (is_index ? !source->capture_.open(std::stoi(spec), cv::CAP_V4L2)
               : !source->capture_.open(spec)) {
    *error =
        "--camera " + spec + ": cannot open (not a V4L2 device or a video file OpenCV can read)";
    return nullptr;
  }
  // A file that opens but gives no frame (a still image, text, a broken video) is refused
  // now, not found out once the robot runs; its first frame is kept for the first Capture.
  if (!is_device) {
    if (!source->capture_.read(source->reading_) || source->reading_.empty()) {
      *error =
          "--camera " + spec + ": no frame could be read from it (not a video OpenCV can decode)";
      return nullptr;
    }
    source->first_read_ = true;
  }
  // A file plays at its own rate (as the camera recorded it); a device paces itself.
  const double fps = source->capture_.get(cv::CAP_PROP_FPS);
  source->Start(is_device ? 0.0 : 1.0 / (fps > 0 && fps < 1000 ? fps : fallback_rate_hz));
  return source;
}

VideoCaptureSource::~VideoCaptureSource() { Stop(); }

bool VideoCaptureSource::Capture(Frame& frame, std::string& end_reason) {
  const bool have_first = first_read_;
  first_read_ = false;
  if (!have_first && (!capture_.read(reading_) || reading_.empty())) {
    end_reason = "no more frames";
    return false;
  }
  const std::size_t row_bytes = reading_.cols * reading_.elemSize();
  frame.bytes.resize(row_bytes * static_cast<std::size_t>(reading_.rows));
  for (int v = 0; v < reading_.rows; ++v) {
    std::memcpy(frame.bytes.data() + row_bytes * static_cast<std::size_t>(v), reading_.ptr(v),
                row_bytes);
  }
  frame.view = vision::ImageView::Packed(frame.bytes.data(), reading_.cols, reading_.rows,
                                         vision::PixelFormat::kBgr888);
  return true;
}

}  // namespace mdock::io
