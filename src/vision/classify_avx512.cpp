// SIMD kernels (avx512) of the fast detector's classification; see mask_classify.hpp.
//
// Compiled with AVX-512 F, BW and VL; the VBMI kernel's functions add avx512vbmi by
// attribute only, so that nothing else in this file can use it.
//
// RGB888/BGR888 with VBMI, 64 pixels (192 bytes) a word:
//  - each channel in pixel order is one vpermt2b over the first 128 bytes and one merging
//    vpermb over the last 64;
//  - c dominates x and y iff c > max(t_x(x), t_y(y)), with, for each pair's ratio,
//    t(m) = max(min(255, floor(q * m / 32)), min - 1) (exact, c being an integer). Each t
//    is a 256-byte table built per row in four registers and looked up with two vpermt2b
//    (index bits 0..6) and a blend on bit 7; an unsigned byte compare then gives the
//    word's 64 bits directly.
// RGB888/BGR888 without VBMI, 32 pixels (96 bytes) a block: two vpermt2w gather the words
// holding bytes 3 i .. 3 i + 3, a masked shift and an and extract each channel to 16-bit
// lanes, which classify as 32 c > max(qx x, qy y, 32 min - 1).
// RGB565 and YUYV decode in 16-bit lanes as in the SSE2 kernel.
// Partial words at a row's end go through a zero-padded copy made with masked loads.
#include <immintrin.h>

#include "mask_classify.hpp"

