// The rendered child camera: the real detector on rendered views against the paper's
// prediction (geometry::PredictFeatures), occlusion, no false positives among red and
// green clutter, determinism, and the near plane.
//
// MDOCK_RENDER_DUMP=dir writes the views of the scenario tests there as PNG.
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/util/angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "coverage_raster.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/io/cv_image_view.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/detector.hpp"

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTilt = 15.0 * kPi / 180.0;
constexpr double kDeg = kPi / 180.0;

geometry::CameraIntrinsics Intrinsics() {
  return geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * kDeg);
}

ClutterBox MakeBox(double x, double y, double yaw, double length, double width, double height,
                   Rgb colour) {
  ClutterBox b;
  b.x_m = x;
  b.y_m = y;
  b.yaw_deg = yaw / util::kRadPerDeg;
  b.length_m = length;
  b.width_m = width;
  b.height_m = height;
  b.colour = {colour.r, colour.g, colour.b};
  return b;
}

// Red and green boxes (and a few muted ones) along the room's walls, 2-3 m from the
// mother; a red box beside a green one, and a green box standing on a red one, so that
// red/green borders appear in the image.
std::vector<ClutterBox> DefaultClutter() {
  const Rgb red{190, 35, 30}, green{35, 160, 45}, brown{120, 85, 60}, blue{50, 70, 150};
  std::vector<ClutterBox> c;
  c.push_back(MakeBox(2.6, 1.2, 0.3, 0.4, 0.3, 0.35, red));
  c.push_back(MakeBox(2.6, 1.6, 0.3, 0.3, 0.3, 0.25, green));
  c.push_back(MakeBox(-1.0, 2.7, -0.2, 0.5, 0.4, 0.3, green));
  c.push_back(MakeBox(-2.4, -1.6, 0.8, 0.35, 0.35, 0.5, red));
  c.push_back(MakeBox(1.2, -2.7, 0.0, 0.6, 0.3, 0.2, brown));
  c.push_back(MakeBox(-2.8, 1.2, 0.1, 0.3, 0.6, 0.4, blue));
  ClutterBox base = MakeBox(0.8, 2.8, 0.0, 0.4, 0.4, 0.18, red);
  ClutterBox top = MakeBox(0.8, 2.8, 0.0, 0.4, 0.4, 0.36, green);
  top.bottom_m = 0.18;
  c.push_back(base);
  c.push_back(top);
  return c;
}

WorldSpec ClutteredWorld() {
  WorldSpec w;
  w.room.clutter = DefaultClutter();
  return w;
}

// The child placed so that its (nominal) camera's ground point is at g, heading yaw.
Pose2 ChildWithCameraAt(const WorldSpec& world, Point2 g, double yaw_rad) {
  return {g.x_m - world.child.camera_forward_m * std::cos(yaw_rad),
          g.y_m - world.child.camera_forward_m * std::sin(yaw_rad), yaw_rad};
}

// The child whose camera's ground point is `distance` from Ih's ground point, at `bearing`
// from the entry axis (towards +y of M), heading at Ih turned left by `offset`.
Pose2 ChildFacingIh(const WorldSpec& world, const MotherParts& parts, const Pose2& X_WM,
                    double distance_m, double bearing_rad, double offset_rad) {
  const Point2 g = Transform(X_WM, Point2{parts.ih_x_m - distance_m * std::cos(bearing_rad),
                                          parts.ih_y_m + distance_m * std::sin(bearing_rad)});
  const Point2 ih = Transform(X_WM, Point2{parts.ih_x_m, parts.ih_y_m});
  const double to_ih = std::atan2(ih.y_m - g.y_m, ih.x_m - g.x_m);
  return ChildWithCameraAt(world, g, to_ih + offset_rad);
}

