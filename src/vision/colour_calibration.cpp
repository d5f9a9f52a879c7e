#include "mdock/vision/colour_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "mdock/util/fail.hpp"
#include "mdock/util/fields.hpp"

namespace mdock::vision {

namespace {

// The largest ratio_q5 (<= 128) with 32 c > q x; -1 when none (c = 0).
int LargestPassingQ5(int c, int x) {
  if (c <= 0) return -1;
  if (x <= 0) return 128;
  return std::min(128, (32 * c - 1) / x);
}

// The k-th smallest of values (0-based, clamped), values copied.
int Quantile(std::vector<int> values, double fraction) {
  if (values.empty()) return 0;
  const auto k =
      static_cast<std::size_t>(std::clamp(std::floor(fraction * static_cast<double>(values.size())),
                                          0.0, static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

struct ColourFitState {
  int q_over[2];  // over the first and the second other channel
  int min;
  int lower[2];  // each ratio's least allowed value
  std::string by[2];
};

// One colour's test: main channel `c`, others `x` and `y` (channel indices 0 R, 1 G, 2 B).
ColourFitState FitOne(const std::vector<Rgb>& block, const std::vector<Rgb>& plate, int c, int x,
                      int y, const ColourFitOptions& o) {
  auto ch = [](const Rgb& p, int i) { return i == 0 ? p.r : (i == 1 ? p.g : p.b); };
  const int floor_q5 = static_cast<int>(std::ceil(o.min_ratio * 32.0 - 1e-9));
  ColourFitState s{};
  // A third of the allowed misses to each of the three conditions, to start with.
  const double miss = (1.0 - o.coverage) / 3.0;
  std::vector<int> mains;
  for (const Rgb& p : block) mains.push_back(ch(p, c));
  // Half the blocks' dim end: a block in deeper shade than the samples saw still passes.
  s.min = std::clamp(Quantile(mains, miss) / 2, o.min_intensity_floor, 255);
  const int others[2] = {x, y};
  for (int k = 0; k < 2; ++k) {
    std::vector<int> block_q, plate_q;
    for (const Rgb& p : block) block_q.push_back(LargestPassingQ5(ch(p, c), ch(p, others[k])));
    for (const Rgb& p : plate) {
      if (ch(p, c) >= s.min) plate_q.push_back(LargestPassingQ5(ch(p, c), ch(p, others[k])));
    }
    // The plate's pixels pass a ratio q when q <= their largest: keep all but plate_pass
    // of them out.
    const int plate_lower = plate_q.empty() ? 32 : Quantile(plate_q, 1.0 - o.plate_pass) + 1;
    s.lower[k] = std::clamp(std::max(plate_lower, floor_q5), 32, 128);
    // Between the plate's bound and the blocks' dim end, midway in ratio (geometric mean):
    // the margin either side is the same factor, for paints and light the samples missed.
    const int wanted = Quantile(block_q, miss);
    if (wanted > s.lower[k]) {
      s.q_over[k] = std::clamp(
          static_cast<int>(std::lround(std::sqrt(static_cast<double>(wanted) * s.lower[k]))),
          s.lower[k], 128);
      s.by[k] = "margin";
    } else {
      s.q_over[k] = s.lower[k];
      s.by[k] = plate_lower >= floor_q5 ? "plate" : "floor";
    }
  }
  // Loosen whichever condition excludes the most samples until the coverage is reached.
  const double n = static_cast<double>(block.size());
  for (int step = 0; step < 512; ++step) {
    int pass = 0, fail_only[3] = {0, 0, 0};
    for (const Rgb& p : block) {
      const bool a = 32 * ch(p, c) > s.q_over[0] * ch(p, x);
      const bool b = 32 * ch(p, c) > s.q_over[1] * ch(p, y);
      const bool m = ch(p, c) >= s.min;
      if (a && b && m) {
        ++pass;
      } else {
        fail_only[0] += !a;
        fail_only[1] += !b;
        fail_only[2] += !m;
      }
    }
    if (pass >= o.coverage * n) break;
    int worst = -1;
    for (int k = 0; k < 3; ++k) {
      const bool can = k < 2 ? s.q_over[k] > s.lower[k] : s.min > o.min_intensity_floor;
      if (can && (worst < 0 || fail_only[k] > fail_only[worst])) worst = k;
    }
    if (worst < 0 || fail_only[worst] == 0) break;
    if (worst < 2) {
      --s.q_over[worst];
      if (s.q_over[worst] == s.lower[worst] && s.by[worst] == "margin") {
        s.by[worst] = s.lower[worst] == floor_q5 ? "floor" : "plate";
      }
    } else {
      --s.min;
    }
  }
  return s;
}

}  // namespace

std::vector<std::string> ColourFitOptions::Validate() const {
  std::vector<std::string> p;
  util::CheckRange(p, "coverage", coverage, 0.5, 1.0, util::Bound::kClosed, util::Bound::kClosed);
  util::CheckRange(p, "plate_pass", plate_pass, 0.0, 0.5, util::Bound::kClosed,
                   util::Bound::kClosed);
  util::CheckRange(p, "min_ratio", min_ratio, 1.0, 4.0, util::Bound::kClosed, util::Bound::kClosed);
  util::CheckRange(p, "min_intensity_floor", min_intensity_floor, 0, 255, util::Bound::kClosed,
                   util::Bound::kClosed);
  return p;
}

double FractionClassified(const std::vector<Rgb>& pixels, const ColourRule& rule,
                          MainComponent colour) {
  if (pixels.empty()) return 0.0;
  std::size_t n = 0;
  for (const Rgb& p : pixels) {
    const MainComponent m = ClassifyPixel(p.r, p.g, p.b, rule);
    n += colour == MainComponent::kNone ? (m == MainComponent::kRed || m == MainComponent::kGreen)
                                        : m == colour;
  }
  return static_cast<double>(n) / static_cast<double>(pixels.size());
}

ColourFit FitColourRule(const ColourSamples& samples, const ColourFitOptions& options) {
  std::vector<std::string> problems = options.Validate();
  if (samples.red.empty()) problems.push_back("no red block samples");
  if (samples.green.empty()) problems.push_back("no green block samples");
  if (samples.plate.empty()) problems.push_back("no plate samples");
  if (!problems.empty()) {
    std::string message = "colour fit: ";
    for (std::size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
    util::FailInvalidArgument(message);
  }
  const ColourFitState red = FitOne(samples.red, samples.plate, 0, 1, 2, options);
  const ColourFitState green = FitOne(samples.green, samples.plate, 1, 0, 2, options);
  ColourFit fit;
  fit.rule.red_over_green_q5 = red.q_over[0];
  fit.rule.red_over_blue_q5 = red.q_over[1];
  fit.rule.red_min = red.min;
  fit.rule.green_over_red_q5 = green.q_over[0];
  fit.rule.green_over_blue_q5 = green.q_over[1];
  fit.rule.green_min = green.min;
  fit.red_over_green_by = red.by[0];
  fit.red_over_blue_by = red.by[1];
  fit.green_over_red_by = green.by[0];
  fit.green_over_blue_by = green.by[1];
  fit.red_coverage = FractionClassified(samples.red, fit.rule, MainComponent::kRed);
  fit.green_coverage = FractionClassified(samples.green, fit.rule, MainComponent::kGreen);
  fit.plate_classified = FractionClassified(samples.plate, fit.rule, MainComponent::kNone);
  return fit;
}

PointPx PlateToImage::operator()(double x, double y) const {
  const double u = h[0] * x + h[1] * y + h[2];
  const double v = h[3] * x + h[4] * y + h[5];
  const double w = h[6] * x + h[7] * y + h[8];
  return PointPx{static_cast<float>(u / w), static_cast<float>(v / w)};
}

PlateToImage PlateFromDetection(double uh_px, double vh_px, double su_px, double kh, double kv) {
  const double half = 0.5 * su_px;
  PlateToImage p;
  // x along H_GS: (half, half kh) a unit; y along the vertical border: (half kv, half).
  p.h[0] = half;
  p.h[1] = half * kv;
  p.h[2] = uh_px;
  p.h[3] = half * kh;
  p.h[4] = half;
  p.h[5] = vh_px;
  p.h[6] = 0;
  p.h[7] = 0;
  p.h[8] = 1;
  return p;
}

void SampleBenchmarkColours(const ImageView& image, const PlateToImage& plate,
                            const WhiteBalance& wb, ColourSamples* out) {
  // About one sample a pixel: the plate unit's length in pixels sets the grid.
  const PointPx o = plate(0, 0), ex = plate(1, 0), ey = plate(0, 1);
  const double unit_px =
      std::max(std::hypot(ex.u - o.u, ex.v - o.v), std::hypot(ey.u - o.u, ey.v - o.v));
  if (!(unit_px > 0.5 && unit_px < 1e5)) return;
  const int steps = std::max(2, static_cast<int>(std::ceil(0.4 * unit_px)));
  auto sample = [&](double x, double y, std::vector<Rgb>& into) {
    const PointPx p = plate(x, y);
    const int u = static_cast<int>(std::lround(p.u)), v = static_cast<int>(std::lround(p.v));
    if (!(u >= 0 && v >= 0 && u < image.width_px && v < image.height_px)) return;
    into.push_back(ApplyWhiteBalance(DecodePixel(image, u, v), wb));
  };
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      const double a = 0.3 + 0.4 * i / steps, b = 0.3 + 0.4 * j / steps;
      sample(-a, -b, out->red);  // red: upper left and lower right
      sample(a, b, out->red);
      sample(a, -b, out->green);
      sample(-a, b, out->green);
    }
  }
  const int plate_steps = std::max(2, static_cast<int>(std::ceil(0.15 * unit_px)));
  for (int i = 0; i <= plate_steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      const double a = 1.1 + 0.15 * i / plate_steps, b = -0.5 + 1.0 * j / steps;
      sample(-a, b, out->plate);
      sample(a, b, out->plate);
    }
  }
}

}  // namespace mdock::vision
