// The detector's result as the features the controllers act on.
#include "mdock/control/features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdock/geometry/benchmark_projection.hpp"

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTilt = 15 * kDeg;

geometry::CameraIntrinsics Camera() {
  return geometry::IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg);
}

vision::Detection Found(double uh, double vh, double kh, int su) {
  vision::Detection d;
  d.status = vision::DetectStatus::kFound;
  d.uh_px = uh;
  d.vh_px = vh;
  d.kh = kh;
  d.su_px = su;
  d.kh_roll_corrected = kh;
  return d;
}

TEST(Features, NotFoundGivesNothing) {
  vision::Detection d = Found(300.0, 200.0, 0.05, 120);
  for (vision::DetectStatus status :
       {vision::DetectStatus::kNoCandidates, vision::DetectStatus::kGroupTooSmall,
        vision::DetectStatus::kTooFewBorderPoints, vision::DetectStatus::kPoorBorderFit,
        vision::DetectStatus::kNotAChecker, vision::DetectStatus::kInvalidImage}) {
    d.status = status;
    const Features f = FeaturesFromDetection(d, Camera(), kTilt);
    EXPECT_FALSE(f.found) << vision::ToString(status);
    EXPECT_EQ(f.uh_px, 0.0);
    EXPECT_EQ(f.kh, 0.0);
    EXPECT_EQ(f.su_px, 0.0);
    EXPECT_FALSE(FeaturesUsable(f));
  }
}

TEST(Features, RawKhWhenTheVerticalBorderWasNotMeasured) {
  vision::Detection d = Found(412.25, 180.5, -0.0375, 143);
  d.kv = 0.3;  // ignored: not measured
  d.kv_measured = false;
  const Features f = FeaturesFromDetection(d, Camera(), kTilt);
  EXPECT_TRUE(f.found);
  EXPECT_EQ(f.uh_px, 412.25);
  EXPECT_EQ(f.vh_px, 180.5);
  EXPECT_EQ(f.kh, -0.0375);
  EXPECT_EQ(f.su_px, 143.0);
  EXPECT_TRUE(FeaturesUsable(f));
}

TEST(Features, RollCorrectedKhWhenTheVerticalBorderWasMeasured) {
  const geometry::CameraIntrinsics c = Camera();
  // Anywhere in the image: kh with the roll the vertical border shows removed.
  for (double uh : {100.0, 319.5, 560.0}) {
    for (double kv : {-0.03, 0.0, 0.02}) {
      vision::Detection d = Found(uh, 150.0, 0.04, 90);
      d.kv = kv;
      d.kv_measured = true;
      const double roll = geometry::RollFromVerticalSlope(c, kTilt, uh, 150.0, kv);
      const Features f = FeaturesFromDetection(d, c, kTilt);
      EXPECT_TRUE(f.found);
      EXPECT_DOUBLE_EQ(f.kh, geometry::RollCorrectedSlope(0.04, roll)) << uh << " " << kv;
      EXPECT_EQ(f.uh_px, uh);
      EXPECT_EQ(f.su_px, 90.0);
    }
  }
  // At the principal point the unrolled camera images the vertical border vertical: a
  // camera rolled by 1 deg shows kv = tan(-1 deg) and kh turned by +1 deg, and the
  // features give the unrolled kh back.
  const double roll = 1.0 * kDeg, kh_unrolled = -0.012;
  vision::Detection d = Found(c.u0_px, c.v0_px, std::tan(std::atan(kh_unrolled) + roll), 200);
  d.kv = std::tan(-roll);
  d.kv_measured = true;
  EXPECT_NEAR(FeaturesFromDetection(d, c, kTilt).kh, kh_unrolled, 1e-12);
  // Off the centre column the nominal vertical leans (perspective of the tilted camera):
  // a border measured exactly along it means no roll, whatever the raw slope.
  vision::Detection off = Found(520.0, 90.0, 0.031, 150);
  off.kv = geometry::NominalVerticalSlope(c, kTilt, 520.0, 90.0);
  off.kv_measured = true;
  ASSERT_GT(off.kv, 0.05);
  EXPECT_NEAR(FeaturesFromDetection(off, c, kTilt).kh, 0.031, 1e-12);
}

TEST(Features, UsableOnlyWhenFoundFiniteAndSuPositive) {
  Features f;
  EXPECT_FALSE(FeaturesUsable(f));  // not found
  f = {true, 320.0, 200.0, 0.01, 80.0};
  EXPECT_TRUE(FeaturesUsable(f));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    Features g = f;
    g.uh_px = bad;
    EXPECT_FALSE(FeaturesUsable(g));
    g = f;
    g.vh_px = bad;
    EXPECT_FALSE(FeaturesUsable(g));
    g = f;
    g.kh = bad;
    EXPECT_FALSE(FeaturesUsable(g));
    g = f;
    g.su_px = bad;
    EXPECT_FALSE(FeaturesUsable(g));
  }
  f.su_px = 0.0;
  EXPECT_FALSE(FeaturesUsable(f));
  f.su_px = -3.0;
  EXPECT_FALSE(FeaturesUsable(f));
  f.su_px = 1.0;
  EXPECT_TRUE(FeaturesUsable(f));
  f.found = false;
  EXPECT_FALSE(FeaturesUsable(f));
}

}  // namespace
}  // namespace mdock::control