// Whether the segment p-q passes through the (upright) box given in frame P at X_WP
// (slab test in the box's own frame).
bool SegmentHitsBox(const Eigen::Vector3d& p_W, const Eigen::Vector3d& q_W, const Box& box,
                    const Pose2& X_WP) {
  const Eigen::Isometry3d X_WB = ToIsometry3(X_WP) * ToIsometry3(box.X_PB);
  const Eigen::Vector3d p = X_WB.inverse() * p_W, q = X_WB.inverse() * q_W;
  const Eigen::Vector3d lo(-box.length_m / 2, -box.width_m / 2, box.z_min_m);
  const Eigen::Vector3d hi(box.length_m / 2, box.width_m / 2, box.z_max_m);
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = q[k] - p[k];
    if (std::fabs(d) < 1e-15) {
      if (p[k] < lo[k] || p[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p[k]) / d, b = (hi[k] - p[k]) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

// Points of the checker (a 9 x 9 grid over it) in W.
std::vector<Eigen::Vector3d> CheckerPoints(const WorldSpec& world, const MotherParts& parts,
                                           const Pose2& X_WM) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Isometry3d X_WM3 = ToIsometry3(X_WM);
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      const double y = parts.ih_y_m + world.benchmark.width_m * (i / 8.0 - 0.5);
      const double z = parts.ih_z_m + world.benchmark.height_m * (j / 8.0 - 0.5);
      out.push_back(X_WM3 * Eigen::Vector3d(parts.ih_x_m, y, z));
    }
  }
  return out;
}

// How many of the checker points the camera sees past the mother's parts and the clutter.
int VisibleCheckerPoints(const WorldSpec& world, const MotherParts& parts, const Pose2& X_WM,
                         const Eigen::Vector3d& camera_W) {
  int visible = 0;
  for (const Eigen::Vector3d& p : CheckerPoints(world, parts, X_WM)) {
    bool hidden = false;
    for (const Box* b : {&parts.body, &parts.left_wall, &parts.right_wall, &parts.platform}) {
      hidden = hidden || SegmentHitsBox(camera_W, p, *b, X_WM);
    }
    for (const Box& b : world.room.ClutterBoxes())
      hidden = hidden || SegmentHitsBox(camera_W, p, b, Pose2{});
    visible += hidden ? 0 : 1;
  }
  return visible;
}

// Pixels whose main component is red or green (the detector's colour rule).
int RedGreenPixels(const cv::Mat& bgr) {
  const vision::ColourRule rule = vision::ColourRule::FromRatio(1.5, 40);
  int n = 0;
  for (int v = 0; v < bgr.rows; ++v) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(v);
    for (int u = 0; u < bgr.cols; ++u, p += 3) {
      const vision::MainComponent c = vision::ClassifyPixel(p[2], p[1], p[0], rule);
      n += (c == vision::MainComponent::kRed || c == vision::MainComponent::kGreen) ? 1 : 0;
    }
  }
  return n;
}

void Dump(const std::string& name, const cv::Mat& bgr) {
  const char* dir = std::getenv("MDOCK_RENDER_DUMP");
  if (dir != nullptr && *dir != '\0') cv::imwrite(std::string(dir) + "/" + name + ".png", bgr);
}

struct Stats {
  std::vector<double> v;
  void Add(double x) { v.push_back(std::fabs(x)); }
  double Quantile(double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double last = static_cast<double>(v.size() - 1);
    return v[static_cast<std::size_t>(std::min(last, std::floor(q * last + 0.5)))];
  }
  std::string Line(const char* name) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  |%s error|: median %.3f, p95 %.3f, max %.3f (n %zu)\n", name,
                  Quantile(0.5), Quantile(0.95), Quantile(1.0), v.size());
    return buf;
  }
};

// A deterministic uniform draw in [lo, hi) (SplitMix64), independent of the standard
// library's distributions.
double Uniform(std::uint64_t& state, double lo, double hi) {
  state += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
}

