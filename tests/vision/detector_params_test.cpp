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
