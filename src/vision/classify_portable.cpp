// The portable kernel: plain C++ for any core without one of the SIMD kernels (Cortex-M7,
// RISC-V). ClassifyPixel's red test becomes one table lookup and one compare: red is the
// main component over the larger m of green and blue exactly when r >= min_main[m]; the
// formats decode by DecodeRowPixel (RGB, RGB565) or five 256-entry tables (YUYV), per
// 64-pixel word straight into the red mask (FindCandidatesRedFirst tests green where needed).
#include <algorithm>

#include "mask_classify.hpp"

namespace mdock::vision {

PortableRule MakePortableRule(const ColourRule& rule) {
  PortableRule t;
  for (int m = 0; m < 256; ++m) {
    // Dominates(c, m) is monotone in c (both of its terms grow with c): bisect for the
    // first c that passes; 256 when none does.
    int lo = 0, hi = 256;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (Dominates(mid, m, rule)) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    t.min_main[m] = static_cast<std::uint16_t>(lo);
  }
  return t;
}

namespace {

// BT.601 limited range as image_view_detail::YuvToRgb computes it, its terms tabulated:
// R = (y_term[y] + v_red[v]) >> 8, G = (y_term[y] + u_green[u] + v_green[v]) >> 8,
// B = (y_term[y] + u_blue[u]) >> 8, each clamped to [0, 255].
struct YuvTerms {
  int y_term[256], v_red[256], u_green[256], v_green[256], u_blue[256];
  YuvTerms() {
    for (int x = 0; x < 256; ++x) {
      y_term[x] = 298 * (x - 16) + 128;
      v_red[x] = 409 * (x - 128);
      u_green[x] = -100 * (x - 128);
      v_green[x] = -208 * (x - 128);
      u_blue[x] = 516 * (x - 128);
    }
  }
};

const YuvTerms& Yuv() {
  static const YuvTerms terms;
  return terms;
}

using image_view_detail::Clamp255;

// Red only: bit i of the word for one pixel.
inline std::uint64_t RedBit(const PortableRule& t, int r, int g, int b) {
  return r >= t.min_main[g > b ? g : b];
}
inline std::uint64_t RedBit(const PortableRule& t, const Rgb& c) {
  return RedBit(t, c.r, c.g, c.b);
}

// A whole word eight pixels at a time, each eight into a byte by constant shifts (the
// variable shift of a bit a pixel costs more on most cores); the last word pixel by pixel.
template <class Pixel>
inline void ForEachRedWord(int width_px, std::uint64_t* red_row, Pixel red_bit) {
  const int words = (width_px + 63) / 64;
  for (int w = 0; w < words; ++w) {
    const int u0 = 64 * w;
    const int n = std::min(64, width_px - u0);
    std::uint64_t red = 0;
    if (n == 64) {
      for (int k = 0; k < 64; k += 8) {
        unsigned byte = 0;
        for (int j = 0; j < 8; ++j) byte |= static_cast<unsigned>(red_bit(u0 + k + j)) << j;
        red |= static_cast<std::uint64_t>(byte) << k;
      }
    } else {
      for (int i = 0; i < n; ++i) red |= red_bit(u0 + i) << i;
    }
    red_row[w] = red;
  }
}

}  // namespace

void ClassifyRowRedPortable(const std::uint8_t* row, int width_px, PixelFormat format,
                            const PortableRule& t, std::uint64_t* red_row) {
  switch (format) {
    case PixelFormat::kRgb888:
      ForEachRedWord(width_px, red_row, [&](int u) {
        return RedBit(t, DecodeRowPixel<PixelFormat::kRgb888>(row, u));
      });
      return;
    case PixelFormat::kBgr888:
      ForEachRedWord(width_px, red_row, [&](int u) {
        return RedBit(t, DecodeRowPixel<PixelFormat::kBgr888>(row, u));
      });
      return;
    case PixelFormat::kRgb565:
      ForEachRedWord(width_px, red_row, [&](int u) {
        return RedBit(t, DecodeRowPixel<PixelFormat::kRgb565>(row, u));
      });
      return;
    case PixelFormat::kYuyv: {
      const YuvTerms& k = Yuv();
      ForEachRedWord(width_px, red_row, [&](int u) {
        const std::uint8_t* pair = row + 4 * (u >> 1);
        const int y = k.y_term[pair[(u & 1) ? 2 : 0]];
        return RedBit(t, Clamp255((y + k.v_red[pair[3]]) >> 8),
                      Clamp255((y + k.u_green[pair[1]] + k.v_green[pair[3]]) >> 8),
                      Clamp255((y + k.u_blue[pair[1]]) >> 8));
      });
      return;
    }
  }
}

}  // namespace mdock::vision