Photometry RealisticPhotometry(std::uint64_t& state) {
  Photometry p;
  p.gain = Uniform(state, 0.6, 1.3);
  p.cast_r = Uniform(state, 0.85, 1.15);
  p.cast_g = Uniform(state, 0.85, 1.15);
  p.cast_b = Uniform(state, 0.85, 1.15);
  p.blur_sigma_px = Uniform(state, 0.0, 1.0);
  p.noise_sigma = 4.0;
  return p;
}

// The detector must be able to see the benchmark here: in view (with 6 px to spare),
// not hidden anywhere, and H_GS no steeper than the axis-aligned four-pixel check allows
// (README, "Limits": about |kh| 0.35; we keep 0.30).
bool FairView(const geometry::PredictedFeatures& f, const geometry::CameraIntrinsics& cam,
              int visible_points) {
  if (!f.in_view || std::fabs(f.kh) > 0.30 || visible_points < 81) return false;
  const double half = 0.5 * f.su_px + 6.0;
  return f.uh_px - half > 0 && f.uh_px + half < cam.width_px;
}

struct AccuracyResult {
  int poses = 0, out_of_view = 0, steep = 0, hidden = 0;  // the grid, and why views were left out
  int fair = 0, found = 0;
  Stats du, dv, dk_ratio, dsu, dk;
};

// Renders the grid of child poses and compares the detector with the prediction.
AccuracyResult RunAccuracyGrid(bool realistic, double max_distance_m) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const geometry::CameraIntrinsics cam = Intrinsics();
  const geometry::CameraMount mount = NominalMount(world, kTilt);
  CameraRenderer renderer(world, cam);
  vision::Detector detector(vision::DetectorParams{});
  cv::Mat bgr;
  AccuracyResult r;
  std::uint64_t rng = realistic ? 77 : 11;
  int index = 0;
  for (double distance : {0.35, 0.5, 0.7, 1.0, 1.4, 1.9, 2.4, 2.6, 2.8}) {
    if (distance > max_distance_m) continue;
    for (double bearing_deg : {-60.0, -45.0, -30.0, -15.0, 0.0, 10.0, 25.0, 40.0, 55.0, 60.0}) {
      for (double offset_deg : {-18.0, -9.0, 0.0, 6.0, 14.0, 21.0}) {
        ++index;
        const Pose2 X_WM{0.0, 0.0, util::WrapToPi(0.37 * index)};
        const Pose2 X_WK =
            ChildFacingIh(world, parts, X_WM, distance, bearing_deg * kDeg, offset_deg * kDeg);
        const Eigen::Isometry3d X_WC = ChildCameraPose(world.child, kTilt, X_WK);
        const geometry::BenchmarkPose pose = TrueBenchmarkPose(world, parts, X_WK, X_WM);
        const geometry::PredictedFeatures f =
            geometry::PredictFeatures(cam, mount, pose, world.benchmark.width_m);
        const int visible = VisibleCheckerPoints(world, parts, X_WM, X_WC.translation());
        ++r.poses;
        if (!FairView(f, cam, visible)) {
          if (!f.in_view) {
            ++r.out_of_view;
          } else if (std::fabs(f.kh) > 0.30) {
            ++r.steep;
          } else if (visible < 81) {
            ++r.hidden;
            if (std::getenv("MDOCK_RENDER_VERBOSE"))
              std::printf("  hidden %d/81: d %.2f bearing %.0f offset %.0f\n", 81 - visible,
                          distance, bearing_deg, offset_deg);
          } else {
            ++r.out_of_view;  // within 6 px of the image's side
          }
          continue;
        }
        ++r.fair;
        const Photometry ph = realistic ? RealisticPhotometry(rng) : Photometry{};
        renderer.Render(X_WC, X_WM, ph, static_cast<std::uint64_t>(index), bgr);
        const vision::Detection d = detector.Detect(io::ViewOfBgrMat(bgr));
        if (!d.found()) {
          std::printf(
              "  not found (%s): d %.2f m, bearing %.0f, offset %.0f deg: predicted uh %.1f vh "
              "%.1f kh %.3f su %.1f\n",
              vision::ToString(d.status), distance, bearing_deg, offset_deg, f.uh_px, f.vh_px, f.kh,
              f.su_px);
          Dump(std::string(realistic ? "missed_realistic_" : "missed_ideal_") +
                   std::to_string(index),
               bgr);
          continue;
        }
        ++r.found;
        const double ek = geometry::SlopeStdDev(geometry::BorderRowVariance(2.0), d.su_px);
        r.du.Add(d.uh_px - f.uh_px);
        r.dv.Add(d.vh_px - f.vh_px);
        r.dk.Add(d.kh - f.kh);
        r.dk_ratio.Add((d.kh - f.kh) / (3.0 * ek + 0.005));
        r.dsu.Add(d.su_px - f.su_px);
      }
    }
  }
  std::printf(
      "%s photometry: found %d / %d fair views (distances 0.35-%.1f m, bearings up to 60 deg; of "
      "%d "
      "poses %d out of view, %d with |kh| > 0.30, %d partly hidden)\n%s%s%s%s%s",
      realistic ? "realistic" : "ideal", r.found, r.fair, max_distance_m, r.poses, r.out_of_view,
      r.steep, r.hidden, r.du.Line("uh - pred, px").c_str(), r.dv.Line("vh - pred, px").c_str(),
      r.dk.Line("kh - pred").c_str(), r.dk_ratio.Line("kh - pred| / (3 Ek(su) + 0.005)").c_str(),
      r.dsu.Line("su - pred, px").c_str());
  return r;
}

