// Fitting the colour model to a benchmark's samples, and sampling them from a frame.
#include "mdock/vision/colour_calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace mdock::vision {
namespace {

std::uint8_t Clamp(double x) { return static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0)); }

// `n` pixels of colour c under brightness 0.4..1.2 and 2 % noise a channel.
std::vector<Rgb> Around(const double (&c)[3], int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> light(0.4, 1.2);
  std::normal_distribution<double> noise(1.0, 0.02);
  std::vector<Rgb> out;
  for (int i = 0; i < n; ++i) {
    const double l = light(rng);
    out.push_back(Rgb{Clamp(c[0] * l * noise(rng)), Clamp(c[1] * l * noise(rng)),
                      Clamp(c[2] * l * noise(rng))});
  }
  return out;
}

ColourSamples BluishGreenBenchmark(std::mt19937& rng) {
  ColourSamples s;
  const double red[3] = {190, 60, 45}, green[3] = {50, 130, 95}, plate[3] = {200, 200, 200};
  s.red = Around(red, 4000, rng);
  s.green = Around(green, 4000, rng);  // G/B 1.37: the paper's 1.5 never calls it green
  s.plate = Around(plate, 4000, rng);
  return s;
}

TEST(ColourCalibration, FitsABluishGreenThePapersRuleMisses) {
  std::mt19937 rng(3);
  const ColourSamples s = BluishGreenBenchmark(rng);
  EXPECT_LT(FractionClassified(s.green, ColourRule::FromRatio(1.5, 40), MainComponent::kGreen),
            0.01);
  const ColourFit fit = FitColourRule(s);
  EXPECT_GE(fit.red_coverage, 0.995);
  EXPECT_GE(fit.green_coverage, 0.995);
  EXPECT_LE(fit.plate_classified, 0.01);
  // Midway (in ratio) between the plate and the blocks where they leave room.
  EXPECT_EQ(fit.red_over_green_by, "margin");
  EXPECT_EQ(fit.green_over_blue_by, "margin");
  EXPECT_GT(fit.rule.green_over_blue_q5, 32 * 1.05);
  EXPECT_LT(fit.rule.green_over_blue_q5, 32 * 1.2);
  // Fresh samples of the same benchmark: classified as well.
  std::mt19937 other(4);
  const ColourSamples t = BluishGreenBenchmark(other);
  EXPECT_GE(FractionClassified(t.green, fit.rule, MainComponent::kGreen), 0.99);
  EXPECT_GE(FractionClassified(t.red, fit.rule, MainComponent::kRed), 0.99);
}

// A plate as green as the green blocks bounds the ratio from below: the model keeps the
// plate out and says the plate set it.
TEST(ColourCalibration, APlateAsColouredAsABlockBoundsTheRatio) {
  std::mt19937 rng(5);
  ColourSamples s = BluishGreenBenchmark(rng);
  const double greenish_plate[3] = {150, 180, 150};  // G/R 1.2 and G/B 1.2
  s.plate = Around(greenish_plate, 4000, rng);
  const ColourFit fit = FitColourRule(s);
  EXPECT_EQ(fit.green_over_red_by, "margin");
  EXPECT_EQ(fit.green_over_blue_by, "plate");
  EXPECT_LE(fit.plate_classified, 0.011);
  EXPECT_LT(fit.green_coverage, 0.99);  // what cannot be told from the plate is not green
}

TEST(ColourCalibration, NoSamplesOrBadOptionsAreRefusedByName) {
  ColourSamples empty;
  try {
    FitColourRule(empty);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no red block samples"), std::string::npos) << m;
    EXPECT_NE(m.find("no plate samples"), std::string::npos) << m;
  }
  ColourFitOptions o;
  o.coverage = 1.5;
  o.min_ratio = std::nan("");
  const auto problems = o.Validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("coverage"), std::string::npos);
  EXPECT_NE(problems[1].find("min_ratio"), std::string::npos);
}

// On a drawn checker (red upper left and lower right) the samples fall inside the blocks
// and on the plate around them, as the detection's geometry puts them.
TEST(ColourCalibration, SamplesFallInsideTheBlocksAndOnThePlate) {
  const int w = 320, h = 240, cu = 160, cv = 120, half = 30;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3, 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(v) * w + u) * 3];
      const int x = u - cu, y = v - cv;  // pixel u covers [u - cu, u - cu + 1) of the plate
      const bool in = x >= -half && x < half && y >= -half && y < half;
      const bool plate = x >= -42 && x < 42 && y >= -42 && y < 42;
      if (in) {
        const bool red = (x < 0) == (y < 0);
        p[0] = red ? 200 : 30;
        p[1] = red ? 30 : 170;
        p[2] = 40;
      } else if (plate) {
        p[0] = p[1] = p[2] = 230;
      } else {
        p[0] = 20, p[1] = 20, p[2] = 200;  // blue background: on no list
      }
    }
  }
  const ImageView view = ImageView::Packed(rgb.data(), w, h, PixelFormat::kRgb888);
  ColourSamples s;
  SampleBenchmarkColours(view, PlateFromDetection(cu - 0.5, cv - 0.5, 2 * half, 0.0, 0.0), {}, &s);
  ASSERT_GT(s.red.size(), 100u);
  ASSERT_EQ(s.red.size(), s.green.size());
  ASSERT_GT(s.plate.size(), 20u);
  for (const Rgb& p : s.red) EXPECT_EQ(p.r, 200);
  for (const Rgb& p : s.green) EXPECT_EQ(p.g, 170);
  for (const Rgb& p : s.plate) EXPECT_EQ(p.b, 230);
}

}  // namespace
}  // namespace mdock::vision
