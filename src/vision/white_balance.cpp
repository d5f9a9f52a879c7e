#include "mdock/vision/white_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mdock::vision {

namespace {

constexpr int kMinSamples = 32;

struct Sums {
  std::int64_t r = 0, g = 0, b = 0;
  int n = 0;
};

// The gains from channel sums, bounded; `fallback` when too few pixels gave them.
WhiteBalance GainsOf(const Sums& s, double max_gain, const WhiteBalance& fallback) {
  if (s.n < kMinSamples || s.r <= 0 || s.b <= 0 || s.g <= 0) return fallback;
  WhiteBalance wb;
  wb.gain_r =
      std::clamp(static_cast<double>(s.g) / static_cast<double>(s.r), 1.0 / max_gain, max_gain);
  wb.gain_b =
      std::clamp(static_cast<double>(s.g) / static_cast<double>(s.b), 1.0 / max_gain, max_gain);
  wb.samples = s.n;
  return wb;
}

int Round255(double x) { return static_cast<int>(std::clamp(std::lround(x), 0L, 255L)); }

}  // namespace

WhiteBalance EstimateWhiteBalance(const ImageView& image, int step_px, double max_gain) {
  WhiteBalance none;
  if (image.Check() != ImageViewError::kOk || step_px < 1 || !(max_gain >= 1.0)) return none;
  const int first = step_px / 2;
  Sums grey;
  for (int v = first; v < image.height_px; v += step_px) {
    for (int u = first; u < image.width_px; u += step_px) {
      const Rgb c = DecodePixel(image, u, v);
      const int mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
      // Neither dark nor saturated, and near grey: coloured surfaces stay out of the mean.
      if (mx < 24 || mx > 245 || 5 * mn < 4 * mx) continue;
      grey.r += c.r;
      grey.g += c.g;
      grey.b += c.b;
      ++grey.n;
    }
  }
  return GainsOf(grey, max_gain, none);
}

ColourRule AdaptColourRule(const ColourRule& rule, const WhiteBalance& wb, double floor_ratio) {
  if (wb.gain_r == 1.0 && wb.gain_b == 1.0) return rule;
  const int floor_q5 = static_cast<int>(std::ceil(floor_ratio * 32.0 - 1e-9));
  auto scaled = [floor_q5](int q5, double factor) {
    const long q = std::lround(q5 * factor);
    return static_cast<int>(std::clamp<long>(q, std::max(32, std::min(q5, floor_q5)), 128));
  };
  ColourRule a = rule;
  // 32 r gain_r > q g  <=>  32 r > (q / gain_r) g; the others alike.
  a.red_over_green_q5 = scaled(rule.red_over_green_q5, 1.0 / wb.gain_r);
  a.red_over_blue_q5 = scaled(rule.red_over_blue_q5, wb.gain_b / wb.gain_r);
  a.green_over_red_q5 = scaled(rule.green_over_red_q5, wb.gain_r);
  a.green_over_blue_q5 = scaled(rule.green_over_blue_q5, wb.gain_b);
  a.red_min = Round255(rule.red_min / wb.gain_r);
  return a;
}

Rgb ApplyWhiteBalance(const Rgb& c, const WhiteBalance& wb) {
  Rgb o = c;
  o.r = static_cast<decltype(o.r)>(Round255(c.r * wb.gain_r));
  o.b = static_cast<decltype(o.b)>(Round255(c.b * wb.gain_b));
  return o;
}

}  // namespace mdock::vision