TEST(CameraRenderer, DetectorMatchesThePaperOnIdealViews) {
  AccuracyResult r = RunAccuracyGrid(false, 2.8);
  EXPECT_GT(r.fair, 150);
  EXPECT_EQ(r.found, r.fair);
  EXPECT_LE(r.du.Quantile(1.0), 1.0);
  EXPECT_LE(r.dv.Quantile(1.0), 1.0);
  EXPECT_LE(r.dk_ratio.Quantile(1.0), 1.0);
  EXPECT_LE(r.dsu.Quantile(1.0), 3.0);
}

TEST(CameraRenderer, DetectorFindsTheBenchmarkUnderRealisticPhotometry) {
  AccuracyResult r = RunAccuracyGrid(true, 2.6);
  EXPECT_GT(r.fair, 150);
  EXPECT_EQ(r.found, r.fair);
  EXPECT_LE(r.du.Quantile(1.0), 1.5);
  EXPECT_LE(r.dv.Quantile(1.0), 1.5);
  EXPECT_LE(r.dk_ratio.Quantile(1.0), 1.0);
}

// Renders one view of the cluttered world with ideal photometry and detects.
struct View {
  cv::Mat bgr;
  vision::Detection detection;
  cv::Rect plate_rect;
};

View RenderAndDetect(const WorldSpec& world, const Pose2& X_WK, const Pose2& X_WM,
                     const Photometry& ph = {}, std::uint64_t seed = 1) {
  CameraRenderer renderer(world, Intrinsics());
  View v;
  renderer.Render(ChildCameraPose(world.child, kTilt, X_WK), X_WM, ph, seed, v.bgr);
  vision::Detector detector(vision::DetectorParams{});
  v.detection = detector.Detect(io::ViewOfBgrMat(v.bgr));
  v.plate_rect = renderer.last_plate_rect();
  return v;
}

TEST(CameraRenderer, HeadOnViewIsFound) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.4};
  const View v = RenderAndDetect(world, ChildFacingIh(world, parts, X_WM, 1.0, 0.0, 0.0), X_WM);
  Dump("head_on_1m", v.bgr);
  ASSERT_TRUE(v.detection.found());
  EXPECT_NEAR(v.detection.uh_px, Intrinsics().u0_px, 0.5);
  EXPECT_NEAR(v.detection.kh, 0.0, 0.01);
}