namespace mdock::vision {
namespace {

using classify_detail::ClampedMin;
using classify_detail::RowBytes;
using classify_detail::ValidBits;

inline __m512i Load(const std::uint8_t* p) { return _mm512_loadu_si512(p); }
inline __m512i Set16(int x) { return _mm512_set1_epi16(static_cast<short>(x)); }

// Copies the n (< size) readable bytes at src into buf[0, size), zero-padded.
template <int kSize>
inline void CopyTail(std::uint8_t* buf, const std::uint8_t* src, int n) {
  static_assert(kSize % 64 == 0, "whole registers");
  for (int off = 0; off < kSize; off += 64) {
    const int m = n - off;
    __m512i v = _mm512_setzero_si512();
    if (m >= 64) {
      v = Load(src + off);
    } else if (m > 0) {
      v = _mm512_maskz_loadu_epi8((std::uint64_t{1} << m) - 1, src + off);
    }
    _mm512_storeu_si512(buf + off, v);
  }
}

// ---- 16-bit lanes ----

struct Rule16 {
  __m512i q_rg, q_rb, q_gr, q_gb;  // the pairs' ratio_q5
  __m512i mi16_red, mi16_grn;      // 32 * min - 1
  explicit Rule16(const ColourRule& rule)
      : q_rg(Set16(rule.red_over_green_q5)),
        q_rb(Set16(rule.red_over_blue_q5)),
        q_gr(Set16(rule.green_over_red_q5)),
        q_gb(Set16(rule.green_over_blue_q5)),
        mi16_red(Set16(32 * ClampedMin(rule.red_min) - 1)),
        mi16_grn(Set16(32 * ClampedMin(rule.green_min) - 1)) {}
};

// Lanes where 32 c > max(qx x, qy y, 32 min - 1); c, x, y in [0, 255].
inline __mmask32 Dominant16(__m512i c, __m512i x, __m512i qx, __m512i y, __m512i qy, __m512i mi16) {
  return _mm512_cmpgt_epi16_mask(
      _mm512_slli_epi16(c, 5),
      _mm512_max_epi16(_mm512_max_epi16(_mm512_mullo_epi16(x, qx), _mm512_mullo_epi16(y, qy)),
                       mi16));
}

inline __mmask32 Red16(__m512i r, __m512i g, __m512i b, const Rule16& k) {
  return Dominant16(r, g, k.q_rg, b, k.q_rb, k.mi16_red);
}
inline __mmask32 Green16(__m512i r, __m512i g, __m512i b, const Rule16& k) {
  return Dominant16(g, r, k.q_gr, b, k.q_gb, k.mi16_grn);
}

inline void Decode565(__m512i x, __m512i& r, __m512i& g, __m512i& b) {
  r = _mm512_mulhi_epu16(_mm512_and_si512(x, Set16(0xF800)), Set16(264));
  g = _mm512_mulhi_epu16(_mm512_and_si512(x, Set16(0x07E0)), Set16(8320));
  b = _mm512_mulhi_epu16(_mm512_slli_epi16(x, 11), Set16(264));
}

inline __m512i Clamp255(__m512i x) {
  return _mm512_min_epi16(_mm512_max_epi16(x, _mm512_setzero_si512()), Set16(255));
}

// See classify_sse2.cpp for the 16-bit form of DecodePixel's BT.601.
inline void DecodeYuyv(__m512i x, __m512i& r, __m512i& g, __m512i& b) {
  const __m512i y = _mm512_and_si512(x, Set16(0x00FF));
  const __m512i uv = _mm512_srli_epi16(x, 8);
  const __m512i u = _mm512_shufflehi_epi16(_mm512_shufflelo_epi16(uv, _MM_SHUFFLE(2, 2, 0, 0)),
                                           _MM_SHUFFLE(2, 2, 0, 0));
  const __m512i v = _mm512_shufflehi_epi16(_mm512_shufflelo_epi16(uv, _MM_SHUFFLE(3, 3, 1, 1)),
                                           _MM_SHUFFLE(3, 3, 1, 1));
  const __m512i c = _mm512_sub_epi16(y, Set16(16));
  const __m512i d = _mm512_sub_epi16(u, Set16(128));
  const __m512i e = _mm512_sub_epi16(v, Set16(128));
  const __m512i k = _mm512_add_epi16(_mm512_mullo_epi16(c, Set16(42)), Set16(128));
  const __m512i r_lo = _mm512_srai_epi16(_mm512_add_epi16(k, _mm512_mullo_epi16(e, Set16(153))), 8);
  const __m512i g_lo =
      _mm512_srai_epi16(_mm512_add_epi16(_mm512_sub_epi16(k, _mm512_mullo_epi16(d, Set16(100))),
                                         _mm512_mullo_epi16(e, Set16(48))),
                        8);
  const __m512i b_lo = _mm512_srai_epi16(_mm512_add_epi16(k, _mm512_slli_epi16(d, 2)), 8);
  r = Clamp255(_mm512_add_epi16(_mm512_add_epi16(c, e), r_lo));
  g = Clamp255(_mm512_add_epi16(_mm512_sub_epi16(c, e), g_lo));
  b = Clamp255(_mm512_add_epi16(_mm512_add_epi16(c, _mm512_add_epi16(d, d)), b_lo));
}

// 64 pixels (128 bytes) from p.
template <PixelFormat kFormat>
inline void Word16(const std::uint8_t* p, const Rule16& k, std::uint64_t* red,
                   std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int h = 0; h < 2; ++h) {
    const __m512i x = Load(p + 64 * h);
    __m512i r, g, b;
    if (kFormat == PixelFormat::kRgb565) {
      Decode565(x, r, g, b);
    } else {
      DecodeYuyv(x, r, g, b);
    }
    rw |= static_cast<std::uint64_t>(Red16(r, g, b, k)) << (32 * h);
    gw |= static_cast<std::uint64_t>(Green16(r, g, b, k)) << (32 * h);
  }
  *red = rw;
  *green = gw;
}

template <PixelFormat kFormat>
void Row16(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
           std::uint64_t* green_row) {
  const Rule16 k(rule);
  const int row_bytes = RowBytes(kFormat, width_px);
  const int words = (width_px + 63) / 64;
  int w = 0;
  for (; w < words && 128 * (w + 1) <= row_bytes; ++w) {
    Word16<kFormat>(row + 128 * w, k, red_row + w, green_row + w);
  }
  if (w < words) {
    alignas(64) std::uint8_t buf[128];
    CopyTail<128>(buf, row + 128 * w, row_bytes - 128 * w);
    Word16<kFormat>(buf, k, red_row + w, green_row + w);
  }
  // An odd YUYV width leaves the last pair's second pixel in the last word.
  if (words > 0) {
    red_row[words - 1] &= ValidBits(width_px, words - 1);
    green_row[words - 1] &= ValidBits(width_px, words - 1);
  }
}

// ---- RGB888 / BGR888 without VBMI ----

struct alignas(64) WordIndex {
  std::uint16_t first[32];   // word holding byte 3 i
  std::uint16_t second[32];  // the word after it
};

constexpr WordIndex MakeWordIndex() {
  WordIndex t{};
  for (int i = 0; i < 32; ++i) {
    t.first[i] = static_cast<std::uint16_t>(3 * i / 2);
    t.second[i] = static_cast<std::uint16_t>(3 * i / 2 + 1);
  }
  return t;
}

constexpr WordIndex kWordIndex = MakeWordIndex();
constexpr __mmask32 kEvenLanes = 0x55555555u;
constexpr __mmask32 kOddLanes = 0xAAAAAAAAu;

struct RuleBw {
  Rule16 r16;
  __m512i first, second, lo_byte;
  explicit RuleBw(const ColourRule& rule) : r16(rule) {
    first = _mm512_load_si512(kWordIndex.first);
    second = _mm512_load_si512(kWordIndex.second);
    lo_byte = Set16(0x00FF);
  }
};

// 32 pixels (96 bytes) from p. Word first[i] is bytes (3 i, 3 i + 1) for even i and
// (3 i - 1, 3 i) for odd i; second[i] is (3 i + 2, 3 i + 3) and (3 i + 1, 3 i + 2).
template <bool kBgr>
inline void BlockBw(const std::uint8_t* p, const RuleBw& k, __mmask32& red, __mmask32& green) {
  const __m512i lo = Load(p);
  const __m512i hi = _mm512_maskz_loadu_epi64(0x0F, p + 64);  // bytes 64..95, zeros above
  const __m512i w1 = _mm512_permutex2var_epi16(lo, k.first, hi);
  const __m512i w2 = _mm512_permutex2var_epi16(lo, k.second, hi);
  const __m512i c0 = _mm512_and_si512(_mm512_mask_srli_epi16(w1, kOddLanes, w1, 8), k.lo_byte);
  const __m512i c1 = _mm512_and_si512(_mm512_mask_srli_epi16(w2, kEvenLanes, w1, 8), k.lo_byte);
  const __m512i c2 = _mm512_and_si512(_mm512_mask_srli_epi16(w2, kOddLanes, w2, 8), k.lo_byte);
  const __m512i r = kBgr ? c2 : c0;
  const __m512i b = kBgr ? c0 : c2;
  red = Red16(r, c1, b, k.r16);
  green = Green16(r, c1, b, k.r16);
}

template <bool kBgr>
inline void WordBw(const std::uint8_t* p, const RuleBw& k, std::uint64_t* red,
                   std::uint64_t* green) {
  __mmask32 r0, g0, r1, g1;
  BlockBw<kBgr>(p, k, r0, g0);
  BlockBw<kBgr>(p + 96, k, r1, g1);
  *red = static_cast<std::uint64_t>(r0) | static_cast<std::uint64_t>(r1) << 32;
  *green = static_cast<std::uint64_t>(g0) | static_cast<std::uint64_t>(g1) << 32;
}

template <bool kBgr>
void RowRgbBw(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
              std::uint64_t* green_row) {
  const RuleBw k(rule);
  const int row_bytes = RowBytes(PixelFormat::kRgb888, width_px);
  const int words = (width_px + 63) / 64;
  int w = 0;
  for (; w < words && 192 * (w + 1) <= row_bytes; ++w) {
    WordBw<kBgr>(row + 192 * w, k, red_row + w, green_row + w);
  }
  if (w < words) {
    alignas(64) std::uint8_t buf[192];
    CopyTail<192>(buf, row + 192 * w, row_bytes - 192 * w);
    WordBw<kBgr>(buf, k, red_row + w, green_row + w);
    red_row[w] &= ValidBits(width_px, w);
    green_row[w] &= ValidBits(width_px, w);
  }
}

// ---- RGB888 / BGR888 with VBMI ----

struct alignas(64) VbmiTables {
  std::uint8_t channel[3][64];  // byte 3 k + o of the word, for channel offset o
  // seed[2 j] and seed[2 j + 1]: m * 256 for the m whose thresholds packus_epi16 puts at
  // bytes 0..63 of table register j (m = 64 j .. 64 j + 63).
  std::uint16_t seed[8][32];
};

constexpr VbmiTables MakeVbmiTables() {
  VbmiTables t{};
  for (int o = 0; o < 3; ++o) {
    for (int k = 0; k < 64; ++k) t.channel[o][k] = static_cast<std::uint8_t>(3 * k + o);
  }
  for (int j = 0; j < 4; ++j) {
    for (int lane = 0; lane < 4; ++lane) {
      for (int i = 0; i < 8; ++i) {
        t.seed[2 * j][8 * lane + i] = static_cast<std::uint16_t>((64 * j + 16 * lane + i) << 8);
        t.seed[2 * j + 1][8 * lane + i] =
            static_cast<std::uint16_t>((64 * j + 16 * lane + 8 + i) << 8);
      }
    }
  }
  return t;
}

constexpr VbmiTables kVbmiTables = MakeVbmiTables();

// Lanes k whose byte 3 k + o lies in the word's last 64 bytes.
constexpr std::uint64_t LastThirdLanes(int o) { return ~std::uint64_t{0} << ((128 - o + 2) / 3); }

// t(m) = max(min(255, floor(q m / 32)), min - 1) for m = 0..255, in four registers.
struct ThresholdTable {
  __m512i t[4];
  ThresholdTable(int ratio_q5, int min_intensity) {
    const __m512i q8 = Set16(ratio_q5 * 8);
    const int mi = ClampedMin(min_intensity);
    const __m512i mi8 = _mm512_set1_epi8(static_cast<char>(mi > 0 ? mi - 1 : 0));
    for (int j = 0; j < 4; ++j) {
      // floor(ratio_q5 * m / 32) <= 1020, saturated to 255 by the pack.
      const __m512i lo = _mm512_mulhi_epu16(_mm512_load_si512(kVbmiTables.seed[2 * j]), q8);
      const __m512i hi = _mm512_mulhi_epu16(_mm512_load_si512(kVbmiTables.seed[2 * j + 1]), q8);
      t[j] = _mm512_max_epu8(_mm512_packus_epi16(lo, hi), mi8);
    }
  }
};

struct RuleVbmi {
  __m512i channel[3];
  ThresholdTable rg, rb, gr, gb;  // red over green, red over blue, green over red, over blue
  explicit RuleVbmi(const ColourRule& rule)
      : rg(rule.red_over_green_q5, rule.red_min),
        rb(rule.red_over_blue_q5, rule.red_min),
        gr(rule.green_over_red_q5, rule.green_min),
        gb(rule.green_over_blue_q5, rule.green_min) {
    for (int o = 0; o < 3; ++o) channel[o] = _mm512_load_si512(kVbmiTables.channel[o]);
  }
};

#define MDOCK_VBMI __attribute__((target("avx512vbmi")))

MDOCK_VBMI inline __m512i Threshold(__m512i m, const ThresholdTable& k) {
  const __m512i lo = _mm512_permutex2var_epi8(k.t[0], m, k.t[1]);
  const __m512i hi = _mm512_permutex2var_epi8(k.t[2], m, k.t[3]);
  return _mm512_mask_blend_epi8(_mm512_movepi8_mask(m), lo, hi);
}

template <int kOff>
MDOCK_VBMI inline __m512i ChannelVbmi(__m512i a, __m512i b, __m512i c, const RuleVbmi& k) {
  const __m512i idx = k.channel[kOff];
  return _mm512_mask_permutexvar_epi8(_mm512_permutex2var_epi8(a, idx, b), LastThirdLanes(kOff),
                                      idx, c);
}

template <bool kBgr>
MDOCK_VBMI inline void WordVbmi(const std::uint8_t* p, const RuleVbmi& k, std::uint64_t* red,
                                std::uint64_t* green) {
  const __m512i a = Load(p), b = Load(p + 64), c = Load(p + 128);
  const __m512i r = ChannelVbmi < kBgr ? 2 : 0 > (a, b, c, k);
  const __m512i g = ChannelVbmi<1>(a, b, c, k);
  const __m512i bl = ChannelVbmi < kBgr ? 0 : 2 > (a, b, c, k);
  *red = _mm512_cmpgt_epu8_mask(r, _mm512_max_epu8(Threshold(g, k.rg), Threshold(bl, k.rb)));
  *green = _mm512_cmpgt_epu8_mask(g, _mm512_max_epu8(Threshold(r, k.gr), Threshold(bl, k.gb)));
}

template <bool kBgr>
MDOCK_VBMI void RowRgbVbmi(const std::uint8_t* row, int width_px, const RuleVbmi& k,
                           std::uint64_t* red_row, std::uint64_t* green_row) {
  const int row_bytes = RowBytes(PixelFormat::kRgb888, width_px);
  const int words = (width_px + 63) / 64;
  int w = 0;
  for (; w < words && 192 * (w + 1) <= row_bytes; ++w) {
    WordVbmi<kBgr>(row + 192 * w, k, red_row + w, green_row + w);
  }
  if (w < words) {
    alignas(64) std::uint8_t buf[192];
    CopyTail<192>(buf, row + 192 * w, row_bytes - 192 * w);
    WordVbmi<kBgr>(buf, k, red_row + w, green_row + w);
    red_row[w] &= ValidBits(width_px, w);
    green_row[w] &= ValidBits(width_px, w);
  }
}

}  // namespace

