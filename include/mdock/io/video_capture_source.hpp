// OpenCV's VideoCapture as the child's camera (the full tool's `mdock child --camera`): a
// V4L2 device by number or /dev/videoN, or a video file played at its own frame rate.
#pragma once

#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "mdock/camera/frame_source.hpp"

namespace mdock::io {

class VideoCaptureSource : public camera::ThreadedFrameSource {
 public:
  // Null, and *error one line naming the option, when it cannot be opened.
  static std::unique_ptr<VideoCaptureSource> Open(const std::string& spec, double fallback_rate_hz,
                                                  std::string* error);
  ~VideoCaptureSource() override;

 private:
  explicit VideoCaptureSource(const std::string& spec) : ThreadedFrameSource(spec) {}
  bool Capture(Frame& frame, std::string& end_reason) override;

  cv::VideoCapture capture_;
  cv::Mat reading_;
  bool first_read_ = false;  // a file's first frame, read at Open to prove it decodes
};

}  // namespace mdock::io