// On the entry axis, facing Ih: with H_GS 0.12 m above the camera and the 15 deg tilt, the
// benchmark is in view (and detected) from about 0.22 m to beyond 2.9 m.
TEST(CameraRenderer, HeadOnDistanceRange) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const geometry::CameraIntrinsics cam = Intrinsics();
  CameraRenderer renderer(world, cam);
  vision::Detector detector(vision::DetectorParams{});
  const Pose2 X_WM{0.0, 0.0, 0.0};
  cv::Mat bgr;
  double nearest = 1e9, farthest = 0.0;
  for (double d = 0.16; d <= 3.3001; d += 0.02) {
    const Pose2 X_WK = ChildFacingIh(world, parts, X_WM, d, 0.0, 0.0);
    renderer.Render(ChildCameraPose(world.child, kTilt, X_WK), X_WM, Photometry{}, 1, bgr);
    const vision::Detection det = detector.Detect(io::ViewOfBgrMat(bgr));
    if (det.found()) {
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    } else if (d >= 0.22 && d <= 2.9) {
      ADD_FAILURE() << "not found head-on at " << d << " m: " << vision::ToString(det.status);
    }
  }
  std::printf("head-on: found from %.2f m to %.2f m (searched 0.16-3.30 m)\n", nearest, farthest);
}

// The renderer draws through the real camera pose: with a mounting error the detector
// follows the erroneous camera, not the paper's nominal prediction.
TEST(CameraRenderer, MountErrorMovesTheImage) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const geometry::CameraIntrinsics cam = Intrinsics();
  const Pose2 X_WM{0.0, 0.0, 1.1};
  const Pose2 X_WK = ChildFacingIh(world, parts, X_WM, 1.2, 15.0 * kDeg, 0.0);
  CameraMountError error;
  error.yaw_rad = 2.0 * kDeg, error.pitch_rad = -1.0 * kDeg, error.roll_rad = 1.0 * kDeg;
  error.lateral_m = 0.003, error.vertical_m = -0.002;
  const Eigen::Isometry3d X_WC = ChildCameraPose(world.child, kTilt, X_WK, error);
  CameraRenderer renderer(world, cam);
  cv::Mat bgr;
  renderer.Render(X_WC, X_WM, Photometry{}, 1, bgr);
  vision::Detector detector(vision::DetectorParams{});
  const vision::Detection d = detector.Detect(io::ViewOfBgrMat(bgr));
  ASSERT_TRUE(d.found());
  geometry::ImagePointPx ih;
  ASSERT_TRUE(ProjectWorldPoint(cam, X_WC, IhInWorld(parts, X_WM), &ih));
  EXPECT_NEAR(d.uh_px, ih.u_px, 1.0);
  EXPECT_NEAR(d.vh_px, ih.v_px, 1.0);
  const geometry::PredictedFeatures nominal = geometry::PredictFeatures(
      cam, NominalMount(world, kTilt), TrueBenchmarkPose(world, parts, X_WK, X_WM),
      world.benchmark.width_m);
  EXPECT_GT(d.uh_px - nominal.uh_px, 15.0);  // turned 2 deg left: Ih about 24 px further right
}

TEST(CameraRenderer, BodyHidesTheBenchmarkFromTheFront) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, -0.8};
  for (double distance : {0.6, 1.2, 2.5}) {
    for (double bearing_deg : {-40.0, 0.0, 30.0}) {
      // On the +x side of M, facing her centre.
      const double b = bearing_deg * kDeg;
      const Point2 g = Transform(X_WM, Point2{distance * std::cos(b), distance * std::sin(b)});
      const Pose2 X_WK = ChildWithCameraAt(world, g, std::atan2(-g.y_m, -g.x_m));
      const View v = RenderAndDetect(world, X_WK, X_WM);
      if (distance == 1.2 && bearing_deg == 0.0) Dump("front_of_mother", v.bgr);
      EXPECT_FALSE(v.detection.found()) << distance << " m, " << bearing_deg << " deg";
      EXPECT_TRUE(v.plate_rect.empty());  // the plate faces away: culled
      EXPECT_EQ(VisibleCheckerPoints(world, parts, X_WM,
                                     ChildCameraPose(world.child, kTilt, X_WK).translation()),
                0);
    }
  }
}

