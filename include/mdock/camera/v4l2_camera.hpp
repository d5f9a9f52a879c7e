// A V4L2 camera read directly (linux/videodev2.h): memory-mapped streaming of YUYV or
// RGB565 frames, the formats small CMOS cameras deliver, with no OpenCV in between. What
// the robot-only build's child reads (mdock-child --camera /dev/video0).
#pragma once

#include <string>
#include <vector>

#include "mdock/camera/frame_source.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::camera {

struct V4l2Format {
  int width_px = 640;
  int height_px = 480;
  vision::PixelFormat format = vision::PixelFormat::kYuyv;  // kYuyv or kRgb565
  double rate_hz = 15.0;  // asked of the driver (VIDIOC_S_PARM); it may give another
};

class V4l2Camera : public ThreadedFrameSource {
 public:
  // Opens, sets the format and starts streaming. Throws std::runtime_error in one line
  // naming the device and what failed (not a capture device, no streaming, the format
  // refused or changed by the driver, ...).
  V4l2Camera(const std::string& device, const V4l2Format& format);
  ~V4l2Camera() override;

 private:
  struct Mapped {
    void* start = nullptr;
    std::size_t length = 0;
  };
  bool Capture(Frame& frame, std::string& end_reason) override;
  void Close();

  int fd_ = -1;
  V4l2Format format_;
  std::ptrdiff_t stride_bytes_ = 0;
  std::vector<Mapped> buffers_;
  bool streaming_ = false;
};

}  // namespace mdock::camera
