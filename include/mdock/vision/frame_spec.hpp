// "FORMAT:WxH" (e.g. rgb565:640x480): how raw frame files are described on a command line
// (mdock features --raw, mdock-detect --raw, the Cortex-M7 firmware).
#pragma once

#include <cstddef>
#include <string>

#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

struct FrameSpec {
  PixelFormat format = PixelFormat::kRgb565;
  int width_px = 0, height_px = 0;
  // Bytes of one packed frame.
  std::size_t FrameBytes() const {
    return static_cast<std::size_t>(width_px) * height_px * BytesPerPixel(format);
  }
};

// Parses spec into *out; on failure returns a one-line reason (and leaves *out alone),
// on success an empty string. The size must make a valid packed view (ImageView::Check).
std::string ParseFrameSpec(const char* spec, FrameSpec* out);

}  // namespace mdock::vision
