#include "mask_classify.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#if defined(__aarch64__)
#include <asm/hwcap.h>
#include <sys/auxv.h>
#endif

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
#if defined(MDOCK_NEON_KERNEL_DECLARED)
  static const SimdLevel level =
      (getauxval(AT_HWCAP) & HWCAP_ASIMD) != 0 ? SimdLevel::kNeon : SimdLevel::kScalar;
  return level;
#elif defined(MDOCK_HAVE_X86_KERNELS)
  static const SimdLevel level = [] {
    __builtin_cpu_init();
    // __builtin_cpu_supports also checks that the OS saves the AVX / AVX-512 state.
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl")) {
      return SimdLevel::kAvx512;
    }
    if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
    return SimdLevel::kSse2;  // the x86-64 baseline
  }();
  return level;
#else
  return SimdLevel::kScalar;
#endif
}

std::vector<SimdLevel> AvailableSimdLevels() {
  std::vector<SimdLevel> levels = {SimdLevel::kScalar};
  const SimdLevel best = DetectCpuSimdLevel();
  if (best == SimdLevel::kNeon) levels.push_back(SimdLevel::kNeon);
  for (SimdLevel x86 : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (best != SimdLevel::kNeon && best != SimdLevel::kScalar &&
        static_cast<int>(x86) <= static_cast<int>(best))
      levels.push_back(x86);
  }
  return levels;
}

namespace {

// The kernel of a level; the Detector has checked that the CPU supports it.
ClassifyRowFn KernelFor(SimdLevel level) {
#if defined(MDOCK_NEON_KERNEL_DECLARED)
  return level == SimdLevel::kNeon ? &ClassifyRowNeon : &ClassifyRowScalar;
#elif defined(MDOCK_HAVE_X86_KERNELS)
  switch (level) {
    case SimdLevel::kScalar: return &ClassifyRowScalar;
    case SimdLevel::kSse2: return &ClassifyRowSse2;
    case SimdLevel::kAvx2: return &ClassifyRowAvx2;
    case SimdLevel::kNeon: return &ClassifyRowScalar;  // not on x86
    case SimdLevel::kAvx512: {
      // VBMI (Ice Lake, Zen 4 on) deinterleaves RGB in fewer steps; F + BW suffice else.
      static const bool vbmi = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx512vbmi") != 0;
      }();
      return vbmi ? &ClassifyRowAvx512Vbmi : &ClassifyRowAvx512;
    }
  }
  return &ClassifyRowScalar;
#else
  (void)level;
  return &ClassifyRowScalar;
#endif
}

// Word `word` of a row of `words` words shifted down by `shift` < 64 bits (bit i of the
// result is bit 64 word + i + shift of the row), zeros past the row's end.
inline std::uint64_t ShiftedWord(const std::uint64_t* row, int word, int shift, int words) {
  if (word >= words) return 0;
  const std::uint64_t low = row[word] >> shift;
  if (shift == 0 || word + 1 >= words) return low;
  return low | (row[word + 1] << (64 - shift));
}

}  // namespace

