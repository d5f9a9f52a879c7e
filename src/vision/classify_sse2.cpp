// SIMD kernel (sse2) of the fast detector's classification; see mask_classify.hpp.
//
// RGB888/BGR888, 16 pixels (48 bytes) a block, SSE2 only (no pshufb):
//  - Gathering without shuffles: byte l of loadu(p + 16 j + o) is byte 16 j + l + o of
//    the block, so for each lane l the one j in {0, 1, 2} with 16 j + l = 0 (mod 3) puts
//    channel o of pixel (16 j + l) / 3 in lane l. Three loads per channel and a blend
//    with three constant lane masks give R, G and B with the same pixel in each lane,
//    the pixels in a fixed scrambled order that two 256-entry tables undo on the
//    16-bit movemask.
//  - Classifying in bytes: channel c dominates the others x and y iff c > t, with
//    t = max(T(qx, x), T(qy, y), min - 1) and T(q, x) = min(255, floor(q x / 32)) (exact,
//    since c is an integer). floor(q x / 32) is one mulhi_epu16 of x * 256 by q * 8 for
//    the even and the odd bytes each.
// RGB565 and YUYV decode in 16-bit lanes (bit-exact with DecodePixel) and test
// 32 c > max(qx x, qy y, 32 min - 1) directly.
#include <emmintrin.h>

#include <cstring>

#include "mask_classify.hpp"

namespace mdock::vision {
namespace {

using classify_detail::ClampedMin;
using classify_detail::RowBytes;
using classify_detail::ValidBits;

// ---- lane order of the gathered RGB block ----

constexpr int SourceOfLane(int lane) {
  for (int j = 0; j < 3; ++j) {
    if ((16 * j + lane) % 3 == 0) return j;
  }
  return -1;
}
constexpr int PixelOfLane(int lane) { return (16 * SourceOfLane(lane) + lane) / 3; }

// lo[b] / hi[b]: the pixel-order bits of lanes 0..7 / 8..15 set in b.
struct LaneToPixel {
  std::uint16_t lo[256];
  std::uint16_t hi[256];
};

constexpr LaneToPixel MakeLaneToPixel() {
  LaneToPixel t{};
  for (int b = 0; b < 256; ++b) {
    int lo = 0, hi = 0;
    for (int i = 0; i < 8; ++i) {
      if ((b >> i) & 1) {
        lo |= 1 << PixelOfLane(i);
        hi |= 1 << PixelOfLane(8 + i);
      }
    }
    t.lo[b] = static_cast<std::uint16_t>(lo);
    t.hi[b] = static_cast<std::uint16_t>(hi);
  }
  return t;
}

constexpr LaneToPixel kLaneToPixel = MakeLaneToPixel();

constexpr bool LanesCoverBlock() {
  int seen = 0;
  for (int l = 0; l < 16; ++l) seen |= 1 << PixelOfLane(l);
  return seen == 0xFFFF;
}
static_assert(LanesCoverBlock(), "the gathered lanes must hold pixels 0..15 once each");

struct alignas(16) LaneMasks {
  std::uint8_t m[3][16];
};

constexpr LaneMasks MakeLaneMasks() {
  LaneMasks t{};
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 16; ++l) t.m[j][l] = SourceOfLane(l) == j ? 0xFF : 0x00;
  }
  return t;
}

constexpr LaneMasks kLaneMasks = MakeLaneMasks();

inline __m128i Load(const std::uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}

inline __m128i Set16(int x) { return _mm_set1_epi16(static_cast<short>(x)); }

// ---- RGB888 / BGR888 ----

inline __m128i MinMinusOne8(int min_intensity) {
  const int mi = ClampedMin(min_intensity);
  return _mm_set1_epi8(static_cast<char>(mi > 0 ? mi - 1 : 0));
}

struct Rule8 {
  __m128i m0, m1, m2;        // lane masks of the gather
  __m128i q8_rg, q8_rb;      // red over green / blue: ratio_q5 * 8 in u16 lanes
  __m128i q8_gr, q8_gb;      // green over red / blue
  __m128i mi8_red, mi8_grn;  // max(min - 1, 0) in bytes
  __m128i hi_byte;           // 0xFF00 in u16 lanes
  __m128i c255;              // 255 in u16 lanes
  explicit Rule8(const ColourRule& rule) {
    m0 = _mm_load_si128(reinterpret_cast<const __m128i*>(kLaneMasks.m[0]));
    m1 = _mm_load_si128(reinterpret_cast<const __m128i*>(kLaneMasks.m[1]));
    m2 = _mm_load_si128(reinterpret_cast<const __m128i*>(kLaneMasks.m[2]));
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

// Channel kOff of the block's 16 pixels, in the gathered lane order. kSafe reads no
// byte past the block's 48 (else two more, for kOff 1 and 2).
template <int kOff, bool kSafe>
inline __m128i Gather(const std::uint8_t* p, const Rule8& k) {
  const __m128i v0 = Load(p + kOff);
  const __m128i v1 = Load(p + 16 + kOff);
  // Lanes 14 and 15 of v2 are never used, so shifting them out loses nothing.
  const __m128i v2 = kSafe ? _mm_srli_si128(Load(p + 32), kOff) : Load(p + 32 + kOff);
  return _mm_or_si128(_mm_or_si128(_mm_and_si128(v0, k.m0), _mm_and_si128(v1, k.m1)),
                      _mm_and_si128(v2, k.m2));
}

// min(255, floor(q x / 32)) in bytes, q8 = q * 8 in u16 lanes.
inline __m128i Threshold8(__m128i x, __m128i q8, const Rule8& k) {
  const __m128i t_even = _mm_mulhi_epu16(_mm_slli_epi16(x, 8), q8);
  const __m128i t_odd = _mm_mulhi_epu16(_mm_and_si128(x, k.hi_byte), q8);
  return _mm_or_si128(_mm_min_epi16(t_even, k.c255),
                      _mm_slli_epi16(_mm_min_epi16(t_odd, k.c255), 8));
}

// Movemask (lane order) of the lanes where c does NOT dominate x (by qx) and y (by qy).
inline int NotDominant8(__m128i c, __m128i x, __m128i qx, __m128i y, __m128i qy, __m128i mi8,
                        const Rule8& k) {
  const __m128i t = _mm_max_epu8(_mm_max_epu8(Threshold8(x, qx, k), Threshold8(y, qy, k)), mi8);
  return _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(c, t), t));  // c <= t
}

