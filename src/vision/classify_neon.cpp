// SIMD kernel (NEON, aarch64) of the fast detector's classification; see mask_classify.hpp.
//
// RGB888/BGR888: vld3q_u8 deinterleaves 16 pixels into R, G and B; each channel c is
// tested against the other two, x and y, in 16-bit lanes exactly as Dominates does
// (32 c > qx x, 32 c > qy y and c >= min; q * 255 <= 128 * 255 fits), red first as
// ClassifyPixel orders them. RGB565 decodes 8 pixels in 16-bit lanes as
// DecodePixel does; YUYV 16 pixels through vld4_u8 in 32-bit lanes (BT.601 as YuvToRgb,
// clamped by two saturating narrows). The 16 lane masks become 16 bits by weights 1..128
// and vaddv_u8.
#include <arm_neon.h>

#include <cstring>

#include "mask_classify.hpp"

namespace mdock::vision {
namespace {

using classify_detail::ClampedMin;
using classify_detail::RowBytes;
using classify_detail::SimdCanUse;

// One colour's test: c over x by qx / 32, over y by qy / 32, c >= minimum.
struct DominanceLanes {
  uint16x8_t qx, qy;   // the pairs' ratio_q5 in every lane
  uint16x8_t minimum;  // clamped to [0, 256]
};

struct RuleLanes {
  DominanceLanes red, green;  // red over (green, blue), green over (red, blue)
  explicit RuleLanes(const ColourRule& rule)
      : red{vdupq_n_u16(static_cast<std::uint16_t>(rule.red_over_green_q5)),
            vdupq_n_u16(static_cast<std::uint16_t>(rule.red_over_blue_q5)),
            vdupq_n_u16(static_cast<std::uint16_t>(ClampedMin(rule.red_min)))},
        green{vdupq_n_u16(static_cast<std::uint16_t>(rule.green_over_red_q5)),
              vdupq_n_u16(static_cast<std::uint16_t>(rule.green_over_blue_q5)),
              vdupq_n_u16(static_cast<std::uint16_t>(ClampedMin(rule.green_min)))} {}
};

// Lanes where 32 c > qx x, 32 c > qy y and c >= minimum, in 16 bits.
inline uint16x8_t Dominates16(uint16x8_t c, uint16x8_t x, uint16x8_t y, const DominanceLanes& d) {
  const uint16x8_t c32 = vshlq_n_u16(c, 5);
  return vandq_u16(
      vandq_u16(vcgtq_u16(c32, vmulq_u16(x, d.qx)), vcgtq_u16(c32, vmulq_u16(y, d.qy))),
      vcgeq_u16(c, d.minimum));
}

// 16 lane masks (0xFF / 0) to 16 bits, lane i to bit i.
inline std::uint16_t MaskBits(uint8x16_t mask) {
  static const std::uint8_t kWeights[16] = {1, 2, 4, 8, 16, 32, 64, 128,
                                            1, 2, 4, 8, 16, 32, 64, 128};
  const uint8x16_t weighted = vandq_u8(mask, vld1q_u8(kWeights));
  return static_cast<std::uint16_t>(vaddv_u8(vget_low_u8(weighted)) |
                                    (vaddv_u8(vget_high_u8(weighted)) << 8));
}

// Red and green lane masks of 16 pixels given as R, G and B bytes.
inline void Classify16(uint8x16_t r, uint8x16_t g, uint8x16_t b, const RuleLanes& rule,
                       uint8x16_t* red, uint8x16_t* green) {
  auto half = [](uint8x8_t c, uint8x8_t x, uint8x8_t y, const DominanceLanes& d) {
    return vmovn_u16(Dominates16(vmovl_u8(c), vmovl_u8(x), vmovl_u8(y), d));
  };
  *red = vcombine_u8(half(vget_low_u8(r), vget_low_u8(g), vget_low_u8(b), rule.red),
                     half(vget_high_u8(r), vget_high_u8(g), vget_high_u8(b), rule.red));
  const uint8x16_t green_any =
      vcombine_u8(half(vget_low_u8(g), vget_low_u8(r), vget_low_u8(b), rule.green),
                  half(vget_high_u8(g), vget_high_u8(r), vget_high_u8(b), rule.green));
  *green = vbicq_u8(green_any, *red);
}

// One 64-pixel word of RGB888 (red_at 0) or BGR888 (red_at 2) from 192 bytes.
inline void RgbWord(const std::uint8_t* p, int red_at, const RuleLanes& rule, std::uint64_t* red,
                    std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int k = 0; k < 4; ++k) {
    const uint8x16x3_t px = vld3q_u8(p + 48 * k);
    uint8x16_t rm, gm;
    Classify16(px.val[red_at], px.val[1], px.val[2 - red_at], rule, &rm, &gm);
    rw |= static_cast<std::uint64_t>(MaskBits(rm)) << (16 * k);
    gw |= static_cast<std::uint64_t>(MaskBits(gm)) << (16 * k);
  }
  *red = rw;
  *green = gw;
}

// One 64-pixel word of RGB565 from 128 bytes.
inline void Rgb565Word(const std::uint8_t* p, const RuleLanes& rule, std::uint64_t* red,
                       std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int k = 0; k < 4; ++k) {
    uint8x16_t rm, gm;
    uint8x8_t halves_r[2], halves_g[2];
    for (int h = 0; h < 2; ++h) {
      std::uint16_t raw[8];
      std::memcpy(raw, p + 32 * k + 16 * h, 16);  // little-endian pixels
      const uint16x8_t x = vld1q_u16(raw);
      const uint16x8_t r5 = vshrq_n_u16(x, 11);
      const uint16x8_t g6 = vandq_u16(vshrq_n_u16(x, 5), vdupq_n_u16(63));
      const uint16x8_t b5 = vandq_u16(x, vdupq_n_u16(31));
      const uint16x8_t r = vorrq_u16(vshlq_n_u16(r5, 3), vshrq_n_u16(r5, 2));
      const uint16x8_t g = vorrq_u16(vshlq_n_u16(g6, 2), vshrq_n_u16(g6, 4));
      const uint16x8_t b = vorrq_u16(vshlq_n_u16(b5, 3), vshrq_n_u16(b5, 2));
      const uint16x8_t is_red = Dominates16(r, g, b, rule.red);
      const uint16x8_t is_green = vbicq_u16(Dominates16(g, r, b, rule.green), is_red);
      halves_r[h] = vmovn_u16(is_red);
      halves_g[h] = vmovn_u16(is_green);
    }
    rm = vcombine_u8(halves_r[0], halves_r[1]);
    gm = vcombine_u8(halves_g[0], halves_g[1]);
    rw |= static_cast<std::uint64_t>(MaskBits(rm)) << (16 * k);
    gw |= static_cast<std::uint64_t>(MaskBits(gm)) << (16 * k);
  }
  *red = rw;
  *green = gw;
}

