#include "mdock/sim/topdown_view.hpp"
#include "mdock/util/angles.hpp"

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

namespace mdock::sim {
namespace {

cv::Vec3b Bgr(const Rgb& c) { return {c.b, c.g, c.r}; }

cv::Vec3b Bgr(const cv::Scalar& c) {
  return {static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2])};
}

cv::Vec3b PixelAt(const cv::Mat& bgr, const TopDownMapping& map, const Point2& p_W) {
  const cv::Point2d px = map.ToPixel(p_W);
  const int u = static_cast<int>(std::lround(px.x));
  const int v = static_cast<int>(std::lround(px.y));
  EXPECT_TRUE(u >= 0 && u < bgr.cols && v >= 0 && v < bgr.rows) << "(" << u << ", " << v << ")";
  return bgr.at<cv::Vec3b>(std::clamp(v, 0, bgr.rows - 1), std::clamp(u, 0, bgr.cols - 1));
}

int ColourDistance(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

class TopDownViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ClutterBox crate;
    crate.x_m = 1.5;
    crate.y_m = 1.0;
    crate.yaw_deg = 0.4 / util::kRadPerDeg;
    crate.length_m = 0.4;
    crate.width_m = 0.3;
    crate.height_m = 0.3;
    crate.colour = {30, 60, 200};
    world_.room.clutter.push_back(crate);
    parts_ = BuildMotherParts(world_);
    // The mother has turned a little; the child is behind her, heading for the station.
    X_WM_ = {0.0, 0.0, 0.3};
    X_WK_ = {-1.2, 0.4, -0.32};
    trail_W_ = {{-2.0, 1.2}, {-1.8, 0.9}, {-1.5, 0.6}, {-1.2, 0.4}};
  }

  WorldSpec world_;
  MotherParts parts_;
  Pose2 X_WM_;
  Pose2 X_WK_;
  std::vector<Point2> trail_W_;
};

TEST_F(TopDownViewTest, OutputHasTheRequestedSize) {
  TopDownStyle style;
  style.width_px = 320;
  style.height_px = 240;
  cv::Mat bgr(10, 10, CV_8UC1);  // replaced, whatever it was
  DrawTopDown(world_, parts_, X_WM_, X_WK_, trail_W_, style, bgr);
  EXPECT_EQ(bgr.cols, 320);
  EXPECT_EQ(bgr.rows, 240);
  EXPECT_EQ(bgr.type(), CV_8UC3);
}

