// SIMD kernel (avx2) of the fast detector's classification; see mask_classify.hpp.
//
// RGB888/BGR888, 32 pixels (96 bytes) a block: three loads, vperm2i128 so that each
// 128-bit lane holds 48 consecutive bytes (16 pixels), then three pshufb and two ors a
// channel deinterleave in pixel order. Bytes classify as in the SSE2 kernel: c dominates
// x and y iff c > max(T(qx, x), T(qy, y), min - 1), T(q, x) = min(255, floor(q x / 32))
// from mulhi_epu16 on the even and odd bytes.
// RGB565 and YUYV decode in 16-bit lanes, as in the SSE2 kernel.
#include <immintrin.h>

#include "mask_classify.hpp"

namespace mdock::vision {
namespace {

using classify_detail::ClampedMin;
using classify_detail::RowBytes;

inline __m256i Load(const std::uint8_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

inline __m256i Set16(int x) { return _mm256_set1_epi16(static_cast<short>(x)); }

// ---- RGB888 / BGR888 ----

// kShuffle[o][j]: pshufb control taking byte 3 k + o of a lane's 48 bytes to byte k
// when it lies in the lane's j-th 16 bytes (else zero), repeated for both lanes.
struct alignas(32) Shuffles {
  std::uint8_t s[3][3][32];
};

constexpr Shuffles MakeShuffles() {
  Shuffles t{};
  for (int o = 0; o < 3; ++o) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 32; ++i) {
        const int src = 3 * (i & 15) + o - 16 * j;
        t.s[o][j][i] = src >= 0 && src < 16 ? static_cast<std::uint8_t>(src) : 0x80;
      }
    }
  }
  return t;
}

constexpr Shuffles kShuffles = MakeShuffles();

inline __m256i MinMinusOne8(int min_intensity) {
  const int mi = ClampedMin(min_intensity);
  return _mm256_set1_epi8(static_cast<char>(mi > 0 ? mi - 1 : 0));
}

struct Rule8 {
  __m256i s[3][3];
  __m256i q8_rg, q8_rb, q8_gr, q8_gb;  // the pairs' ratio_q5 * 8 in u16 lanes
  __m256i mi8_red, mi8_grn, hi_byte, c255;
  explicit Rule8(const ColourRule& rule) {
    for (int o = 0; o < 3; ++o) {
      for (int j = 0; j < 3; ++j) {
        s[o][j] = _mm256_load_si256(reinterpret_cast<const __m256i*>(kShuffles.s[o][j]));
      }
    }
    q8_rg = Set16(rule.red_over_green_q5 * 8);
    q8_rb = Set16(rule.red_over_blue_q5 * 8);
    q8_gr = Set16(rule.green_over_red_q5 * 8);
    q8_gb = Set16(rule.green_over_blue_q5 * 8);
    mi8_red = MinMinusOne8(rule.red_min);
    mi8_grn = MinMinusOne8(rule.green_min);
    hi_byte = Set16(0xFF00);
    c255 = Set16(255);
  }
};

inline __m256i Channel(__m256i x0, __m256i x1, __m256i x2, const __m256i* s) {
  return _mm256_or_si256(
      _mm256_or_si256(_mm256_shuffle_epi8(x0, s[0]), _mm256_shuffle_epi8(x1, s[1])),
      _mm256_shuffle_epi8(x2, s[2]));
}

// min(255, floor(q x / 32)) in bytes, q8 = q * 8 in u16 lanes.
inline __m256i Threshold8(__m256i x, __m256i q8, const Rule8& k) {
  const __m256i t_even = _mm256_mulhi_epu16(_mm256_slli_epi16(x, 8), q8);
  const __m256i t_odd = _mm256_mulhi_epu16(_mm256_and_si256(x, k.hi_byte), q8);
  return _mm256_or_si256(_mm256_min_epi16(t_even, k.c255),
                         _mm256_slli_epi16(_mm256_min_epi16(t_odd, k.c255), 8));
}

// Movemask of the pixels where c does NOT dominate x (by qx) and y (by qy).
inline std::uint32_t NotDominant8(__m256i c, __m256i x, __m256i qx, __m256i y, __m256i qy,
                                  __m256i mi8, const Rule8& k) {
  const __m256i t =
      _mm256_max_epu8(_mm256_max_epu8(Threshold8(x, qx, k), Threshold8(y, qy, k)), mi8);
  return static_cast<std::uint32_t>(
      _mm256_movemask_epi8(_mm256_cmpeq_epi8(_mm256_max_epu8(c, t), t)));  // c <= t
}