inline std::uint64_t ToPixelOrder(int lanes) {
  return static_cast<std::uint64_t>(kLaneToPixel.lo[lanes & 0xFF] | kLaneToPixel.hi[lanes >> 8]);
}

// 64 pixels (192 bytes) from p; kSafeEnd: the word may end the readable bytes.
template <int kR, int kB, bool kSafeEnd>
inline void WordRgb(const std::uint8_t* p, const Rule8& k, std::uint64_t* red,
                    std::uint64_t* green) {
  std::uint64_t not_red = 0, not_green = 0;
  for (int blk = 0; blk < 4; ++blk) {
    const std::uint8_t* b = p + 48 * blk;
    __m128i r, g, bl;
    if (kSafeEnd && blk == 3) {
      r = Gather<kR, true>(b, k);
      g = Gather<1, true>(b, k);
      bl = Gather<kB, true>(b, k);
    } else {
      r = Gather<kR, false>(b, k);
      g = Gather<1, false>(b, k);
      bl = Gather<kB, false>(b, k);
    }
    not_red |= ToPixelOrder(NotDominant8(r, g, k.q8_rg, bl, k.q8_rb, k.mi8_red, k)) << (16 * blk);
    not_green |= ToPixelOrder(NotDominant8(g, r, k.q8_gr, bl, k.q8_gb, k.mi8_grn, k)) << (16 * blk);
  }
  *red = ~not_red;
  *green = ~not_green;
}

template <int kR, int kB>
void RowRgb(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
            std::uint64_t* green_row) {
  const Rule8 k(rule);
  const int row_bytes = RowBytes(PixelFormat::kRgb888, width_px);
  const int words = (width_px + 63) / 64;
  int w = 0;
  for (; w < words && 192 * (w + 1) + 2 <= row_bytes; ++w) {
    WordRgb<kR, kB, false>(row + 192 * w, k, red_row + w, green_row + w);
  }
  for (; w < words; ++w) {
    if (192 * (w + 1) <= row_bytes) {
      WordRgb<kR, kB, true>(row + 192 * w, k, red_row + w, green_row + w);
    } else {
      alignas(16) std::uint8_t buf[192 + 16] = {};
      std::memcpy(buf, row + 192 * w, static_cast<std::size_t>(row_bytes - 192 * w));
      WordRgb<kR, kB, false>(buf, k, red_row + w, green_row + w);
      red_row[w] &= ValidBits(width_px, w);
      green_row[w] &= ValidBits(width_px, w);
    }
  }
}

// ---- 16-bit lanes: RGB565 and YUYV ----

struct Rule16 {
  __m128i q_rg, q_rb, q_gr, q_gb;  // the pairs' ratio_q5
  __m128i mi16_red, mi16_grn;      // 32 * min - 1
  explicit Rule16(const ColourRule& rule)
      : q_rg(Set16(rule.red_over_green_q5)),
        q_rb(Set16(rule.red_over_blue_q5)),
        q_gr(Set16(rule.green_over_red_q5)),
        q_gb(Set16(rule.green_over_blue_q5)),
        mi16_red(Set16(32 * ClampedMin(rule.red_min) - 1)),
        mi16_grn(Set16(32 * ClampedMin(rule.green_min) - 1)) {}
};

// 0xFFFF where 32 c > max(qx x, qy y, 32 min - 1).
inline __m128i Dominant16(__m128i c, __m128i x, __m128i qx, __m128i y, __m128i qy, __m128i mi16) {
  return _mm_cmpgt_epi16(
      _mm_slli_epi16(c, 5),
      _mm_max_epi16(_mm_max_epi16(_mm_mullo_epi16(x, qx), _mm_mullo_epi16(y, qy)), mi16));
}