// The station walls (0.12 m) are lower than the checker's bottom edge (0.15 m) and the
// camera is at 0.08 m, so a ray to the checker clears the wall tops once it is 4/7 of the
// way there: a wall hides part of the checker only from within about 0.6 m of the plate,
// H_GS only from within 0.38 m. All of it is hidden from just outside the entrance, off
// axis: the camera 2 cm beyond the left wall's end, in line with its outer face (0.30 m
// from Ih, 25 deg off the axis; the child's footprint is clear of the walls there), sees
// the plate only across the wall's end. The slab test confirms every checker point is
// behind the wall; the image holds no red or green and the detector finds nothing. With
// the walls lowered the same view is detected.
TEST(CameraRenderer, StationWallHidesThePlateNearTheEntrance) {
  WorldSpec world;  // no clutter: only the wall can hide it
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.0};
  const double outer_y = parts.left_wall.X_PB.y_m + world.station.wall_thickness_m / 2;
  const Point2 g{parts.entrance_x_m - 0.02, outer_y + 0.005};
  const double to_ih = std::atan2(parts.ih_y_m - g.y_m, parts.ih_x_m - g.x_m);
  const Pose2 X_WK = ChildWithCameraAt(world, g, to_ih);
  const Eigen::Vector3d camera_W = ChildCameraPose(world.child, kTilt, X_WK).translation();
  ASSERT_EQ(VisibleCheckerPoints(world, parts, X_WM, camera_W), 0);
  const View v = RenderAndDetect(world, X_WK, X_WM);
  Dump("wall_hides_plate", v.bgr);
  EXPECT_FALSE(v.plate_rect.empty());   // the plate faces the camera, in the image ...
  EXPECT_EQ(RedGreenPixels(v.bgr), 0);  // ... and the wall hides all of the checker
  EXPECT_FALSE(v.detection.found());
  // Not even a trace along the edges between the wall's faces (the silhouette underlay).
  int max_red_excess = 0;
  for (int r = 0; r < v.bgr.rows; ++r) {
    for (int c = 0; c < v.bgr.cols; ++c) {
      const cv::Vec3b p = v.bgr.at<cv::Vec3b>(r, c);
      max_red_excess = std::max(max_red_excess, int{p[2]} - std::max(int{p[1]}, int{p[0]}));
    }
  }
  EXPECT_LE(max_red_excess, 12);

  WorldSpec low = world;
  low.station.wall_height_m = 0.01;
  const View control = RenderAndDetect(low, X_WK, X_WM);
  Dump("wall_lowered", control.bgr);
  EXPECT_GT(RedGreenPixels(control.bgr), 2000);
  EXPECT_TRUE(control.detection.found());
}

TEST(CameraRenderer, ClutterBoxHidesTheBenchmark) {
  WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.0};
  // A grey cabinet on the entry axis, 1 m in front of Ih; the child 2 m in front, facing Ih.
  world.room.clutter.push_back(
      MakeBox(parts.ih_x_m - 1.0, 0.0, 0.2, 0.25, 0.4, 0.5, Rgb{140, 130, 120}));
  const Pose2 X_WK = ChildFacingIh(world, parts, X_WM, 2.0, 0.0, 0.0);
  ASSERT_EQ(VisibleCheckerPoints(world, parts, X_WM,
                                 ChildCameraPose(world.child, kTilt, X_WK).translation()),
            0);
  const View v = RenderAndDetect(world, X_WK, X_WM);
  Dump("behind_clutter", v.bgr);
  EXPECT_FALSE(v.detection.found());
  EXPECT_FALSE(v.plate_rect.empty());
  // Seen from beside the cabinet, the benchmark is back.
  const View beside =
      RenderAndDetect(world, ChildFacingIh(world, parts, X_WM, 2.0, 25.0 * kDeg, 0.0), X_WM);
  EXPECT_TRUE(beside.detection.found());
}