// 64 pixels (192 bytes) from p.
template <int kR, int kB>
inline void WordRgb(const std::uint8_t* p, const Rule8& k, std::uint64_t* red,
                    std::uint64_t* green) {
  std::uint64_t not_red = 0, not_green = 0;
  for (int blk = 0; blk < 2; ++blk) {
    const std::uint8_t* b = p + 96 * blk;
    const __m256i a0 = Load(b), a1 = Load(b + 32), a2 = Load(b + 64);
    const __m256i x0 = _mm256_permute2x128_si256(a0, a1, 0x30);  // bytes 0-15 | 48-63
    const __m256i x1 = _mm256_permute2x128_si256(a0, a2, 0x21);  // 16-31 | 64-79
    const __m256i x2 = _mm256_permute2x128_si256(a1, a2, 0x30);  // 32-47 | 80-95
    const __m256i r = Channel(x0, x1, x2, k.s[kR]);
    const __m256i g = Channel(x0, x1, x2, k.s[1]);
    const __m256i bl = Channel(x0, x1, x2, k.s[kB]);
    not_red |= static_cast<std::uint64_t>(NotDominant8(r, g, k.q8_rg, bl, k.q8_rb, k.mi8_red, k))
               << (32 * blk);
    not_green |= static_cast<std::uint64_t>(NotDominant8(g, r, k.q8_gr, bl, k.q8_gb, k.mi8_grn, k))
                 << (32 * blk);
  }
  *red = ~not_red;
  *green = ~not_green;
}

template <int kR, int kB>
void RowRgb(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
            std::uint64_t* green_row) {
  const Rule8 k(rule);
  classify_detail::ForEachWordPadded<192, 32>(
      row, width_px, RowBytes(PixelFormat::kRgb888, width_px), red_row, green_row,
      [&](const std::uint8_t* p, std::uint64_t* r, std::uint64_t* g) {
        WordRgb<kR, kB>(p, k, r, g);
      });
}

// ---- 16-bit lanes: RGB565 and YUYV ----

struct Rule16 {
  __m256i q_rg, q_rb, q_gr, q_gb;  // the pairs' ratio_q5
  __m256i mi16_red, mi16_grn;      // 32 * min - 1
  explicit Rule16(const ColourRule& rule)
      : q_rg(Set16(rule.red_over_green_q5)),
        q_rb(Set16(rule.red_over_blue_q5)),
        q_gr(Set16(rule.green_over_red_q5)),
        q_gb(Set16(rule.green_over_blue_q5)),
        mi16_red(Set16(32 * ClampedMin(rule.red_min) - 1)),
        mi16_grn(Set16(32 * ClampedMin(rule.green_min) - 1)) {}
};

// 0xFFFF where 32 c > max(qx x, qy y, 32 min - 1).
inline __m256i Dominant16(__m256i c, __m256i x, __m256i qx, __m256i y, __m256i qy, __m256i mi16) {
  return _mm256_cmpgt_epi16(
      _mm256_slli_epi16(c, 5),
      _mm256_max_epi16(_mm256_max_epi16(_mm256_mullo_epi16(x, qx), _mm256_mullo_epi16(y, qy)),
                       mi16));
}

inline void Classify16(__m256i r, __m256i g, __m256i b, const Rule16& k, __m256i& red,
                       __m256i& green) {
  red = Dominant16(r, g, k.q_rg, b, k.q_rb, k.mi16_red);
  green = Dominant16(g, r, k.q_gr, b, k.q_gb, k.mi16_grn);
}

inline void Decode565(__m256i x, __m256i& r, __m256i& g, __m256i& b) {
  r = _mm256_mulhi_epu16(_mm256_and_si256(x, Set16(0xF800)), Set16(264));
  g = _mm256_mulhi_epu16(_mm256_and_si256(x, Set16(0x07E0)), Set16(8320));
  b = _mm256_mulhi_epu16(_mm256_slli_epi16(x, 11), Set16(264));
}

inline __m256i Clamp255(__m256i x) {
  return _mm256_min_epi16(_mm256_max_epi16(x, _mm256_setzero_si256()), Set16(255));
}

