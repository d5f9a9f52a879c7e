#include "mdock/vision/colour_rule.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mdock::vision {
namespace {

const ColourRule kDefault = ColourRule::FromRatio(1.5, 40);

TEST(ColourRule, BenchmarkColoursAreRedAndGreen) {
  EXPECT_EQ(ClassifyPixel(200, 35, 40, kDefault), MainComponent::kRed);
  EXPECT_EQ(ClassifyPixel(40, 170, 60, kDefault), MainComponent::kGreen);
  EXPECT_EQ(ClassifyPixel(30, 40, 160, kDefault), MainComponent::kBlue);
}

TEST(ColourRule, GreyWhiteDarkAndSaturatedAreNothing) {
  EXPECT_EQ(ClassifyPixel(128, 128, 128, kDefault), MainComponent::kNone);
  EXPECT_EQ(ClassifyPixel(255, 255, 255, kDefault), MainComponent::kNone);
  EXPECT_EQ(ClassifyPixel(30, 5, 5, kDefault), MainComponent::kNone);     // too dark
  EXPECT_EQ(ClassifyPixel(255, 250, 0, kDefault), MainComponent::kNone);  // yellow
  EXPECT_EQ(ClassifyPixel(255, 200, 255, kDefault), MainComponent::kNone);
}

// From dim (gain 0.6) to bright (1.3) light and under +-15 % casts per channel, the
// benchmark colours keep their class and grey never gets one.
TEST(ColourRule, DefaultHoldsOverGainAndColourCast) {
  const int colours[][3] = {
      {200, 35, 40}, {40, 170, 60}, {128, 128, 128}, {230, 230, 230}, {60, 60, 60}};
  const MainComponent expected[] = {MainComponent::kRed, MainComponent::kGreen,
                                    MainComponent::kNone, MainComponent::kNone,
                                    MainComponent::kNone};
  for (double gain : {0.6, 0.8, 1.0, 1.3}) {
    for (double cr : {0.85, 1.0, 1.15}) {
      for (double cg : {0.85, 1.0, 1.15}) {
        for (double cb : {0.85, 1.0, 1.15}) {
          for (int k = 0; k < 5; ++k) {
            auto ch = [&](int c, double cast) {
              return std::min(255, static_cast<int>(std::lround(colours[k][c] * gain * cast)));
            };
            EXPECT_EQ(ClassifyPixel(ch(0, cr), ch(1, cg), ch(2, cb), kDefault), expected[k])
                << "colour " << k << " gain " << gain << " cast " << cr << "," << cg << "," << cb;
          }
        }
      }
    }
  }
}

TEST(ColourRule, RatioIsQuantisedToThirtySeconds) {
  EXPECT_EQ(ColourRule::FromRatio(1.5, 0).red_over_green_q5, 48);
  EXPECT_TRUE(ColourRule::FromRatio(1.5, 0).IsUniform());
  const ColourRule r = ColourRule::FromRatio(2.0, 0);
  EXPECT_EQ(ClassifyPixel(201, 100, 0, r), MainComponent::kRed);
  EXPECT_EQ(ClassifyPixel(200, 100, 0, r), MainComponent::kNone);  // strictly greater
}

// Each pair has its own ratio: a bluish green passes over blue by less than over red, and
// the minimum is the colour's own.
TEST(ColourRule, EachPairHasItsOwnRatioAndEachColourItsMinimum) {
  const ColourRule r = ColourRule::FromRatios(1.5, 2.0, 1.4, 1.1, 50, 20);
  EXPECT_EQ(ClassifyPixel(47, 69, 56, r), MainComponent::kGreen);  // RAL 6005: G/R 1.47, G/B 1.23
  EXPECT_EQ(ClassifyPixel(69, 47, 56, r), MainComponent::kNone);   // R/G 1.47 < 1.5
  EXPECT_EQ(ClassifyPixel(150, 90, 75, r), MainComponent::kNone);  // R/B exactly 2: not over it
  EXPECT_EQ(ClassifyPixel(150, 90, 74, r), MainComponent::kRed);   // R/G 1.67, R/B 2.03
  EXPECT_EQ(ClassifyPixel(30, 60, 40, r), MainComponent::kGreen);  // dark, above green's 20
  EXPECT_EQ(ClassifyPixel(45, 5, 5, r), MainComponent::kNone);     // below red's 50
  // The paper's form is the special case of equal ratios and minimums.
  EXPECT_EQ(ColourRule::FromRatios(1.5, 1.5, 1.5, 1.5, 40, 40), ColourRule::FromRatio(1.5, 40));
}

}  // namespace
}  // namespace mdock::vision