void ClassifyRowAvx512(const std::uint8_t* row, int width_px, PixelFormat format,
                       const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row) {
  if (!classify_detail::SimdCanUse(rule)) {
    ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
    return;
  }
  switch (format) {
    case PixelFormat::kRgb888: RowRgbBw<false>(row, width_px, rule, red_row, green_row); return;
    case PixelFormat::kBgr888: RowRgbBw<true>(row, width_px, rule, red_row, green_row); return;
    case PixelFormat::kRgb565:
      Row16<PixelFormat::kRgb565>(row, width_px, rule, red_row, green_row);
      return;
    case PixelFormat::kYuyv:
      Row16<PixelFormat::kYuyv>(row, width_px, rule, red_row, green_row);
      return;
  }
  ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
}

// Not itself VBMI (the declaration carries no target attribute); RowRgbVbmi is.
void ClassifyRowAvx512Vbmi(const std::uint8_t* row, int width_px, PixelFormat format,
                           const ColourRule& rule, std::uint64_t* red_row,
                           std::uint64_t* green_row) {
  if (!classify_detail::SimdCanUse(rule)) {
    ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
    return;
  }
  switch (format) {
    case PixelFormat::kRgb888:
      RowRgbVbmi<false>(row, width_px, RuleVbmi(rule), red_row, green_row);
      return;
    case PixelFormat::kBgr888:
      RowRgbVbmi<true>(row, width_px, RuleVbmi(rule), red_row, green_row);
      return;
    case PixelFormat::kRgb565:
    case PixelFormat::kYuyv:
      ClassifyRowAvx512(row, width_px, format, rule, red_row, green_row);
      return;
  }
  ClassifyRowScalar(row, width_px, format, rule, red_row, green_row);
}

