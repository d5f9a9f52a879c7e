// A file of raw camera frames, one after another with nothing between them (as
// `ffmpeg -f rawvideo` writes), of a size and pixel format given with it; played at a
// frame rate, like a camera. What a robot's camera delivers, replayed without a camera.
#pragma once

#include <cstdio>
#include <string>

#include "mdock/transport/frame_source.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::transport {

struct RawFrameFormat {
  int width_px = 640;
  int height_px = 480;
  vision::PixelFormat format = vision::PixelFormat::kYuyv;
  std::size_t frame_bytes() const;
};

class RawFrameFile : public ThreadedFrameSource {
 public:
  // Throws std::runtime_error naming the file when it cannot be read, is empty, or is not a
  // whole number of frames of this format.
  RawFrameFile(const std::string& path, const RawFrameFormat& format, double rate_hz);
  ~RawFrameFile() override;
  std::size_t frame_count() const { return frame_count_; }

 private:
  bool Capture(Frame& frame, std::string& end_reason) override;

  std::FILE* file_ = nullptr;
  RawFrameFormat format_;
  std::size_t frame_count_ = 0;
  std::size_t frames_read_ = 0;
};

}  // namespace mdock::transport
