#include "mdock/robot/child_perception.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "mdock/geometry/benchmark_projection.hpp"

namespace mdock::testing {
namespace {

TEST(ChildPerception, MeasuresTheBenchmarkAsTheModelPredictsAndTracksIt) {
  const robot::RobotConfig config = DefaultRobotConfig();
  robot::ChildPerception perception(config.detector, config.camera, config.tilt_rad);
  const Frame head_on = ChildView(0.45, 0.0);
  const robot::Measurement m = perception.Measure(ViewOf(head_on));
  ASSERT_TRUE(m.features.found);
  EXPECT_GE(m.detection.ng, config.detector.min_group_size);
  // Head-on: Ih near the image's centre column and kh near 0 (Remark 1).
  EXPECT_NEAR(m.features.uh_px, config.camera.u0_px, 1.0);
  EXPECT_NEAR(m.features.kh, 0.0, 0.003);
  const geometry::PredictedFeatures model =
      geometry::PredictFeatures(config.camera, config.mount(), {0.0, 0.45, 3.14159265358979 / 2.0},
                                config.team.benchmark_width_m);
  EXPECT_NEAR(m.features.su_px, model.su_px, 2.0);

  // Tracking gives the same features on the same frame, from the window.
  const robot::Measurement first = perception.Track(ViewOf(head_on));
  const robot::Measurement second = perception.Track(ViewOf(head_on));
  EXPECT_FALSE(first.detection.tracked);
  EXPECT_TRUE(second.detection.tracked);
  EXPECT_EQ(second.features.uh_px, first.features.uh_px);
  EXPECT_EQ(second.features.kh, first.features.kh);

  // Turned away: nothing found, and tracking starts over.
  const Frame away = ChildView(0.45, 0.0, true);
  EXPECT_FALSE(perception.Track(ViewOf(away)).features.found);
  EXPECT_FALSE(perception.Track(ViewOf(head_on)).detection.tracked);
}

TEST(ChildPerception, RefusesBadDetectorParameters) {
  vision::DetectorParams bad;
  bad.min_group_size = 0;
  EXPECT_THROW(robot::ChildPerception(bad, robot::RobotConfig{}.camera, 0.26),
               std::invalid_argument);
}

}  // namespace
}  // namespace mdock::testing
