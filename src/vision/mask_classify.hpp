// Private: classifying a frame into red and green bit masks, per instruction set.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

// Writes bit (u & 63) of word u >> 6 of red_row / green_row for u in [0, width);
// bits at and past width are zero. Every kernel gives exactly ClassifyPixel's answer.
// A kernel reads the bytes DecodePixel reads for pixels 0 .. width - 1 and no others
// (for YUYV with an odd width, that includes the last pixel pair's Y1 and V).
using ClassifyRowFn = void (*)(const std::uint8_t* row, int width_px, PixelFormat format,
                               const ColourRule& rule, std::uint64_t* red_row,
                               std::uint64_t* green_row);

// The definition, pixel by pixel through DecodePixel and ClassifyPixel: what every other
// kernel is tested against.
void ClassifyRowScalar(const std::uint8_t* row, int width_px, PixelFormat format,
                       const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);

// The portable kernel (classify_portable.cpp), for a core without a SIMD kernel: the red
// test as tables, built once per detector. A pixel is red exactly when
// r >= max(min_over_green[g], min_over_blue[b]) (256: never).
struct PortableRule {
  std::uint16_t min_over_green[256];
  std::uint16_t min_over_blue[256];
};
PortableRule MakePortableRule(const ColourRule& rule);
// RGB and BGR's red test by one look-up of the two channels that are not red, which lie
// side by side in memory (G B in RGB, B G in BGR): a pixel is red exactly when bit 8 of
// r + offsets[lo | hi << 8] is set, the offset being 256 - its least red. RGB's table,
// then BGR's at 65536: 128 KiB, made once by a detector that runs this kernel.
std::vector<std::uint8_t> MakeRedPairOffsets(const PortableRule& rule);
// Red only (green left to a test of the few pixels that need it, FindCandidatesRedFirst).
// pair_offsets: MakeRedPairOffsets(rule), or null (RGB and BGR then go by min_main).
void ClassifyRowRedPortable(const std::uint8_t* row, int width_px, PixelFormat format,
                            const PortableRule& rule, const std::uint8_t* pair_offsets,
                            std::uint64_t* red_row);

// SIMD kernels (src/vision/classify_*.cpp), built on x86-64 only; the caller checks the
// CPU (DetectCpuSimdLevel, __builtin_cpu_supports) before calling one.
#if defined(__x86_64__) || defined(MDOCK_HAVE_X86_KERNELS)
#define MDOCK_X86_KERNELS_DECLARED 1
// SSE2 (the x86-64 baseline).
void ClassifyRowSse2(const std::uint8_t* row, int width_px, PixelFormat format,
                     const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);
// AVX2.
void ClassifyRowAvx2(const std::uint8_t* row, int width_px, PixelFormat format,
                     const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);
// AVX-512 F + BW (Skylake-X and later); RGB/BGR through 16-bit word permutes.
void ClassifyRowAvx512(const std::uint8_t* row, int width_px, PixelFormat format,
                       const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);
// AVX-512 F + BW + VBMI (Ice Lake, Zen 4 and later); RGB/BGR through byte permutes
// and a 256-entry threshold table held in four registers.
void ClassifyRowAvx512Vbmi(const std::uint8_t* row, int width_px, PixelFormat format,
                           const ColourRule& rule, std::uint64_t* red_row,
                           std::uint64_t* green_row);
// The same over every row of a view (row v's words at red + v * words_per_row), the
// threshold tables built once for all rows instead of once a row; rows prefetched as in
// ForEachRowPrefetched.
void ClassifyViewAvx512Vbmi(const ImageView& image, const ColourRule& rule, std::uint64_t* red,
                            std::uint64_t* green, int words_per_row);
#endif

// NEON (aarch64, where Advanced SIMD is part of the base ISA): RGB888/BGR888 16 pixels a
// block through vld3q_u8, RGB565 8 a block in 16-bit lanes, YUYV 16 through vld4_u8.
#if defined(__aarch64__) && defined(__ARM_NEON)
#define MDOCK_NEON_KERNEL_DECLARED 1
void ClassifyRowNeon(const std::uint8_t* row, int width_px, PixelFormat format,
                     const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);