// (y_term + chroma) >> 8 clamped to [0, 255], for 8 lanes as two halves.
inline uint8x8_t YuvChannel(int32x4_t y_lo, int32x4_t y_hi, int32x4_t c_lo, int32x4_t c_hi) {
  const int32x4_t lo = vshrq_n_s32(vaddq_s32(y_lo, c_lo), 8);
  const int32x4_t hi = vshrq_n_s32(vaddq_s32(y_hi, c_hi), 8);
  return vqmovn_u16(vcombine_u16(vqmovun_s32(lo), vqmovun_s32(hi)));
}

// One 64-pixel word of YUYV from 128 bytes: 16 pixels (8 pairs) a block.
inline void YuyvWord(const std::uint8_t* p, const RuleLanes& rule, std::uint64_t* red,
                     std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int k = 0; k < 4; ++k) {
    const uint8x8x4_t q = vld4_u8(p + 32 * k);  // Y0, U, Y1, V of 8 pairs
    const int16x8_t d = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(q.val[1])), vdupq_n_s16(128));
    const int16x8_t e = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(q.val[3])), vdupq_n_s16(128));
    const int32x4_t rv_lo = vmull_n_s16(vget_low_s16(e), 409);
    const int32x4_t rv_hi = vmull_n_s16(vget_high_s16(e), 409);
    const int32x4_t g_lo = vmlal_n_s16(vmull_n_s16(vget_low_s16(d), -100), vget_low_s16(e), -208);
    const int32x4_t g_hi = vmlal_n_s16(vmull_n_s16(vget_high_s16(d), -100), vget_high_s16(e), -208);
    const int32x4_t bu_lo = vmull_n_s16(vget_low_s16(d), 516);
    const int32x4_t bu_hi = vmull_n_s16(vget_high_s16(d), 516);
    uint8x8_t r[2], g[2], b[2];
    for (int odd = 0; odd < 2; ++odd) {
      const int16x8_t c =
          vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(q.val[odd ? 2 : 0])), vdupq_n_s16(16));
      const int32x4_t y_lo = vmlal_n_s16(vdupq_n_s32(128), vget_low_s16(c), 298);
      const int32x4_t y_hi = vmlal_n_s16(vdupq_n_s32(128), vget_high_s16(c), 298);
      r[odd] = YuvChannel(y_lo, y_hi, rv_lo, rv_hi);
      g[odd] = YuvChannel(y_lo, y_hi, g_lo, g_hi);
      b[odd] = YuvChannel(y_lo, y_hi, bu_lo, bu_hi);
    }
    // Pixel 2 i is pair i's Y0, pixel 2 i + 1 its Y1.
    auto in_order = [](uint8x8_t even, uint8x8_t odd) {
      const uint8x8x2_t z = vzip_u8(even, odd);
      return vcombine_u8(z.val[0], z.val[1]);
    };
    uint8x16_t rm, gm;
    Classify16(in_order(r[0], r[1]), in_order(g[0], g[1]), in_order(b[0], b[1]), rule, &rm, &gm);
    rw |= static_cast<std::uint64_t>(MaskBits(rm)) << (16 * k);
    gw |= static_cast<std::uint64_t>(MaskBits(gm)) << (16 * k);
  }
  *red = rw;
  *green = gw;
}

}  // namespace

void ClassifyRowNeon(const std::uint8_t* row, int width_px, PixelFormat format,
                     const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row) {
  if (!SimdCanUse(rule)) {
    ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
    return;
  }
  const RuleLanes lanes(rule);
  const int row_bytes = RowBytes(format, width_px);
  if (format == PixelFormat::kYuyv || format == PixelFormat::kRgb565) {  // 128 bytes a word
    const bool yuyv = format == PixelFormat::kYuyv;
    classify_detail::ForEachWordPadded<128, 16>(
        row, width_px, row_bytes, red_row, green_row,
        [&](const std::uint8_t* p, std::uint64_t* r, std::uint64_t* g) {
          if (yuyv) {
            YuyvWord(p, lanes, r, g);
          } else {
            Rgb565Word(p, lanes, r, g);
          }
        });
    return;
  }
  const int red_at = format == PixelFormat::kRgb888 ? 0 : 2;
  classify_detail::ForEachWordPadded<192, 16>(
      row, width_px, row_bytes, red_row, green_row,
      [&](const std::uint8_t* p, std::uint64_t* r, std::uint64_t* g) {
        RgbWord(p, red_at, lanes, r, g);
      });
}

}  // namespace mdock::vision