void ClassifyIntoMasks(Detector::Workspace& ws, const ImageView& image) {
  const bool portable = ws.simd == SimdLevel::kScalar;
  // The pair table is the parameters' rule's: a frame adapted to its light goes by the
  // portable rule's tables, made for it.
  const std::uint8_t* pair_offsets =
      ws.red_pair_offsets.empty() || ws.rule != ws.base_rule ? nullptr : ws.red_pair_offsets.data();
  const int words = ws.words_per_row;
  const auto red_row = [&](int v) {
    return ws.red_bits.data() + static_cast<std::size_t>(v) * words;
  };
  const auto green_row = [&](int v) {
    return ws.green_bits.data() + static_cast<std::size_t>(v) * words;
  };
  const ClassifyRowFn kernel = KernelFor(ws.simd);
#if defined(MDOCK_X86_KERNELS_DECLARED)
  if (kernel == &ClassifyRowAvx512Vbmi) {
    ClassifyViewAvx512Vbmi(image, ws.rule, red_row(0), green_row(0), words);
  } else
#endif
  {
    classify_detail::ForEachRowPrefetched(image, [&](int v) {
      if (portable) {
        ClassifyRowRedPortable(image.Row(v), image.width_px, image.format, ws.portable_rule,
                               pair_offsets, red_row(v));
      } else {
        kernel(image.Row(v), image.width_px, image.format, ws.rule, red_row(v), green_row(v));
      }
    });
  }
  // Zero the words past each row, which the shifted reads touch: for a whole frame the
  // one padding word, stored directly (a memset call a row and colour cost 3 % of a
  // frame); a window leaves more.
  const int used = (image.width_px + 63) / 64;
  for (int v = 0; v < image.height_px; ++v) {
    std::uint64_t* red_tail = red_row(v) + used;
    std::uint64_t* green_tail = green_row(v) + used;
    if (words - used == 1) {
      *red_tail = 0;
      *green_tail = 0;
    } else {
      std::fill(red_tail, red_row(v) + words, 0);
      std::fill(green_tail, green_row(v) + words, 0);
    }
  }
}

namespace {

// Word `word` of a row shifted up by `shift` < 64 bits (bit i of the result is bit
// 64 word + i - shift of the row), zeros before the row's start.
inline std::uint64_t ShiftedWordBack(const std::uint64_t* row, int word, int shift) {
  if (shift == 0) return row[word];
  const std::uint64_t high = row[word] << shift;
  return word == 0 ? high : high | (row[word - 1] >> (64 - shift));
}

}  // namespace

void FindCandidatesRedFirst(Detector::Workspace& ws, const ImageView& image) {
  const int o = ws.offset;
  const int words = ws.words_per_row;
  const int used = (image.width_px + 63) / 64;
  const int shift_words = o >> 6;
  const int shift_bits = o & 63;
  const PixelQuery pixels{{&image, 0, 0}, ws.rule};
  for (int v = 0; ws.pass == CheckPass::kAxisAligned && v + o < image.height_px; ++v) {
    const std::uint64_t* r0 = ws.red_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* r1 = r0 + static_cast<std::size_t>(o) * words;
    for (int w = 0; w < used; ++w) {
      if (r0[w] == 0) continue;
      // Red at (u, v) and at (u + o, v + o); zeros past the row as in the mask search.
      std::uint64_t pass = r0[w] & ShiftedWord(r1, w + shift_words, shift_bits, words);
      if (pass == 0) continue;
      // A red pixel is not green: the pairs inside a red area go without a pixel test.
      pass &= ~ShiftedWord(r0, w + shift_words, shift_bits, words) & ~r1[w];
      while (pass != 0) {
        const int u = 64 * w + __builtin_ctzll(pass);
        pass &= pass - 1;
        if (pixels.Green(u + o, v) && pixels.Green(u, v + o)) ws.AddCandidate(u, v);
      }
    }
  }
  if (ws.pass != CheckPass::kRotated || !RotatedCheckRuns(ws.params, o)) return;
  const int a = RotatedArm(o), h = o / 2;
  const int width = image.width_px;
  // Red above and below the centre (u, v), green left and right: the red pair from the
  // mask, green from the pixels.
  for (int v = a; v + a < image.height_px; ++v) {
    const std::uint64_t* top = ws.red_bits.data() + static_cast<std::size_t>(v - a) * words;
    const std::uint64_t* bottom = top + static_cast<std::size_t>(2 * a) * words;
    const std::uint64_t* mid = top + static_cast<std::size_t>(a) * words;
    for (int w = 0; w < used; ++w) {
      std::uint64_t pass = top[w] & bottom[w];
      if (pass == 0) continue;
      pass &= ~ShiftedWordBack(mid, w, a) & ~ShiftedWord(mid, w + (a >> 6), a & 63, words);
      while (pass != 0) {
        const int u = 64 * w + __builtin_ctzll(pass);
        pass &= pass - 1;
        if (u - a >= 0 && u + a < width && pixels.Green(u + a, v) && pixels.Green(u - a, v)) {
          ws.AddCandidate(u - h, v - h);
        }
      }
    }
  }
  // Green above and below, red left and right: the red pair from the mask shifted both ways.
  for (int v = a; v + a < image.height_px; ++v) {
    const std::uint64_t* mid = ws.red_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* top = mid - static_cast<std::size_t>(a) * words;
    const std::uint64_t* bottom = mid + static_cast<std::size_t>(a) * words;
    for (int w = 0; w < used; ++w) {
      std::uint64_t pass =
          ShiftedWordBack(mid, w, a) & ShiftedWord(mid, w + (a >> 6), a & 63, words);
      if (pass == 0) continue;
      pass &= ~top[w] & ~bottom[w];
      while (pass != 0) {
        const int u = 64 * w + __builtin_ctzll(pass);
        pass &= pass - 1;
        if (pixels.Green(u, v - a) && pixels.Green(u, v + a)) ws.AddCandidate(u - h, v - h);
      }
    }
  }
}

