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
  EXPECT_EQ(ColourRule::FromRatio(1.5, 0).ratio_q5, 48);
  EXPECT_DOUBLE_EQ(ColourRule::FromRatio(1.5, 0).ratio(), 1.5);
  const ColourRule r = ColourRule::FromRatio(2.0, 0);
  EXPECT_EQ(ClassifyPixel(201, 100, 0, r), MainComponent::kRed);
  EXPECT_EQ(ClassifyPixel(200, 100, 0, r), MainComponent::kNone);  // strictly greater
}

}  // namespace
}  // namespace mdock::vision