// 0xFFFF in the lanes where r (resp. g) dominates; r, g, b in [0, 255].
inline void Classify16(__m128i r, __m128i g, __m128i b, const Rule16& k, __m128i& red,
                       __m128i& green) {
  red = Dominant16(r, g, k.q_rg, b, k.q_rb, k.mi16_red);
  green = Dominant16(g, r, k.q_gr, b, k.q_gb, k.mi16_grn);
}

// (r5 << 3) | (r5 >> 2) = floor(33 r5 / 4), (g6 << 2) | (g6 >> 4) = floor(65 g6 / 16).
inline void Decode565(__m128i x, __m128i& r, __m128i& g, __m128i& b) {
  r = _mm_mulhi_epu16(_mm_and_si128(x, Set16(0xF800)), Set16(264));
  g = _mm_mulhi_epu16(_mm_and_si128(x, Set16(0x07E0)), Set16(8320));
  b = _mm_mulhi_epu16(_mm_slli_epi16(x, 11), Set16(264));
}

// DecodePixel's BT.601 in 16 bits: with c = Y - 16, d = U - 128, e = V - 128,
// (298 c + 409 e + 128) >> 8 = c + e + ((42 c + 153 e + 128) >> 8), and alike for G
// (c - e + ((42 c - 100 d + 48 e + 128) >> 8)) and B (c + 2 d + ((42 c + 4 d + 128) >> 8));
// every intermediate stays within [-20128, 29597].
inline __m128i Clamp255(__m128i x) {
  return _mm_min_epi16(_mm_max_epi16(x, _mm_setzero_si128()), Set16(255));
}

inline void DecodeYuyv(__m128i x, __m128i& r, __m128i& g, __m128i& b) {
  const __m128i y = _mm_and_si128(x, Set16(0x00FF));
  const __m128i uv = _mm_srli_epi16(x, 8);
  const __m128i u = _mm_shufflehi_epi16(_mm_shufflelo_epi16(uv, _MM_SHUFFLE(2, 2, 0, 0)),
                                        _MM_SHUFFLE(2, 2, 0, 0));
  const __m128i v = _mm_shufflehi_epi16(_mm_shufflelo_epi16(uv, _MM_SHUFFLE(3, 3, 1, 1)),
                                        _MM_SHUFFLE(3, 3, 1, 1));
  const __m128i c = _mm_sub_epi16(y, Set16(16));
  const __m128i d = _mm_sub_epi16(u, Set16(128));
  const __m128i e = _mm_sub_epi16(v, Set16(128));
  const __m128i k = _mm_add_epi16(_mm_mullo_epi16(c, Set16(42)), Set16(128));
  const __m128i r_lo = _mm_srai_epi16(_mm_add_epi16(k, _mm_mullo_epi16(e, Set16(153))), 8);
  const __m128i g_lo =
      _mm_srai_epi16(_mm_add_epi16(_mm_sub_epi16(k, _mm_mullo_epi16(d, Set16(100))),
                                   _mm_mullo_epi16(e, Set16(48))),
                     8);
  const __m128i b_lo = _mm_srai_epi16(_mm_add_epi16(k, _mm_slli_epi16(d, 2)), 8);
  r = Clamp255(_mm_add_epi16(_mm_add_epi16(c, e), r_lo));
  g = Clamp255(_mm_add_epi16(_mm_sub_epi16(c, e), g_lo));
  b = Clamp255(_mm_add_epi16(_mm_add_epi16(c, _mm_add_epi16(d, d)), b_lo));
}

// 64 pixels (128 bytes) from p.
template <PixelFormat kFormat>
inline void Word16(const std::uint8_t* p, const Rule16& k, std::uint64_t* red,
                   std::uint64_t* green) {
  std::uint64_t rw = 0, gw = 0;
  for (int i = 0; i < 4; ++i) {
    __m128i red2[2], green2[2];
    for (int h = 0; h < 2; ++h) {
      const __m128i x = Load(p + 32 * i + 16 * h);
      __m128i r, g, b;
      if (kFormat == PixelFormat::kRgb565) {
        Decode565(x, r, g, b);
      } else {
        DecodeYuyv(x, r, g, b);
      }
      Classify16(r, g, b, k, red2[h], green2[h]);
    }
    rw |= static_cast<std::uint64_t>(_mm_movemask_epi8(_mm_packs_epi16(red2[0], red2[1])))
          << (16 * i);
    gw |= static_cast<std::uint64_t>(_mm_movemask_epi8(_mm_packs_epi16(green2[0], green2[1])))
          << (16 * i);
  }
  *red = rw;
  *green = gw;
}

template <PixelFormat kFormat>
void Row16(const std::uint8_t* row, int width_px, const ColourRule& rule, std::uint64_t* red_row,
           std::uint64_t* green_row) {
  const Rule16 k(rule);
  classify_detail::ForEachWordPadded<128, 16>(
      row, width_px, RowBytes(kFormat, width_px), red_row, green_row,
      [&](const std::uint8_t* p, std::uint64_t* r, std::uint64_t* g) {
        Word16<kFormat>(p, k, r, g);
      });
}

}  // namespace

void ClassifyRowSse2(const std::uint8_t* row, int width_px, PixelFormat format,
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
