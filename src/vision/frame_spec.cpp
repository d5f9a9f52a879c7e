#include "mdock/vision/frame_spec.hpp"

#include <cstdlib>
#include <cstring>

namespace mdock::vision {

std::string ParseFrameSpec(const char* spec, FrameSpec* out) {
  const std::string bad =
      std::string("expected FORMAT:WxH (e.g. rgb565:640x480), got '") + spec + "'";
  const char* colon = std::strchr(spec, ':');
  if (colon == nullptr) return bad;
  FrameSpec f;
  const std::string name(spec, colon);
  if (!PixelFormatFromString(name.c_str(), &f.format)) {
    return "'" + name + "' is not rgb888, bgr888, rgb565 or yuyv";
  }
  char* end = nullptr;
  const long w = std::strtol(colon + 1, &end, 10);
  if (end == colon + 1 || *end != 'x') return bad;
  const char* h_begin = end + 1;
  const long h = std::strtol(h_begin, &end, 10);
  if (end == h_begin || *end != '\0') return bad;
  if (w < 1 || h < 1 || w > kMaxImageSidePx || h > kMaxImageSidePx) {
    return std::string(spec) + ": width and height must be within [1, " +
           std::to_string(kMaxImageSidePx) + "]";
  }
  f.width_px = static_cast<int>(w);
  f.height_px = static_cast<int>(h);
  static const std::uint8_t kProbe = 0;
  const ImageViewError e = ImageView::Packed(&kProbe, f.width_px, f.height_px, f.format).Check();
  if (e != ImageViewError::kOk) return std::string(spec) + ": " + ToString(e);
  *out = f;
  return "";
}

}  // namespace mdock::vision
