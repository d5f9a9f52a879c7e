// A file of raw camera frames, one after another with nothing between them (as
// `ffmpeg -f rawvideo` writes), of a size and pixel format given with it: what a robot's
// camera delivers, kept. RawFrameReader reads it frame by frame (`mdock features --frames`);
// RawFrameFile plays it at a frame rate, as a camera (`mdock-child --frames`).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "mdock/camera/frame_source.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::camera {

struct RawFrameFormat {
  int width_px = 640;
  int height_px = 480;
  vision::PixelFormat format = vision::PixelFormat::kYuyv;
  std::size_t frame_bytes() const;
};

class RawFrameReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be read, is empty, or is not a
  // whole number of frames of this format.
  RawFrameReader(const std::string& path, const RawFrameFormat& format);
  ~RawFrameReader();
  RawFrameReader(const RawFrameReader&) = delete;
  RawFrameReader& operator=(const RawFrameReader&) = delete;

  // The next frame into bytes (resized to a frame) and *view over them; false at the end.
  bool Next(std::vector<std::uint8_t>& bytes, vision::ImageView* view);
  std::size_t frame_count() const { return frame_count_; }
  std::size_t frames_read() const { return frames_read_; }

 private:
  std::FILE* file_ = nullptr;
  RawFrameFormat format_;
  std::size_t frame_count_ = 0;
  std::size_t frames_read_ = 0;
};

class RawFrameFile : public ThreadedFrameSource {
 public:
  // As RawFrameReader; rate_hz > 0 paces the frames.
  RawFrameFile(const std::string& path, const RawFrameFormat& format, double rate_hz);
  ~RawFrameFile() override;
  std::size_t frame_count() const { return reader_.frame_count(); }

 private:
  bool Capture(Frame& frame, std::string& end_reason) override;

  RawFrameReader reader_;
};

}  // namespace mdock::camera