#endif

// Helpers of the kernels. Static, so that a copy compiled for AVX2 or AVX-512 in a
// kernel's file can never stand in for the baseline copy.
namespace classify_detail {

// The SIMD kernels compute in 16-bit lanes and rely on red and green excluding each
// other, both of which hold for every ratio in [32, 128] (the range DetectorParams
// allows); for any other rule they hand the row to the scalar kernel.
static inline bool SimdCanUse(const ColourRule& rule) {
  for (int q : {rule.red_over_green_q5, rule.red_over_blue_q5, rule.green_over_red_q5,
                rule.green_over_blue_q5}) {
    if (q < 32 || q > 128) return false;
  }
  return true;
}

// A minimum intensity clamped to [0, 256]: below 0 it passes every channel, from 256 on
// none.
static inline int ClampedMin(int min_intensity) {
  return min_intensity < 0 ? 0 : (min_intensity > 256 ? 256 : min_intensity);
}

// Bytes of a row that DecodePixel reads for pixels 0 .. width - 1.
static inline int RowBytes(PixelFormat format, int width_px) {
  switch (format) {
    case PixelFormat::kRgb888:
    case PixelFormat::kBgr888: return 3 * width_px;
    case PixelFormat::kRgb565: return 2 * width_px;
    case PixelFormat::kYuyv: return 4 * ((width_px + 1) / 2);
  }
  return 0;
}

// Mask of the valid bits of word w of a row of width_px pixels.
static inline std::uint64_t ValidBits(int width_px, int w) {
  const int n = width_px - 64 * w;
  return n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
}

// Runs word_fn(bytes, red_word, green_word) on each 64-pixel word of a row whose pixels
// take kBytesPerWord bytes a word: whole words straight from the row, the last partial
// word from a zero-padded copy, so that nothing past row_bytes is read; then clears the
// bits past the width. Static, so each instruction set's file gets its own copy.
template <int kBytesPerWord, int kAlign, class WordFn>
static inline void ForEachWordPadded(const std::uint8_t* row, int width_px, int row_bytes,
                                     std::uint64_t* red_row, std::uint64_t* green_row,
                                     WordFn word_fn) {
  const int words = (width_px + 63) / 64;
  int w = 0;
  for (; w < words && kBytesPerWord * (w + 1) <= row_bytes; ++w) {
    word_fn(row + kBytesPerWord * w, red_row + w, green_row + w);
  }
  if (w < words) {
    alignas(kAlign) std::uint8_t buf[kBytesPerWord] = {};
    std::memcpy(buf, row + kBytesPerWord * w,
                static_cast<std::size_t>(row_bytes - kBytesPerWord * w));
    word_fn(buf, red_row + w, green_row + w);
  }
  // Also covers an odd YUYV width, whose last pair's second pixel lands in the last word.
  if (words > 0) {
    red_row[words - 1] &= ValidBits(width_px, words - 1);
    green_row[words - 1] &= ValidBits(width_px, words - 1);
  }
}

// Rows this far below the one being classified are asked for ahead: on a frame not in
// the cache the fetch from memory then overlaps the classification instead of following
// it (the hardware prefetcher alone left them in sequence; README.md, Performance).
constexpr int kPrefetchRowsAhead = 4;

// Runs row_fn(v) for each row v of the view, after asking for row v + kPrefetchRowsAhead's
// bytes (those DecodePixel reads: a cropped view's own, not its parent's).
template <class RowFn>
static inline void ForEachRowPrefetched(const ImageView& image, RowFn row_fn) {
  const int bytes = RowBytes(image.format, image.width_px);
  for (int v = 0; v < image.height_px; ++v) {
    if (v + kPrefetchRowsAhead < image.height_px && bytes > 0) {
      const std::uint8_t* ahead = image.Row(v + kPrefetchRowsAhead);
      for (int b = 0; b < bytes; b += 64) __builtin_prefetch(ahead + b);
      __builtin_prefetch(ahead + bytes - 1);  // the last line, when the row starts mid-line
    }
    row_fn(v);
  }
}

}  // namespace classify_detail

}  // namespace mdock::vision