// See classify_sse2.cpp for the 16-bit form of DecodePixel's BT.601.
inline void DecodeYuyv(__m256i x, __m256i& r, __m256i& g, __m256i& b) {
  const __m256i y = _mm256_and_si256(x, Set16(0x00FF));
  const __m256i uv = _mm256_srli_epi16(x, 8);
  const __m256i u = _mm256_shufflehi_epi16(_mm256_shufflelo_epi16(uv, _MM_SHUFFLE(2, 2, 0, 0)),
                                           _MM_SHUFFLE(2, 2, 0, 0));
  const __m256i v = _mm256_shufflehi_epi16(_mm256_shufflelo_epi16(uv, _MM_SHUFFLE(3, 3, 1, 1)),
                                           _MM_SHUFFLE(3, 3, 1, 1));
  const __m256i c = _mm256_sub_epi16(y, Set16(16));
  const __m256i d = _mm256_sub_epi16(u, Set16(128));
  const __m256i e = _mm256_sub_epi16(v, Set16(128));
  const __m256i k = _mm256_add_epi16(_mm256_mullo_epi16(c, Set16(42)), Set16(128));
  const __m256i r_lo = _mm256_srai_epi16(_mm256_add_epi16(k, _mm256_mullo_epi16(e, Set16(153))), 8);
  const __m256i g_lo =
      _mm256_srai_epi16(_mm256_add_epi16(_mm256_sub_epi16(k, _mm256_mullo_epi16(d, Set16(100))),
                                         _mm256_mullo_epi16(e, Set16(48))),
                        8);
  const __m256i b_lo = _mm256_srai_epi16(_mm256_add_epi16(k, _mm256_slli_epi16(d, 2)), 8);
  r = Clamp255(_mm256_add_epi16(_mm256_add_epi16(c, e), r_lo));
  g = Clamp255(_mm256_add_epi16(_mm256_sub_epi16(c, e), g_lo));
  b = Clamp255(_mm256_add_epi16(_mm256_add_epi16(c, _mm256_add_epi16(d, d)), b_lo));
}

// Movemask of two 16-lane 0 / 0xFFFF vectors, in lane order.
inline std::uint64_t Mask32(__m256i lo, __m256i hi) {
  const __m256i packed = _mm256_permute4x64_epi64(_mm256_packs_epi16(lo, hi), 0xD8);
  return static_cast<std::uint32_t>(_mm256_movemask_epi8(packed));
}

// 64 pixels (128 bytes) from p.
template <PixelFormat kFormat>
inline void Word16(const std::uint8_t* p, const Rule16& k, std::uint64_t* red,
                   std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int i = 0; i < 2; ++i) {
    __m256i red2[2], green2[2];
    for (int h = 0; h < 2; ++h) {
      const __m256i x = Load(p + 64 * i + 32 * h);
      __m256i r, g, b;
      if (kFormat == PixelFormat::kRgb565) {
        Decode565(x, r, g, b);
      } else {
        DecodeYuyv(x, r, g, b);
      }
      Classify16(r, g, b, k, red2[h], green2[h]);
    }
    rw |= Mask32(red2[0], red2[1]) << (32 * i);
    gw |= Mask32(green2[0], green2[1]) << (32 * i);
  }
  *red = rw;
  *green = gw;
}

template <PixelFormat kFormat>
void Row16(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
           std::uint64_t* green_row) {
  const Rule16 k(rule);
  classify_detail::ForEachWordPadded<128, 32>(
      row, width_px, RowBytes(kFormat, width_px), red_row, green_row,
      [&](const std::uint8_t* p, std::uint64_t* r, std::uint64_t* g) {
        Word16<kFormat>(p, k, r, g);
      });
}

}  // namespace

void ClassifyRowAvx2(const std::uint8_t* row, int width_px, PixelFormat format,
                     const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row) {
  if (!classify_detail::SimdCanUse(rule)) {
    ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
    return;
  }
  switch (format) {
    case PixelFormat::kRgb888: RowRgb<0, 2>(row, width_px, rule, red_row, green_row); return;
    case PixelFormat::kBgr888: RowRgb<2, 0>(row, width_px, rule, red_row, green_row); return;
    case PixelFormat::kRgb565:
      Row16<PixelFormat::kRgb565>(row, width_px, rule, red_row, green_row);
      return;
    case PixelFormat::kYuyv:
      Row16<PixelFormat::kYuyv>(row, width_px, rule, red_row, green_row);
      return;
  }
  ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
}

}  // namespace mdock::vision
