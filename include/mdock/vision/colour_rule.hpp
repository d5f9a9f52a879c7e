// The "main component" of a pixel (section 3.1) with the loose colour attributes made exact.
#pragma once

#include <cstdint>

namespace mdock::vision {

enum class MainComponent : std::uint8_t { kNone = 0, kRed = 1, kGreen = 2, kBlue = 3 };

// A channel is the main component when it is bright enough and exceeds both other
// channels by the dominance ratio. The ratio makes the test independent of light gain
// (dim and bright frames classify alike) and rejects grey, white and dark pixels, whose
// channels are close; a colour cast of +-15 % per channel moves grey to a ratio of at
// most 1.15 / 0.85 = 1.35, so the default 1.5 leaves it out.
//
// Integer form, so every implementation (scalar, SSE2, AVX2, AVX-512) agrees exactly:
//   main component c  <=>  32 * c > ratio_q5 * max(other two)  and  c >= min_intensity
struct ColourRule {
  int ratio_q5 = 48;       // dominance ratio * 32, in [32, 128] (ratio 1.0 .. 4.0)
  int min_intensity = 40;  // 0..255

  static ColourRule FromRatio(double dominance_ratio, int min_intensity);
  double ratio() const { return ratio_q5 / 32.0; }
};

constexpr bool Dominates(int c, int other_max, const ColourRule& rule) {
  return c >= rule.min_intensity && 32 * c > rule.ratio_q5 * other_max;
}

constexpr MainComponent ClassifyPixel(int r, int g, int b, const ColourRule& rule) {
  if (Dominates(r, g > b ? g : b, rule)) return MainComponent::kRed;
  if (Dominates(g, r > b ? r : b, rule)) return MainComponent::kGreen;
  if (Dominates(b, r > g ? r : g, rule)) return MainComponent::kBlue;
  return MainComponent::kNone;
}

}  // namespace mdock::vision
