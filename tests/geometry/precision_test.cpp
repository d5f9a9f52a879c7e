#include "mdock/geometry/precision.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::geometry {
namespace {

constexpr double kDeg = M_PI / 180.0;

PrecisionInputs Table1() {
  PrecisionInputs in;
  in.fov_diagonal_rad = 61 * kDeg;
  in.optical_deviation_rad = 1.5 * kDeg;
  in.tilt_rad = 15 * kDeg;
  return in;
}

TEST(Precision, Eq9IsTheUniformVarianceOfTheSubTeamCentre) {
  EXPECT_NEAR(SubTeamCentreVariance(8), 16.0 / 3.0, 1e-12);
}

TEST(Precision, Eq13IsTheUniformVarianceOfTheBorderRow) {
  EXPECT_NEAR(BorderRowVariance(2), 4.0 / 3.0, 1e-12);
}

TEST(Precision, Table1ReproducesEuAndEkOfSection41) {
  const PrecisionReport r = AnalysePrecision(Table1());
  EXPECT_NEAR(r.eu_px, 0.8165, 5e-5);
  EXPECT_NEAR(r.ek, 0.001383, 5e-7);
}

TEST(Precision, Table1ReproducesTheLateralOffsetBound) {
  EXPECT_NEAR(AnalysePrecision(Table1()).dxe_bound_cm, 0.817, 5e-4);
}

TEST(Precision, Eq16WithTable1GivesAbout1Point64DegreesNotThePapers096) {
  const double dalpha_deg = AnalysePrecision(Table1()).dalpha_bound_rad / kDeg;
  EXPECT_NEAR(dalpha_deg, 1.637, 2e-3);
  EXPECT_GT(dalpha_deg, 0.96 + 0.5);
}

TEST(Precision, Table1DockingIsFeasibleByEq8) {
  const PrecisionReport r = AnalysePrecision(Table1());
  EXPECT_NEAR(r.eq8_rhs_cm, 0.817 + 8.5, 1e-3);
  EXPECT_NEAR(r.eq8_lhs_cm, 19 * std::cos(r.dalpha_bound_rad) / 2, 1e-12);
  EXPECT_TRUE(r.feasible);
}

TEST(Precision, AWiderChildMakesDockingInfeasible) {
  PrecisionInputs in = Table1();
  in.child_width_cm = 18.5;
  EXPECT_FALSE(AnalysePrecision(in).feasible);
}

TEST(Precision, SlopeStdDevFallsWithBorderLength) {
  EXPECT_GT(SlopeStdDev(4.0 / 3.0, 40), SlopeStdDev(4.0 / 3.0, 203));
  // sum_{i=1..n} (i - n/2)^2 grows as n^3 / 12, so Ek ~ sqrt(12 Dvi / n^3).
  EXPECT_NEAR(SlopeStdDev(4.0 / 3.0, 1000), std::sqrt(16.0 / 1e9), 1e-6);
}

TEST(Precision, MoreCandidatePixelsTightenTheUhBound) {
  EXPECT_LT(UhStdDevBound(16.0 / 3.0, 64), UhStdDevBound(16.0 / 3.0, 32));
}

}  // namespace
}  // namespace mdock::geometry
