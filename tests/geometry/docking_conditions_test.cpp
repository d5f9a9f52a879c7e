#include "mdock/geometry/docking_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::geometry {
namespace {

TEST(DockingConditions, Eq7AllThreeMustHold) {
  const EntryTolerances tol{5, 0.02, 203};
  EXPECT_TRUE(EntryConditionHolds(319.5, 0.0, 203, 640, tol));
  EXPECT_TRUE(EntryConditionHolds(323.0, -0.019, 250, 640, tol));
  EXPECT_FALSE(EntryConditionHolds(325.0, 0.0, 250, 640, tol));   // |uh - W/2| = 5.5
  EXPECT_FALSE(EntryConditionHolds(319.5, 0.02, 250, 640, tol));  // open interval
  EXPECT_FALSE(EntryConditionHolds(319.5, 0.0, 202, 640, tol));
}

TEST(DockingConditions, Eq8WithTheTable1Widths) {
  const SuccessMargin ok = DockingSuccessMargin(19, 17, 0.817, 1.0 * M_PI / 180);
  EXPECT_NEAR(ok.lhs_cm, 9.5 * std::cos(M_PI / 180), 1e-12);
  EXPECT_NEAR(ok.rhs_cm, 9.317, 1e-12);
  EXPECT_TRUE(ok.succeeds());
  EXPECT_FALSE(DockingSuccessMargin(19, 17, 1.2, 0.0).succeeds());
  EXPECT_FALSE(DockingSuccessMargin(19, 17, 0.0, 30 * M_PI / 180).succeeds());
  EXPECT_EQ(DockingSuccessMargin(19, 17, -0.5, -0.1).rhs_cm,
            DockingSuccessMargin(19, 17, 0.5, 0.1).rhs_cm);
}

}  // namespace
}  // namespace mdock::geometry
