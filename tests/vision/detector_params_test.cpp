#include "mdock/vision/detector_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mdock/vision/detector.hpp"

namespace mdock::vision {
namespace {

TEST(DetectorParams, DefaultsAreValidAndFollowThePaper) {
  const DetectorParams p;
  EXPECT_TRUE(p.Validate().empty());
  EXPECT_EQ(p.check_offset_px, 8);
  EXPECT_EQ(p.min_group_size, 32);
  EXPECT_EQ(p.border_offset_px, 2);
}

TEST(DetectorParams, EveryBadFieldIsReportedByName) {
  DetectorParams p;
  p.check_offset_px = 0;
  p.min_group_size = -1;
  p.dominance_ratio = std::nan("");
  p.min_intensity = 300;
  const auto errors = p.Validate();
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_NE(errors[0].find("check_offset_px"), std::string::npos);
  EXPECT_NE(errors[1].find("min_group_size"), std::string::npos);
  EXPECT_NE(errors[2].find("dominance_ratio"), std::string::npos);
  EXPECT_NE(errors[3].find("min_intensity"), std::string::npos);
}

// A large offset not above the check offset is no large offset: the search steps down.
TEST(DetectorParams, ALargeOffsetNotAboveTheCheckOffsetIsNotSearched) {
  DetectorParams p;
  p.check_offset_px = 12;
  EXPECT_TRUE(p.Validate().empty());
  EXPECT_EQ(p.NextCheckOffsetPx(12), 10);
  p.check_offset_px = 8;
  EXPECT_EQ(p.NextCheckOffsetPx(8), 12);
  EXPECT_EQ(p.NextCheckOffsetPx(12), 6);
  p.large_check_offset_px = 0;
  EXPECT_EQ(p.NextCheckOffsetPx(8), 6);
}

// The second look's green is never narrower than the first's, whatever a calibration set.
TEST(DetectorParams, TheSecondLooksGreenIsAtLeastAsWideAsTheFirsts) {
  DetectorParams p;
  p.green_over_red = 1.03125;
  p.green_over_blue = 1.0;
  p.green_min_intensity = 4;
  const ColourRule first = p.colour_rule(), second = p.second_look_rule();
  EXPECT_EQ(second.green_over_red_q5, first.green_over_red_q5);
  EXPECT_EQ(second.green_over_blue_q5, first.green_over_blue_q5);
  EXPECT_EQ(second.green_min, first.green_min);
  const ColourRule defaults = DetectorParams{}.second_look_rule();
  EXPECT_EQ(defaults.green_over_red_q5, 35);
  EXPECT_EQ(defaults.green_over_blue_q5, 34);
  EXPECT_EQ(defaults.red_over_green_q5, DetectorParams{}.colour_rule().red_over_green_q5);
}

TEST(DetectorParams, DetectorRefusesInvalidParameters) {
  DetectorParams p;
  p.dominance_ratio = 0.5;
  try {
    Detector d(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dominance_ratio"), std::string::npos);
  }
}

}  // namespace
}  // namespace mdock::vision
