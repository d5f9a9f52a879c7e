#include "mdock/control/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

Calibration Hand(std::vector<CalibrationEntry> flist, bool prepare = true) {
  Calibration c;
  c.flist = std::move(flist);
  if (prepare) PrepareLookup(c);
  return c;
}

// The literal Remark 2 condition, to compare against.
bool Brute(const Calibration& c, double kh, double su) {
  for (const CalibrationEntry& e : c.flist) {
    if (std::fabs(kh) >= std::fabs(e.kh) && su >= e.su_px) return true;
  }
  return false;
}

TEST(Calibration, C2ExactEqualityCounts) {
  const Calibration c = Hand({{0.05, 150}, {0.0, 200}, {-0.10, 120}});
  EXPECT_TRUE(WithinCriterionDistance(c, 0.0, 200));    // |kh| = |kh_1|, su = su_1
  EXPECT_TRUE(WithinCriterionDistance(c, -0.05, 150));  // sign of kh does not matter
  EXPECT_TRUE(WithinCriterionDistance(c, 0.10, 120));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0, 199.999));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0499, 199));  // only the kh = 0 entry qualifies
  EXPECT_TRUE(WithinCriterionDistance(c, 0.0499, 200));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0999, 149));
  EXPECT_TRUE(WithinCriterionDistance(c, 0.5, 120));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.5, 119));
}

TEST(Calibration, C2KhBelowEveryEntryIsNeverWithin) {
  const Calibration c = Hand({{0.02, 150}, {-0.04, 120}});
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0, 1e6));
  EXPECT_FALSE(WithinCriterionDistance(c, -0.0199, 1e6));
  EXPECT_TRUE(WithinCriterionDistance(c, -0.02, 150));
}

TEST(Calibration, C2NonFiniteIsNotWithin) {
  const Calibration c = Hand({{0.0, 150}});
  EXPECT_FALSE(WithinCriterionDistance(c, NAN, 200));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0, NAN));
  EXPECT_FALSE(WithinCriterionDistance(c, 0.0, -INFINITY));
}

TEST(Calibration, LookupMatchesTheLiteralConditionAndTheScan) {
  const Calibration prepared = Hand(
      {{0.03, 180}, {-0.07, 140}, {0.01, 210}, {0.07, 150}, {-0.12, 100}, {0.2, 130}, {0.0, 230}});
  const Calibration scan = Hand(prepared.flist, /*prepare=*/false);
  ASSERT_EQ(prepared.lookup.abs_kh_ascending.size(), 7u);
  for (std::size_t i = 1; i < 7; ++i) {
    EXPECT_LE(prepared.lookup.abs_kh_ascending[i - 1], prepared.lookup.abs_kh_ascending[i]);
    EXPECT_LE(prepared.lookup.su_prefix_min_px[i], prepared.lookup.su_prefix_min_px[i - 1]);
  }
  int within = 0;
  for (double kh = -0.25; kh <= 0.25; kh += 0.0025) {
    for (double su = 90; su <= 240; su += 2.5) {
      const bool b = Brute(prepared, kh, su);
      EXPECT_EQ(WithinCriterionDistance(prepared, kh, su), b) << kh << " " << su;
      EXPECT_EQ(WithinCriterionDistance(scan, kh, su), b) << kh << " " << su;
      within += b;
    }
  }
  EXPECT_GT(within, 100);
}

TEST(Calibration, ValidateNamesEachBadField) {
  Calibration c = Hand({{0.0, 200}, {NAN, 150}, {0.1, -3}, {0.2, 0}});
  c.matching_distance_m = -1;
  c.seu_px = NAN;
  const std::vector<std::string> e = c.Validate();
  auto has = [&](const std::string& prefix) {
    for (const std::string& s : e) {
      if (s.rfind(prefix, 0) == 0) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("matching_distance_m:"));
  EXPECT_TRUE(has("seu_px:"));
  EXPECT_TRUE(has("flist[1].kh:"));
  EXPECT_TRUE(has("flist[2].su_px:"));
  EXPECT_TRUE(has("flist[3].su_px:"));
  EXPECT_FALSE(has("flist[0]"));
  EXPECT_EQ(e.size(), 5u);
  EXPECT_FALSE(Calibration{}.Validate().empty());  // no flist
  EXPECT_EQ(Calibration{}.Validate().front().rfind("flist:", 0), 0u);
}

TEST(Calibration, ValidateCatchesAStaleLookupAndSwappedDistances) {
  Calibration c = Hand({{0.0, 200}, {0.1, 150}});
  EXPECT_TRUE(c.Validate().empty());
  c.flist.push_back({0.2, 100});
  ASSERT_EQ(c.Validate().size(), 1u);
  EXPECT_EQ(c.Validate()[0].rfind("lookup:", 0), 0u);
  EXPECT_TRUE(WithinCriterionDistance(c, 0.2, 100));  // falls back to the scan
  PrepareLookup(c);
  c.criterion_distance_m = 0.8;
  ASSERT_EQ(c.Validate().size(), 1u);
  EXPECT_EQ(c.Validate()[0].rfind("criterion_distance_m:", 0), 0u);
}

TEST(Calibration, ModelCalibrationSeparatesNearFromFar) {
  const geometry::CameraIntrinsics cam = geometry::IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg);
  const geometry::CameraMount m{15 * kDeg, 0.12};
  const double length = 0.12;
  const Calibration c = ModelCalibration(cam, m, length, 0.6, 0.3);
  EXPECT_TRUE(c.Validate().empty());
  EXPECT_EQ(c.flist.size(), 25u);  // 0, +-12 steps of 2.5 deg
  EXPECT_NEAR(c.seu_px, geometry::PredictFeatures(cam, m, {0, 0.3, M_PI / 2}, length).su_px, 1e-9);
  // Pointing at Ih with the entry turned by up to 30 deg: within at 0.55 m, not at 0.7 m.
  for (double off_deg : {0.0, 5.0, -12.0, 20.0, 29.0}) {
    const auto near =
        geometry::PredictFeatures(cam, m, {0, 0.55, M_PI / 2 + off_deg * kDeg}, length);
    const auto far = geometry::PredictFeatures(cam, m, {0, 0.7, M_PI / 2 + off_deg * kDeg}, length);
    EXPECT_TRUE(WithinCriterionDistance(c, near.kh, near.su_px)) << off_deg;
    EXPECT_FALSE(WithinCriterionDistance(c, far.kh, far.su_px)) << off_deg;
  }
  EXPECT_THROW(ModelCalibration(cam, m, 0.0, 0.6, 0.3), std::invalid_argument);
  EXPECT_THROW(ModelCalibration(cam, m, 0.1, 0.6, 0.3, 0.5, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mdock::control
