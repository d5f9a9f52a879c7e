// A non-owning view of a camera frame in one of the formats small CMOS cameras deliver.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mdock::vision {

enum class PixelFormat : std::uint8_t {
  kRgb888,  // 3 bytes: R, G, B
  kBgr888,  // 3 bytes: B, G, R (OpenCV's default order)
  kRgb565,  // 2 bytes, little-endian: RRRRRGGG GGGBBBBB
  kYuyv,    // 4 bytes per 2 pixels: Y0 U Y1 V, BT.601 limited range
};

const char* ToString(PixelFormat format);
// The format ToString names ("rgb888", "bgr888", "rgb565", "yuyv"); false for another name.
bool PixelFormatFromString(const char* name, PixelFormat* format);

// Bytes per pixel, or per two pixels over two for YUYV (i.e. 2).
int BytesPerPixel(PixelFormat format);

enum class ImageViewError : std::uint8_t {
  kOk,
  kNullData,
  kNonPositiveSize,
  kTooLarge,  // beyond kMaxImageSidePx on a side
  kStrideTooSmall,
  kOddWidthForYuyv,  // YUYV packs pixel pairs
};

const char* ToString(ImageViewError error);

// Frames beyond this on a side are rejected as absurd, not processed.
inline constexpr int kMaxImageSidePx = 16384;

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  std::ptrdiff_t stride_bytes = 0;  // bytes from one row to the next
  PixelFormat format = PixelFormat::kRgb888;

  // A tightly packed view (stride = width * bytes per pixel).
  static ImageView Packed(const std::uint8_t* data, int width_px, int height_px,
                          PixelFormat format);

  ImageViewError Check() const;

  const std::uint8_t* Row(int v) const { return data + v * stride_bytes; }

  // The sub-rectangle [u0, u0 + w) x [v0, v0 + h). For YUYV, u0 and w must be even.
  // The caller keeps it inside the frame.
  ImageView Crop(int u0, int v0, int w, int h) const;
};

struct Rgb {
  std::uint8_t r, g, b;
};

namespace image_view_detail {
inline std::uint8_t Clamp255(int x) {
  return static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
}
// BT.601 limited range, the usual integer approximation.
inline Rgb YuvToRgb(int y, int u, int v) {
  const int c = y - 16;
  const int d = u - 128;
  const int e = v - 128;
  return Rgb{Clamp255((298 * c + 409 * e + 128) >> 8),
             Clamp255((298 * c - 100 * d - 208 * e + 128) >> 8),
             Clamp255((298 * c + 516 * d + 128) >> 8)};
}
}  // namespace image_view_detail

// Decodes pixel u of a row of the format to 8-bit RGB; this is the one definition of each
// format's colours, shared by every implementation so that they agree bit for bit. Inline:
// the border traces call it for a few pixels per point, where a call costs more than the
// read; a template for the loops that know their format (constexpr but for YUYV, so that
// tables can be built from it at compile time).
// (The AVX2 / AVX-512 kernel files must not call these: their copy of an inline function
// could stand in for the baseline one.)
template <PixelFormat kFormat>
constexpr Rgb DecodeRowPixel(const std::uint8_t* row, int u) {
  if constexpr (kFormat == PixelFormat::kRgb888) {
    const std::uint8_t* p = row + 3 * u;
    return Rgb{p[0], p[1], p[2]};
  } else if constexpr (kFormat == PixelFormat::kBgr888) {
    const std::uint8_t* p = row + 3 * u;
    return Rgb{p[2], p[1], p[0]};
  } else if constexpr (kFormat == PixelFormat::kRgb565) {
    const int x = row[2 * u] | (row[2 * u + 1] << 8);
    const int r5 = (x >> 11) & 31;
    const int g6 = (x >> 5) & 63;
    const int b5 = x & 31;
    return Rgb{static_cast<std::uint8_t>((r5 << 3) | (r5 >> 2)),
               static_cast<std::uint8_t>((g6 << 2) | (g6 >> 4)),
               static_cast<std::uint8_t>((b5 << 3) | (b5 >> 2))};
  } else {
    const std::uint8_t* pair = row + 4 * (u / 2);
    return image_view_detail::YuvToRgb(pair[(u & 1) ? 2 : 0], pair[1], pair[3]);
  }
}

inline Rgb DecodeRowPixel(const std::uint8_t* row, int u, PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb888: return DecodeRowPixel<PixelFormat::kRgb888>(row, u);
    case PixelFormat::kBgr888: return DecodeRowPixel<PixelFormat::kBgr888>(row, u);
    case PixelFormat::kRgb565: return DecodeRowPixel<PixelFormat::kRgb565>(row, u);
    case PixelFormat::kYuyv: return DecodeRowPixel<PixelFormat::kYuyv>(row, u);
  }
  return Rgb{0, 0, 0};
}

// Pixel (u, v) of a view.
inline Rgb DecodePixel(const ImageView& image, int u, int v) {
  return DecodeRowPixel(image.Row(v), u, image.format);
}

// Converts a whole frame to tightly packed RGB888 (dst holds width * height * 3 bytes).
void DecodeToRgb888(const ImageView& image, std::uint8_t* dst);

}  // namespace mdock::vision
