// The portable kernel: plain C++ for any core without one of the SIMD kernels (Cortex-M7,
// RISC-V). ClassifyPixel's red test becomes table lookups and one compare: red is the
// main component exactly when r >= max(min_over_green[g], min_over_blue[b]); the formats
// decode by DecodeRowPixel (RGB565) or five 256-entry tables (YUYV); RGB and BGR look
// their two other channels up as one 16-bit index (MakeRedPairOffsets). Per 64-pixel
// word straight into the red mask (FindCandidatesRedFirst tests green where needed), a
// pixel's bit added in from bit 8 of a sum: 6 operations a pixel for RGB and BGR on x86.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "mask_classify.hpp"

namespace mdock::vision {

namespace {
// The least c with c >= min and 32 c > q x; 256 when none. Monotone in c: bisect.
std::uint16_t LeastDominant(int x, int q, int min) {
  int lo = 0, hi = 256;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (Dominates(mid, x, q, 0, 0, min)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return static_cast<std::uint16_t>(lo);
}
}  // namespace

PortableRule MakePortableRule(const ColourRule& rule) {
  PortableRule t;
  for (int m = 0; m < 256; ++m) {
    t.min_over_green[m] = LeastDominant(m, rule.red_over_green_q5, rule.red_min);
    t.min_over_blue[m] = LeastDominant(m, rule.red_over_blue_q5, rule.red_min);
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

// Red, as bit 8 of r + (256 - least red) (at most 255 + 255): no compare and set.
inline std::uint64_t RedBit(const PortableRule& t, int r, int g, int b) {
  const int least = std::max(t.min_over_green[g], t.min_over_blue[b]);
  return static_cast<unsigned>(r + 256 - least) >> 8;
}
inline std::uint64_t RedBit(const PortableRule& t, const Rgb& c) {
  return RedBit(t, c.r, c.g, c.b);
}
// RGB and BGR: the two other channels' bytes as one 16-bit look-up (MakeRedPairOffsets).
inline std::uint64_t RedBitByPair(const std::uint8_t* pair_offsets, const std::uint8_t* pair,
                                  int r) {
  return static_cast<unsigned>(r + pair_offsets[pair[0] | pair[1] << 8]) >> 8;
}

// A word of 64 pixels, last pixel first: each step doubles the word and adds the pixel's
// bit (one shift-and-add, no variable shift).
template <class Pixel>
inline void ForEachRedWord(int width_px, std::uint64_t* red_row, Pixel red_bit) {
  const int words = (width_px + 63) / 64;
  for (int w = 0; w < words; ++w) {
    const int u0 = 64 * w;
    const int n = std::min(64, width_px - u0);
    std::uint64_t red = 0;
    if (n == 64) {
#pragma GCC unroll 16
      for (int i = 63; i >= 0; --i) red = red + red + red_bit(u0 + i);
    } else {  // the row's last word
      for (int i = n - 1; i >= 0; --i) red = red + red + red_bit(u0 + i);
    }
    red_row[w] = red;
  }
}

}  // namespace

std::vector<std::uint8_t> MakeRedPairOffsets(const PortableRule& t) {
  std::vector<std::uint8_t> offsets(2 * 65536);
  for (int hi = 0; hi < 256; ++hi) {
    for (int lo = 0; lo < 256; ++lo) {
      // The least red is in [1, 256]: 32 c > q * m needs c >= 1 even for m = 0.
      // RGB's pair is (G, B), BGR's (B, G).
      offsets[static_cast<std::size_t>(lo | hi << 8)] =
          static_cast<std::uint8_t>(256 - std::max(t.min_over_green[lo], t.min_over_blue[hi]));
      offsets[65536 + static_cast<std::size_t>(lo | hi << 8)] =
          static_cast<std::uint8_t>(256 - std::max(t.min_over_green[hi], t.min_over_blue[lo]));
    }
  }
  return offsets;
}

void ClassifyRowRedPortable(const std::uint8_t* row, int width_px, PixelFormat format,
                            const PortableRule& t, const std::uint8_t* pair_offsets,
                            std::uint64_t* red_row) {
  switch (format) {
    case PixelFormat::kRgb888:
      if (pair_offsets != nullptr) {
        ForEachRedWord(width_px, red_row, [&](int u) {
          const std::uint8_t* p = row + 3 * u;
          return RedBitByPair(pair_offsets, p + 1, p[0]);
        });
        return;
      }
      ForEachRedWord(width_px, red_row, [&](int u) {
        return RedBit(t, DecodeRowPixel<PixelFormat::kRgb888>(row, u));
      });
      return;
    case PixelFormat::kBgr888:
      if (pair_offsets != nullptr) {
        ForEachRedWord(width_px, red_row, [&](int u) {
          const std::uint8_t* p = row + 3 * u;
          return RedBitByPair(pair_offsets + 65536, p, p[2]);
        });
        return;
      }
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