TEST(CameraRenderer, NoFalsePositivesAmongRedAndGreenClutter) {
  const WorldSpec world = ClutteredWorld();
  const geometry::CameraIntrinsics cam = Intrinsics();
  CameraRenderer renderer(world, cam);
  vision::Detector detector(vision::DetectorParams{});
  cv::Mat bgr;
  std::uint64_t rng = 5;
  int views = 0, with_colour = 0;
  for (const Box& target : world.room.ClutterBoxes()) {
    for (double distance : {0.5, 1.0, 1.8}) {
      for (double side_deg : {-30.0, 0.0, 30.0}) {
        // Facing the box from the room's centre side, the mother behind the child.
        const double away = std::atan2(target.X_PB.y_m, target.X_PB.x_m) + kPi + side_deg * kDeg;
        const Point2 g{target.X_PB.x_m + distance * std::cos(away),
                       target.X_PB.y_m + distance * std::sin(away)};
        const Pose2 X_WK = ChildWithCameraAt(
            world, g, std::atan2(target.X_PB.y_m - g.y_m, target.X_PB.x_m - g.x_m));
        const Pose2 X_WM{0.0, 0.0,
                         std::atan2(g.y_m, g.x_m)};  // entrance facing away from the child
        const Photometry ph = views % 2 == 0 ? Photometry{} : RealisticPhotometry(rng);
        renderer.Render(ChildCameraPose(world.child, kTilt, X_WK), X_WM, ph,
                        static_cast<std::uint64_t>(views), bgr);
        const vision::Detection d = detector.Detect(io::ViewOfBgrMat(bgr));
        if (views == 0) Dump("clutter_view", bgr);
        EXPECT_FALSE(d.found()) << "box at " << target.X_PB.x_m << ", " << target.X_PB.y_m << ", "
                                << distance << " m";
        if (d.found()) Dump("false_positive_" + std::to_string(views), bgr);
        with_colour += RedGreenPixels(bgr) > 200 ? 1 : 0;
        ++views;
      }
    }
  }
  std::printf("no-benchmark views: %d, %d of them with more than 200 red or green pixels\n", views,
              with_colour);
  EXPECT_GT(with_colour, views / 2);
}

TEST(CameraRenderer, DeterministicAndSeeded) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.3};
  const Eigen::Isometry3d X_WC =
      ChildCameraPose(world.child, kTilt, ChildFacingIh(world, parts, X_WM, 1.3, 0.3, 0.1));
  Photometry ph;
  ph.gain = 0.8, ph.cast_r = 1.1, ph.blur_sigma_px = 0.7, ph.noise_sigma = 4.0;
  CameraRenderer a(world, Intrinsics()), b(world, Intrinsics());
  cv::Mat x, y, z;
  a.Render(X_WC, X_WM, ph, 42, x);
  const std::uint8_t* buffer = x.data;
  a.Render(X_WC, X_WM, Photometry{}, 7, x);  // something else in between
  a.Render(X_WC, X_WM, ph, 42, x);
  EXPECT_EQ(x.data, buffer);  // the buffer is reused
  b.Render(X_WC, X_WM, ph, 42, y);
  ASSERT_EQ(x.size(), y.size());
  EXPECT_EQ(std::memcmp(x.data, y.data, x.total() * x.elemSize()), 0);
  b.Render(X_WC, X_WM, ph, 43, z);
  const double diff = cv::norm(y, z, cv::NORM_L1) / static_cast<double>(y.total() * 3);
  EXPECT_GT(diff, 2.0);  // E|N(0, 4) - N(0, 4)| = 4.5, less where clipped
  std::printf("mean |difference| between seeds 42 and 43: %.2f\n", diff);
}

