#include "mdock/vision/image_view.hpp"

#include <algorithm>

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

namespace {

std::uint8_t Clamp255(int x) { return static_cast<std::uint8_t>(std::clamp(x, 0, 255)); }

// BT.601 limited range, the usual integer approximation.
Rgb YuvToRgb(int y, int u, int v) {
  const int c = y - 16;
  const int d = u - 128;
  const int e = v - 128;
  return Rgb{Clamp255((298 * c + 409 * e + 128) >> 8),
             Clamp255((298 * c - 100 * d - 208 * e + 128) >> 8),
             Clamp255((298 * c + 516 * d + 128) >> 8)};
}

}  // namespace

Rgb DecodePixel(const ImageView& image, int u, int v) {
  const std::uint8_t* row = image.Row(v);
  switch (image.format) {
    case PixelFormat::kRgb888: {
      const std::uint8_t* p = row + 3 * u;
      return Rgb{p[0], p[1], p[2]};
    }
    case PixelFormat::kBgr888: {
      const std::uint8_t* p = row + 3 * u;
      return Rgb{p[2], p[1], p[0]};
    }
    case PixelFormat::kRgb565: {
      const int x = row[2 * u] | (row[2 * u + 1] << 8);
      const int r5 = (x >> 11) & 31;
      const int g6 = (x >> 5) & 63;
      const int b5 = x & 31;
      return Rgb{static_cast<std::uint8_t>((r5 << 3) | (r5 >> 2)),
                 static_cast<std::uint8_t>((g6 << 2) | (g6 >> 4)),
                 static_cast<std::uint8_t>((b5 << 3) | (b5 >> 2))};
    }
    case PixelFormat::kYuyv: {
      const std::uint8_t* pair = row + 4 * (u / 2);
      return YuvToRgb(pair[(u & 1) ? 2 : 0], pair[1], pair[3]);
    }
  }
  return Rgb{0, 0, 0};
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
