// The frame's white balance from its near-grey pixels, and the colour rule adapted to it.
#include "mdock/vision/white_balance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace mdock::vision {
namespace {

// A frame of greys from dark to bright under a cast (R x cr, B x cb), with a saturated
// red and green square that must not move the estimate.
std::vector<std::uint8_t> CastFrame(int w, int h, double cr, double cb) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(v) * w + u) * 3];
      const double grey = 40 + 180.0 * u / w;
      p[0] = static_cast<std::uint8_t>(std::min(255.0, grey * cr));
      p[1] = static_cast<std::uint8_t>(grey);
      p[2] = static_cast<std::uint8_t>(std::min(255.0, grey * cb));
      if (v < h / 4 && u < w / 4) p[0] = 220, p[1] = 30, p[2] = 30;
      if (v > 3 * h / 4 && u > 3 * w / 4) p[0] = 30, p[1] = 200, p[2] = 40;
    }
  }
  return rgb;
}

TEST(WhiteBalance, GreysUnderACastGiveItsInverseAndColoursDoNotCount) {
  const std::vector<std::uint8_t> rgb = CastFrame(320, 240, 1.1, 0.92);
  const ImageView view = ImageView::Packed(rgb.data(), 320, 240, PixelFormat::kRgb888);
  const WhiteBalance wb = EstimateWhiteBalance(view, 8, 2.0);
  EXPECT_GT(wb.samples, 500);
  EXPECT_NEAR(wb.gain_r, 1 / 1.1, 0.01);
  EXPECT_NEAR(wb.gain_b, 1 / 0.92, 0.015);
}

TEST(WhiteBalance, GainsAreBoundedAndTooFewGreysGiveNone) {
  const std::vector<std::uint8_t> rgb = CastFrame(320, 240, 1.1, 0.92);
  const ImageView view = ImageView::Packed(rgb.data(), 320, 240, PixelFormat::kRgb888);
  const WhiteBalance bounded = EstimateWhiteBalance(view, 8, 1.05);
  EXPECT_DOUBLE_EQ(bounded.gain_r, 1 / 1.05);
  EXPECT_DOUBLE_EQ(bounded.gain_b, 1.05);
  std::vector<std::uint8_t> red(64 * 64 * 3);
  for (std::size_t i = 0; i < red.size(); i += 3) red[i] = 200, red[i + 1] = 20, red[i + 2] = 20;
  const WhiteBalance none =
      EstimateWhiteBalance(ImageView::Packed(red.data(), 64, 64, PixelFormat::kRgb888), 4, 2.0);
  EXPECT_EQ(none.samples, 0);
  EXPECT_EQ(none.gain_r, 1.0);
  EXPECT_EQ(none.gain_b, 1.0);
}

// The adapted rule on raw channels classifies as the rule on corrected ones, and no ratio
// falls below the floor (or its own value, when that is lower).
TEST(WhiteBalance, TheAdaptedRuleIsTheRuleOnCorrectedChannels) {
  const ColourRule rule = ColourRule::FromRatios(1.75, 2.0, 1.25, 1.25, 30, 20);
  WhiteBalance wb;
  wb.gain_r = 0.8;
  wb.gain_b = 1.25;
  const ColourRule adapted = AdaptColourRule(rule, wb, 1.1);
  EXPECT_EQ(adapted.red_over_green_q5, 70);   // 56 / 0.8
  EXPECT_EQ(adapted.red_over_blue_q5, 100);   // 64 x 1.25 / 0.8
  EXPECT_EQ(adapted.green_over_red_q5, 36);   // 40 x 0.8 = 32, held at the floor 1.1 x 32
  EXPECT_EQ(adapted.green_over_blue_q5, 50);  // 40 x 1.25
  EXPECT_EQ(adapted.red_min, 38);             // 30 / 0.8
  // A ratio already below the floor is not raised to it, only kept from falling further.
  ColourRule low = rule;
  low.green_over_red_q5 = 34;
  EXPECT_EQ(AdaptColourRule(low, wb, 1.1).green_over_red_q5, 34);
  EXPECT_EQ(AdaptColourRule(rule, WhiteBalance{}, 1.1), rule);
}

}  // namespace
}  // namespace mdock::vision
