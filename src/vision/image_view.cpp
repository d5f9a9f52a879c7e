#include "mdock/vision/image_view.hpp"

#include <cstring>
#include <initializer_list>

namespace mdock::vision {

const char* ToString(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb888: return "rgb888";
    case PixelFormat::kBgr888: return "bgr888";
    case PixelFormat::kRgb565: return "rgb565";
    case PixelFormat::kYuyv: return "yuyv";
  }
  return "unknown";
}

bool PixelFormatFromString(const char* name, PixelFormat* format) {
  for (PixelFormat f :
       {PixelFormat::kRgb888, PixelFormat::kBgr888, PixelFormat::kRgb565, PixelFormat::kYuyv}) {
    if (std::strcmp(name, ToString(f)) == 0) {
      *format = f;
      return true;
    }
  }
  return false;
}

int BytesPerPixel(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb888:
    case PixelFormat::kBgr888: return 3;
    case PixelFormat::kRgb565:
    case PixelFormat::kYuyv: return 2;
  }
  return 0;
}

const char* ToString(ImageViewError error) {
  switch (error) {
    case ImageViewError::kOk: return "ok";
    case ImageViewError::kNullData: return "no pixel data";
    case ImageViewError::kNonPositiveSize: return "width or height is not positive";
    case ImageViewError::kTooLarge: return "width or height exceeds 16384 px";
    case ImageViewError::kStrideTooSmall: return "row stride is smaller than a row";
    case ImageViewError::kOddWidthForYuyv: return "YUYV needs an even width";
  }
  return "unknown";
}

ImageView ImageView::Packed(const std::uint8_t* data, int width_px, int height_px,
                            PixelFormat format) {
  ImageView view;
  view.data = data;
  view.width_px = width_px;
  view.height_px = height_px;
  view.stride_bytes = static_cast<std::ptrdiff_t>(width_px) * BytesPerPixel(format);
  view.format = format;
  return view;
}

ImageViewError ImageView::Check() const {
  if (data == nullptr) return ImageViewError::kNullData;
  if (width_px <= 0 || height_px <= 0) return ImageViewError::kNonPositiveSize;
  if (width_px > kMaxImageSidePx || height_px > kMaxImageSidePx) return ImageViewError::kTooLarge;
  if (stride_bytes < static_cast<std::ptrdiff_t>(width_px) * BytesPerPixel(format)) {
    return ImageViewError::kStrideTooSmall;
  }
  if (format == PixelFormat::kYuyv && width_px % 2 != 0) return ImageViewError::kOddWidthForYuyv;
  return ImageViewError::kOk;
}

ImageView ImageView::Crop(int u0, int v0, int w, int h) const {
  ImageView view = *this;
  view.data = data + v0 * stride_bytes + static_cast<std::ptrdiff_t>(u0) * BytesPerPixel(format);
  view.width_px = w;
  view.height_px = h;
  return view;
}

void DecodeToRgb888(const ImageView& image, std::uint8_t* dst) {
  for (int v = 0; v < image.height_px; ++v) {
    for (int u = 0; u < image.width_px; ++u) {
      const Rgb c = DecodePixel(image, u, v);
      *dst++ = c.r;
      *dst++ = c.g;
      *dst++ = c.b;
    }
  }
}

}  // namespace mdock::vision
