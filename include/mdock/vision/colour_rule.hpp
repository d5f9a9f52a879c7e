// The "main component" of a pixel (section 3.1) with the loose colour attributes made exact.
#pragma once

#include <cstdint>

namespace mdock::vision {

enum class MainComponent : std::uint8_t { kNone = 0, kRed = 1, kGreen = 2, kBlue = 3 };

// A channel is the main component when it is bright enough and exceeds each other channel
// by that pair's ratio. Ratios make the test independent of light gain (dim and bright
// frames classify alike) and reject grey, white and dark pixels, whose channels are close.
//
// The paper's rule (ColourRule::FromRatio) has one ratio for every pair: a cast of +-15 %
// per channel moves grey to at most 1.15 / 0.85 = 1.35, so 1.5 leaves it out. Real paints
// need a ratio per pair: a bluish green (RAL 6005: G/B 1.23) exceeds blue by far less than
// it exceeds red (G/R 1.47), an orange red exceeds blue by more than green. Each pair's
// ratio is a half-plane through the origin of the (R, G, B) cube, so a colour class is a
// wedge of chromaticity: still one multiply and compare per pair, in every kernel.
//
// Integer form, so every implementation (scalar, SSE2, AVX2, AVX-512, NEON) agrees exactly:
//   red    <=>  32 r > red_over_green_q5 g  and  32 r > red_over_blue_q5 b  and  r >= red_min
//   green  <=>  32 g > green_over_red_q5 r  and  32 g > green_over_blue_q5 b  and  g >= green_min
//   blue   <=>  32 b > blue_q5 max(r, g)  and  b >= blue_min
// Every ratio lies in [32, 128] (1.0 .. 4.0), which makes red and green exclude each other
// (red needs r > g, green g > r) and keeps every product within 16 bits.
//
// The defaults are the paints model (DetectorParams colours: paints) that `mdock calibrate
// colours --real-world` fits: 15 real paints under 2700-7500 K light, in 600 frames of
// the real-world corpus (seed 7; data/real_world/paints.csv); green over red is raised
// from the fit's 1.16 to 1.25, as a light grey plate under the synthetic corpus's green
// cast (R x 0.88, G x 1.15) and a pale green wall behind red and green clutter need (both
// passed as green at 1.16 and 1.2). The paper's rule is FromRatio(1.5, 40).
struct ColourRule {
  int red_over_green_q5 = 57;   // 1.78
  int red_over_blue_q5 = 66;    // 2.06
  int green_over_red_q5 = 40;   // 1.25
  int green_over_blue_q5 = 39;  // 1.22
  int blue_q5 = 48;             // 1.5, the paper's (blue is no block's colour)
  int red_min = 28;             // 0..255
  int green_min = 12;
  int blue_min = 40;

  // The paper's form: one dominance ratio and one minimum intensity for every colour.
  static ColourRule FromRatio(double dominance_ratio, int min_intensity);
  // Each ratio quantised to 1/32 (std::lround), the blue test the paper's at blue_ratio.
  static ColourRule FromRatios(double red_over_green, double red_over_blue, double green_over_red,
                               double green_over_blue, int red_min, int green_min,
                               double blue_ratio = 1.5, int blue_min = 40);
  // True when every ratio and every minimum is the same: FromRatio's form.
  bool IsUniform() const {
    return red_over_green_q5 == red_over_blue_q5 && red_over_green_q5 == green_over_red_q5 &&
           red_over_green_q5 == green_over_blue_q5 && red_over_green_q5 == blue_q5 &&
           red_min == green_min && red_min == blue_min;
  }
  friend bool operator==(const ColourRule& a, const ColourRule& b) {
    return a.red_over_green_q5 == b.red_over_green_q5 && a.red_over_blue_q5 == b.red_over_blue_q5 &&
           a.green_over_red_q5 == b.green_over_red_q5 &&
           a.green_over_blue_q5 == b.green_over_blue_q5 && a.blue_q5 == b.blue_q5 &&
           a.red_min == b.red_min && a.green_min == b.green_min && a.blue_min == b.blue_min;
  }
  friend bool operator!=(const ColourRule& a, const ColourRule& b) { return !(a == b); }
};

// c exceeds x by ratio qx / 32 and y by qy / 32, and is at least min.
constexpr bool Dominates(int c, int x, int qx, int y, int qy, int min) {
  return c >= min && 32 * c > qx * x && 32 * c > qy * y;
}

constexpr bool IsRed(int r, int g, int b, const ColourRule& rule) {
  return Dominates(r, g, rule.red_over_green_q5, b, rule.red_over_blue_q5, rule.red_min);
}
constexpr bool IsGreen(int r, int g, int b, const ColourRule& rule) {
  return Dominates(g, r, rule.green_over_red_q5, b, rule.green_over_blue_q5, rule.green_min);
}
constexpr bool IsBlue(int r, int g, int b, const ColourRule& rule) {
  return Dominates(b, r, rule.blue_q5, g, rule.blue_q5, rule.blue_min);
}

constexpr MainComponent ClassifyPixel(int r, int g, int b, const ColourRule& rule) {
  if (IsRed(r, g, b, rule)) return MainComponent::kRed;
  if (IsGreen(r, g, b, rule)) return MainComponent::kGreen;
  if (IsBlue(r, g, b, rule)) return MainComponent::kBlue;
  return MainComponent::kNone;
}

}  // namespace mdock::vision