namespace {

template <bool kBgr>
MDOCK_VBMI void ViewRgbVbmi(const ImageView& image, const ColourRule& rule, std::uint64_t* red,
                            std::uint64_t* green, int words_per_row) {
  const RuleVbmi k(rule);
  classify_detail::ForEachRowPrefetched(image, [&](int v) {
    const std::size_t at = static_cast<std::size_t>(v) * words_per_row;
    RowRgbVbmi<kBgr>(image.Row(v), image.width_px, k, red + at, green + at);
  });
}

}  // namespace

void ClassifyViewAvx512Vbmi(const ImageView& image, const ColourRule& rule, std::uint64_t* red,
                            std::uint64_t* green, int words_per_row) {
  const bool rgb = image.format == PixelFormat::kRgb888 || image.format == PixelFormat::kBgr888;
  if (!rgb || !classify_detail::SimdCanUse(rule)) {
    classify_detail::ForEachRowPrefetched(image, [&](int v) {
      const std::size_t at = static_cast<std::size_t>(v) * words_per_row;
      ClassifyRowAvx512Vbmi(image.Row(v), image.width_px, image.format, rule, red + at, green + at);
    });
    return;
  }
  if (image.format == PixelFormat::kBgr888) {
    ViewRgbVbmi<true>(image, rule, red, green, words_per_row);
  } else {
    ViewRgbVbmi<false>(image, rule, red, green, words_per_row);
  }
}

#undef MDOCK_VBMI

}  // namespace mdock::vision