void FindCandidatesFromMasks(Detector::Workspace& ws, int width_px, int height_px) {
  const int o = ws.offset;
  const int words = ws.words_per_row;
  const int used = (width_px + 63) / 64;
  const int shift_words = o >> 6;
  const int shift_bits = o & 63;
  for (int v = 0; ws.pass == CheckPass::kAxisAligned && v + o < height_px; ++v) {
    const std::uint64_t* r0 = ws.red_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* g0 = ws.green_bits.data() + static_cast<std::size_t>(v) * words;
    const std::uint64_t* r1 = r0 + static_cast<std::size_t>(o) * words;
    const std::uint64_t* g1 = g0 + static_cast<std::size_t>(o) * words;
    for (int w = 0; w < used; ++w) {
      // Most words have no red pixel above a green one o rows down: test that first.
      const std::uint64_t column_pair = r0[w] & g1[w];
      if (column_pair == 0) continue;
      const int ws_word = w + shift_words;
      const std::uint64_t g0s = ShiftedWord(g0, ws_word, shift_bits, words);
      const std::uint64_t r1s = ShiftedWord(r1, ws_word, shift_bits, words);
      // Pixel u passes: red at (u, v), green at (u + o, v), red at (u + o, v + o),
      // green at (u, v + o). Bits with u + o >= width are zero because the shifted
      // words read zeros past the row.
      std::uint64_t pass = column_pair & g0s & r1s;
      while (pass != 0) {
        const int bit = __builtin_ctzll(pass);
        ws.AddCandidate(64 * w + bit, v);
        pass &= pass - 1;
      }
    }
  }
  if (ws.pass != CheckPass::kRotated || !RotatedCheckRuns(ws.params, o)) return;
  // The rotated check about centre (u, v): one colour at (u, v -+ a), the other at
  // (u -+ a, v). Bits past the row's end and before its start read zeros.
  const int a = RotatedArm(o), h = o / 2;
  for (int pattern = 0; pattern < 2; ++pattern) {
    const std::uint64_t* vertical = pattern == 0 ? ws.red_bits.data() : ws.green_bits.data();
    const std::uint64_t* lateral = pattern == 0 ? ws.green_bits.data() : ws.red_bits.data();
    for (int v = a; v + a < height_px; ++v) {
      const std::uint64_t* top = vertical + static_cast<std::size_t>(v - a) * words;
      const std::uint64_t* bottom = top + static_cast<std::size_t>(2 * a) * words;
      const std::uint64_t* mid = lateral + static_cast<std::size_t>(v) * words;
      for (int w = 0; w < used; ++w) {
        const std::uint64_t column_pair = top[w] & bottom[w];
        if (column_pair == 0) continue;
        std::uint64_t pass = column_pair & ShiftedWordBack(mid, w, a) &
                             ShiftedWord(mid, w + (a >> 6), a & 63, words);
        while (pass != 0) {
          const int bit = __builtin_ctzll(pass);
          ws.AddCandidate(64 * w + bit - h, v - h);
          pass &= pass - 1;
        }
      }
    }
  }
}

}  // namespace mdock::vision