TEST_F(TopDownViewTest, FixedScaleDrawsEachPartInItsColour) {
  TopDownStyle style;
  style.metres_per_pixel = 0.01;
  style.view_centre_W = Point2{0.0, 0.0};
  style.caption = "t 12.3 s  child approaching  mother aligning";
  cv::Mat bgr;
  DrawTopDown(world_, parts_, X_WM_, X_WK_, trail_W_, style, bgr);
  ASSERT_EQ(bgr.cols, 480);
  ASSERT_EQ(bgr.rows, 480);
  const TopDownMapping map = ComputeTopDownMapping(world_, parts_, X_WM_, X_WK_, trail_W_, style);
  EXPECT_DOUBLE_EQ(map.metres_per_pixel, 0.01);

  EXPECT_EQ(PixelAt(bgr, map, {0.0, 0.0}), Bgr(world_.mother.body_colour));
  EXPECT_EQ(PixelAt(bgr, map, {X_WK_.x_m, X_WK_.y_m}), Bgr(world_.child.colour));
  EXPECT_EQ(PixelAt(bgr, map, {1.5, 1.0}), Bgr(world_.room.ClutterBoxes()[0].colour));
  // The platform, in the middle of the station (behind the body along -x of M).
  const Point2 platform_W = Transform(X_WM_, {parts_.platform.X_PB.x_m, 0.0});
  EXPECT_EQ(PixelAt(bgr, map, platform_W), Bgr(world_.station.platform_colour));
  // Away from everything, between grid lines: the background.
  EXPECT_EQ(PixelAt(bgr, map, {1.25, -1.75}), Bgr(style.background_bgr));
  EXPECT_EQ(PixelAt(bgr, map, {-0.75, -1.75}), Bgr(style.background_bgr));
  // On a grid line (anti-aliased, so nearly the grid colour).
  EXPECT_LE(ColourDistance(PixelAt(bgr, map, {1.0, -1.75}), Bgr(style.grid_bgr)), 12);

  // The benchmark: red on the +y side of Ih, green on the -y side (in M).
  const cv::Vec3b red = PixelAt(bgr, map, Transform(X_WM_, {parts_.ih_x_m, 0.03}));
  const cv::Vec3b green = PixelAt(bgr, map, Transform(X_WM_, {parts_.ih_x_m, -0.03}));
  EXPECT_GT(red[2], red[1] + 60) << red;
  EXPECT_GT(green[1], green[2] + 60) << green;

  // The field-of-view wedge, ahead of the child's camera, tints the floor.
  const Point2 in_fov_W = Transform(X_WK_, {0.55, 0.0});
  const cv::Vec3b fov = PixelAt(bgr, map, in_fov_W);
  EXPECT_NE(fov, Bgr(style.background_bgr));
  EXPECT_LT(ColourDistance(fov, Bgr(style.background_bgr)),
            ColourDistance(Bgr(style.fov_bgr), Bgr(style.background_bgr)));

  // The middle of the trail's first segment is (nearly) the trail colour.
  const cv::Vec3b trail = PixelAt(bgr, map, {-1.9, 1.05});
  EXPECT_LT(ColourDistance(trail, Bgr(style.trail_bgr)),
            ColourDistance(trail, Bgr(style.background_bgr)))
      << trail;

  // The caption strip is white behind its text.
  EXPECT_EQ(bgr.at<cv::Vec3b>(2, 470), cv::Vec3b(255, 255, 255));
}

TEST_F(TopDownViewTest, AutoFitKeepsMotherChildAndTrailInView) {
  TopDownStyle style;
  style.width_px = 400;
  style.height_px = 300;
  style.caption = "t 1.0 s";
  const Pose2 far_child{2.6, -1.9, 2.5};
  const std::vector<Point2> trail{{3.0, -2.5}, {2.8, -2.2}, {2.6, -1.9}};
  const TopDownMapping map = ComputeTopDownMapping(world_, parts_, X_WM_, far_child, trail, style);
  std::vector<Point2> must_see = FootprintCorners(parts_.body);
  for (Point2& p : must_see) p = Transform(X_WM_, p);
  must_see.insert(must_see.end(), trail.begin(), trail.end());
  for (const Point2& p : must_see) {
    const cv::Point2d px = map.ToPixel(p);
    EXPECT_GE(px.x, 0.0);
    EXPECT_LE(px.x, style.width_px - 1.0);
    EXPECT_GE(px.y, 17.0);  // below the caption strip
    EXPECT_LE(px.y, style.height_px - 1.0);
  }
  cv::Mat bgr;
  DrawTopDown(world_, parts_, X_WM_, far_child, trail, style, bgr);
  EXPECT_EQ(PixelAt(bgr, map, {0.0, 0.0}), Bgr(world_.mother.body_colour));
  EXPECT_EQ(PixelAt(bgr, map, {far_child.x_m, far_child.y_m}), Bgr(world_.child.colour));

  // Close together, the view does not zoom in beyond min_view_extent_m.
  const TopDownMapping close =
      ComputeTopDownMapping(world_, parts_, X_WM_, {-0.7, 0.0, 0.0}, {}, style);
  EXPECT_GE(close.metres_per_pixel * style.height_px, style.min_view_extent_m - 1e-9);
}

}  // namespace
}  // namespace mdock::sim
