#include "mdock/sim/topdown_view.hpp"
#include "mdock/sim/proximity.hpp"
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

// The child placed so that its camera's ground point is at (x, y), heading yaw.
Pose2 ChildWithCameraAt(const WorldSpec& world, double x_m, double y_m, double yaw_rad) {
  const double forward_m = CameraGroundInChild(world.child).x_m;
  return {x_m - forward_m * std::cos(yaw_rad), y_m - forward_m * std::sin(yaw_rad), yaw_rad};
}

TEST(FieldOfViewTest, EndsAtTheMothersOutlineAndTheRoomsWalls) {
  const WorldSpec world;  // no clutter
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{};
  // 0.9 m behind her body's rear face, on the entry axis, looking into the station.
  const Pose2 X_WK = ChildWithCameraAt(world, parts.rear_x_m - 0.9, 0.0, 0.0);
  const double half_fov_rad = 0.44;
  const std::vector<Point2> fov =
      FieldOfViewOutline(world, parts, X_WM, X_WK, half_fov_rad, 0.0, 96);
  ASSERT_GE(fov.size(), 97u);
  EXPECT_NEAR(fov.front().x_m, parts.rear_x_m - 0.9, 1e-12);
  EXPECT_NEAR(fov.front().y_m, 0.0, 1e-12);
  const double s = world.room.half_size_m;
  const double half_body_m = world.mother.body_width_m / 2.0;
  int at_benchmark = 0, at_entrance = 0, at_room_wall = 0;
  double last_bearing = -half_fov_rad - 1e-9;
  for (std::size_t i = 1; i < fov.size(); ++i) {
    const Point2& p = fov[i];
    // Right edge to left, within the view.
    const double bearing = std::atan2(p.y_m - fov[0].y_m, p.x_m - fov[0].x_m);
    EXPECT_GT(bearing, last_bearing) << i;
    EXPECT_LE(std::abs(bearing), half_fov_rad + 1e-9) << i;
    last_bearing = bearing;
    // Nothing beyond her: where she is across the view, the ray stops at her outline.
    if (std::abs(p.y_m) < half_body_m - 1e-9) {
      EXPECT_LE(p.x_m, parts.rear_x_m + 1e-9) << i << ": (" << p.x_m << ", " << p.y_m << ")";
    }
    if (std::abs(p.x_m - parts.rear_x_m) < 1e-9 &&
        std::abs(p.y_m) < world.station.entrance_width_m / 2.0) {
      ++at_benchmark;  // through the entrance onto the body's rear face, where Ih hangs
    }
    if (std::abs(p.x_m - parts.entrance_x_m) < 1e-9) ++at_entrance;
    if (std::abs(std::abs(p.x_m) - s) < 1e-9 || std::abs(std::abs(p.y_m) - s) < 1e-9) {
      ++at_room_wall;  // past her sides, as far as the room
    }
  }
  EXPECT_GT(at_benchmark, 5);
  EXPECT_GT(at_entrance, 5);
  EXPECT_GT(at_room_wall, 10);
  // Her outline is followed exactly: rays just beside the walls' outer corners.
  const Point2 corner_W{parts.entrance_x_m,
                        world.station.entrance_width_m / 2.0 + world.station.wall_thickness_m};
  bool beside_corner = false;
  for (const Point2& p : fov) {
    beside_corner |= std::hypot(p.x_m - corner_W.x_m, p.y_m - corner_W.y_m) < 1e-4;
  }
  EXPECT_TRUE(beside_corner);
}

TEST(FieldOfViewTest, StandingBoxesAndOthersBlockItFloatingOnesAndTheRangeLimitDoNot) {
  WorldSpec world;
  const MotherParts parts = BuildMotherParts(world);
  // Facing away from the mother, along +x of W from x = 1.
  const Pose2 X_WK = ChildWithCameraAt(world, 1.0, 0.0, 0.0);
  const auto centre_ray_x = [&](const std::vector<Box>& others, double max_range_m) {
    // 97 even rays: the middle one is straight ahead (no corner of hers is in view).
    const std::vector<Point2> fov =
        FieldOfViewOutline(world, parts, {}, X_WK, 0.44, max_range_m, 97, others);
    EXPECT_EQ(fov.size(), 98u);
    EXPECT_NEAR(fov[49].y_m, 0.0, 1e-12);
    return fov[49].x_m;
  };
  EXPECT_NEAR(centre_ray_x({}, 0.0), world.room.half_size_m, 1e-9);
  EXPECT_NEAR(centre_ray_x({}, 1.5), 2.5, 1e-9);

  ClutterBox floating;  // from 0.15 m up: the camera (0.08 m) sees under it
  floating.x_m = 2.0;
  floating.length_m = 0.2;
  floating.width_m = 1.0;
  floating.bottom_m = 0.15;
  floating.height_m = 0.4;
  world.room.clutter.push_back(floating);
  EXPECT_NEAR(centre_ray_x({}, 0.0), world.room.half_size_m, 1e-9);
  world.room.clutter.back().bottom_m = 0.0;  // standing
  EXPECT_NEAR(centre_ray_x({}, 0.0), 1.9, 1e-9);

  Box other = ChildFootprintBox(world.child);  // another child, 0.5 m ahead
  other.X_PB = {1.5, 0.0, 0.0};
  EXPECT_NEAR(centre_ray_x({other}, 0.0), 1.5 - world.child.length_m / 2.0, 1e-9);
}

TEST_F(TopDownViewTest, FieldOfViewIsNotDrawnBehindTheMother) {
  // The child looks at the station from behind: the floor beyond her body is outside its
  // view, the floor before her inside.
  const MotherParts parts = BuildMotherParts(world_);
  const Pose2 X_WM{};
  const Pose2 X_WK = ChildWithCameraAt(world_, parts.rear_x_m - 0.9, 0.0, 0.0);
  TopDownStyle style;
  style.metres_per_pixel = 0.01;
  style.view_centre_W = Point2{0.0, 0.0};
  cv::Mat with_fov, without_fov;
  DrawTopDown(world_, parts, X_WM, X_WK, {}, style, with_fov);
  style.fov_alpha = 0.0;
  DrawTopDown(world_, parts, X_WM, X_WK, {}, style, without_fov);
  const TopDownMapping map = ComputeTopDownMapping(world_, parts, X_WM, X_WK, {}, style);
  const Point2 before_W{parts.entrance_x_m - 0.15, 0.0};
  const Point2 beyond_W{world_.mother.body_length_m / 2.0 + 0.4, 0.03};
  EXPECT_GT(ColourDistance(PixelAt(with_fov, map, before_W), PixelAt(without_fov, map, before_W)),
            5);
  EXPECT_EQ(PixelAt(with_fov, map, beyond_W), PixelAt(without_fov, map, beyond_W));
}

}  // namespace
}  // namespace mdock::sim
