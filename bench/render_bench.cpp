// The simulator's camera renderer (mdock::sim::CameraRenderer), alone and followed by the
// detector: a whole docking must run at >= 50x real time with a 15 Hz camera, so render
// plus detect must stay well under 1.3 ms per frame.
//
//   build/bench/mdock_bench --benchmark_filter=Render
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/io/cv_image_view.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/vision/detector.hpp"

namespace mdock::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTilt = 15.0 * kPi / 180.0;

sim::ClutterBox ClutterBox(double x, double y, double yaw, double size, double height,
                           sim::Rgb colour) {
  sim::ClutterBox b;
  b.x_m = x;
  b.y_m = y;
  b.yaw_deg = yaw * 180.0 / kPi;
  b.length_m = b.width_m = size;
  b.height_m = height;
  b.colour = {colour.r, colour.g, colour.b};
  return b;
}

sim::WorldSpec BenchWorld() {
  sim::WorldSpec w;
  const sim::Rgb red{190, 35, 30}, green{35, 160, 45}, brown{120, 85, 60};
  w.room.clutter = {
      ClutterBox(-2.8, 0.9, 0.3, 0.4, 0.35, red), ClutterBox(-2.6, -1.4, 0.0, 0.3, 0.25, green),
      ClutterBox(-1.0, 2.7, -0.2, 0.5, 0.3, brown), ClutterBox(2.4, -1.6, 0.8, 0.35, 0.5, red),
      ClutterBox(1.5, 2.6, 0.1, 0.5, 0.4, green)};
  return w;
}

enum View { kNear, kFar, kAway };

// The camera `distance` from Ih, 20 degrees off the entry axis, looking at Ih (or away).
Eigen::Isometry3d CameraFor(const sim::WorldSpec& world, View view) {
  const sim::MotherParts parts = sim::BuildMotherParts(world);
  const double distance = view == kNear ? 0.4 : 2.5;
  const double bearing = 20.0 * kPi / 180.0;
  const double gx = parts.ih_x_m - distance * std::cos(bearing), gy = distance * std::sin(bearing);
  double yaw = std::atan2(-gy, parts.ih_x_m - gx);
  if (view == kAway) yaw += kPi;
  const sim::Pose2 X_WK{gx - world.child.camera_forward_m * std::cos(yaw),
                        gy - world.child.camera_forward_m * std::sin(yaw), yaw};
  return sim::ChildCameraPose(world.child, kTilt, X_WK);
}

// 0 ideal; 1 realistic (gain, cast, blur 0.8 px, noise 4); 2 its noise alone; 3 its blur alone.
enum PhotometryKind { kIdeal, kRealistic, kNoiseOnly, kBlurOnly };

sim::Photometry PhotometryFor(int kind) {
  sim::Photometry p;
  if (kind == kIdeal) return p;
  p.gain = 0.8, p.cast_r = 1.1, p.cast_g = 0.9, p.cast_b = 1.05;
  p.blur_sigma_px = kind == kNoiseOnly ? 0.0 : 0.8;
  p.noise_sigma = kind == kBlurOnly ? 0.0 : 4.0;
  return p;
}

void BM_Render(benchmark::State& state) {
  const auto view = static_cast<View>(state.range(0));
  const int photometry = static_cast<int>(state.range(1));
  const bool detect = state.range(2) != 0;
  const sim::WorldSpec world = BenchWorld();
  const auto camera = geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * kPi / 180.0);
  sim::CameraRenderer renderer(world, camera);
  vision::Detector detector(vision::DetectorParams{});
  const Eigen::Isometry3d X_WC = CameraFor(world, view);
  const sim::Pose2 X_WM{};
  const sim::Photometry ph = PhotometryFor(photometry);
  cv::Mat bgr;
  std::uint64_t seed = 0;
  int found = 0;
  for (auto _ : state) {
    renderer.Render(X_WC, X_WM, ph, ++seed, bgr);
    if (detect) found += detector.Detect(io::ViewOfBgrMat(bgr)).found() ? 1 : 0;
    benchmark::DoNotOptimize(bgr.data);
    benchmark::ClobberMemory();
  }
  if (detect)
    state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}

void RenderArgs(benchmark::internal::Benchmark* b) {
  // view: 0 near (0.4 m), 1 far (2.5 m), 2 facing away; photometry: see PhotometryKind;
  // detect: 1 adds the fast detector on the rendered frame.
  b->ArgNames({"view", "photometry", "detect"});
  for (int view : {kNear, kFar, kAway}) {
    for (int kind : {kIdeal, kRealistic, kNoiseOnly, kBlurOnly}) b->Args({view, kind, 0});
    for (int kind : {kIdeal, kRealistic}) b->Args({view, kind, 1});
  }
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Render)->Apply(RenderArgs);

}  // namespace
}  // namespace mdock::bench