TEST(CameraRenderer, NearPlaneAndCameraInsideSolids) {
  const WorldSpec world = ClutteredWorld();
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.0};
  CameraRenderer renderer(world, Intrinsics());
  cv::Mat bgr;
  struct Case {
    const char* name;
    Point2 ground;
    double yaw;
  };
  const Case cases[] = {
      {"in_station_2cm_from_plate", {parts.ih_x_m - 0.02, 0.0}, 0.0},
      {"in_station_6cm_turned", {parts.ih_x_m - 0.06, 0.03}, 0.5},
      {"inside_left_wall", {parts.left_wall.X_PB.x_m, parts.left_wall.X_PB.y_m}, 0.3},
      {"inside_body", {0.1, 0.05}, 2.0},
      {"on_the_body_rear_face", {parts.rear_x_m, 0.2}, -1.0},
      {"in_the_room_corner", {world.room.half_size_m - 0.001, world.room.half_size_m - 0.001}, 0.8},
  };
  for (const Case& c : cases) {
    const Pose2 X_WK = ChildWithCameraAt(world, c.ground, c.yaw);
    Photometry ph;
    ph.blur_sigma_px = 1.0, ph.noise_sigma = 4.0;
    renderer.Render(ChildCameraPose(world.child, kTilt, X_WK), X_WM, ph, 3, bgr);
    Dump(c.name, bgr);
    ASSERT_EQ(bgr.type(), CV_8UC3) << c.name;
    ASSERT_EQ(bgr.cols, 640);
    ASSERT_EQ(bgr.rows, 480);
    const cv::Scalar mean = cv::mean(bgr);
    EXPECT_GT(mean[0] + mean[1] + mean[2], 30.0) << c.name;  // something was drawn
  }
  // Inside the station 0.2 m from the plate, the lower half of the checker fills the view
  // (closer than about 0.15 m it is above the field of view).
  renderer.Render(
      ChildCameraPose(world.child, kTilt, ChildWithCameraAt(world, {parts.ih_x_m - 0.2, 0.0}, 0.0)),
      X_WM, Photometry{}, 1, bgr);
  Dump("in_station_20cm_from_plate", bgr);
  EXPECT_GT(RedGreenPixels(bgr), 20000);
}

// The rasterizer itself: exact area coverage, so the drawn area is the polygon's area and
// an edge at a fractional position gives that fraction.
TEST(CoverageRaster, AreaAndEdgePositionAreExact) {
  cv::Mat img(60, 80, CV_8UC3, cv::Scalar::all(0));
  detail::CoverageRaster raster(80);
  // A triangle with area 0.5 * 37.3 * 21.7 inside the image.
  const detail::Vertex2 tri[3] = {{10.2, 10.1}, {47.5, 10.1}, {10.2, 31.8}};
  raster.FillConvex(tri, 3, {255.0f, 255.0f, 255.0f}, img);
  EXPECT_NEAR(cv::sum(img)[0] / 255.0, 0.5 * 37.3 * 21.7, 0.5);
  // A rectangle whose left edge is at u = 20.25 (pixel 20 spans 19.5..20.5): 25 % cover.
  img.setTo(cv::Scalar::all(0));
  const detail::Vertex2 rect[4] = {{20.25, 5.0}, {60.0, 5.0}, {60.0, 40.0}, {20.25, 40.0}};
  raster.FillConvex(rect, 4, {200.0f, 200.0f, 200.0f}, img);
  EXPECT_EQ(img.at<cv::Vec3b>(20, 19)[0], 0);
  EXPECT_EQ(img.at<cv::Vec3b>(20, 20)[0], 50);
  EXPECT_EQ(img.at<cv::Vec3b>(20, 21)[0], 200);
  // Clipping: a polygon far outside the image in every direction fills all of it.
  const detail::Vertex2 huge[4] = {{-1e6, -1e6}, {1e6, -1e6}, {1e6, 1e6}, {-1e6, 1e6}};
  raster.FillConvex(huge, 4, {10.0f, 20.0f, 30.0f}, img);
  EXPECT_EQ(cv::sum(img)[2], 30.0 * 80 * 60);
}

}  // namespace
}  // namespace mdock::sim
