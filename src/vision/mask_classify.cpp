#include "mask_classify.hpp"

#include <algorithm>
#include <cstring>

#include "detector_pipeline.hpp"

namespace mdock::vision {

void ClassifyRowScalar(const std::uint8_t* row, int width_px, PixelFormat format,
                       const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row) {
  ImageView one_row = ImageView::Packed(row, width_px, 1, format);
  const int words = (width_px + 63) / 64;
  for (int w = 0; w < words; ++w) {
    std::uint64_t red = 0, green = 0;
    const int end = std::min(64, width_px - 64 * w);
    for (int i = 0; i < end; ++i) {
      const Rgb c = DecodePixel(one_row, 64 * w + i, 0);
      const MainComponent m = ClassifyPixel(c.r, c.g, c.b, rule);
      red |= static_cast<std::uint64_t>(m == MainComponent::kRed) << i;
      green |= static_cast<std::uint64_t>(m == MainComponent::kGreen) << i;
    }
    red_row[w] = red;
    green_row[w] = green;
  }
}

SimdLevel DetectCpuSimdLevel() {
#if defined(__x86_64__) || defined(__i386__)
  return SimdLevel::kSse2;
#else
  return SimdLevel::kScalar;
#endif
}

namespace {

ClassifyRowFn KernelFor(SimdLevel /*level*/) { return &ClassifyRowScalar; }

// Bits u..u+63 of a row shifted down by `shift` bits (bit u of the result is bit u + shift).
inline std::uint64_t ShiftedWord(const std::uint64_t* row, int word, int shift) {
  if (shift == 0) return row[word];
  return (row[word] >> shift) | (row[word + 1] << (64 - shift));
}

}  // namespace

void ClassifyIntoMasks(Detector::Workspace& ws, const ImageView& image) {
  const ClassifyRowFn kernel = KernelFor(ws.simd);
  const int words = ws.words_per_row;
  for (int v = 0; v < image.height_px; ++v) {
    std::uint64_t* red_row = ws.red_bits.data() + static_cast<std::size_t>(v) * words;
    std::uint64_t* green_row = ws.green_bits.data() + static_cast<std::size_t>(v) * words;
    kernel(image.Row(v), image.width_px, image.format, ws.rule, red_row, green_row);
    // Zero the words past the row, which the shifted reads touch.
    const int used = (image.width_px + 63) / 64;
    std::fill(red_row + used, red_row + words, 0);
    std::fill(green_row + used, green_row + words, 0);
  }
}

void FindCandidatesFromMasks(Detector::Workspace& ws, int width_px, int height_px) {
  const int o = ws.params.check_offset_px;
  const int words = ws.words_per_row;
  const int used = (width_px + 63) / 64;
  const int shift_words = o >> 6;
  const int shift_bits = o & 63;
  for (int v = 0; v + o < height_px; ++v) {
    const std::uint64_t* r0 = ws.red_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* g0 = ws.green_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* r1 = r0 + static_cast<std::size_t>(o) * words;
    const std::uint64_t* g1 = g0 + static_cast<std::size_t>(o) * words;
    for (int w = 0; w < used; ++w) {
      const int ws_word = w + shift_words;
      const std::uint64_t g0s = ws_word < words - 1 ? ShiftedWord(g0, ws_word, shift_bits)
                                                    : (ws_word < words ? g0[ws_word] >> shift_bits : 0);
      const std::uint64_t r1s = ws_word < words - 1 ? ShiftedWord(r1, ws_word, shift_bits)
                                                    : (ws_word < words ? r1[ws_word] >> shift_bits : 0);
      // Pixel u passes: red at (u, v), green at (u + o, v), red at (u + o, v + o),
      // green at (u, v + o). Bits with u + o >= width are zero because the shifted
      // words read zeros past the row.
      std::uint64_t pass = r0[w] & g0s & r1s & g1[w];
      while (pass != 0) {
        const int bit = __builtin_ctzll(pass);
        ws.AddCandidate(64 * w + bit, v);
        pass &= pass - 1;
      }
    }
  }
}

}  // namespace mdock::vision
