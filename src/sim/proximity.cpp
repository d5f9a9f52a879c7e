#include "mdock/sim/proximity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mdock/util/angles.hpp"

namespace mdock::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A beam sees the nearest thing within its cone, which spans the gap to the next beam
// (IR and time-of-flight sensors have wide cones): the cone is sampled by a fan of rays.
constexpr int kRaysPerBeam = 5;
double RayOffsetRad(int beams, int k) {
  return (static_cast<double>(k) / (kRaysPerBeam - 1) - 0.5) * 0.9 * (2.0 * util::kPi / beams);
}

// A reading as the sensor reports it: the true range with noise, nothing beyond its reach.
double Read(const config::RangeRingSpec& ring, double true_range_m, util::Random& noise) {
  // Drawn for every beam, seen or not, so that the stream does not depend on the scene.
  const double error_m = ring.noise_sigma_m * noise.Normal();
  if (!(true_range_m <= ring.max_range_m)) return kInf;
  return std::max(0.0, true_range_m + error_m);
}

}  // namespace

double RayToBoxM(const Point2& origin_W, double direction_rad, const Box& box, const Pose2& X_WP) {
  const Pose2 X_WB = Compose(X_WP, box.X_PB);
  const Point2 o = Transform(Inverse(X_WB), origin_W);  // in the box's own frame
  const double dx = std::cos(direction_rad - X_WB.yaw_rad);
  const double dy = std::sin(direction_rad - X_WB.yaw_rad);
  // Slabs: the ray's parameter interval inside |x| <= L/2, then inside |y| <= W/2.
  double t_in = 0.0, t_out = kInf;
  const double origin[2] = {o.x_m, o.y_m}, dir[2] = {dx, dy};
  const double half[2] = {box.length_m / 2.0, box.width_m / 2.0};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-12) {
      if (std::abs(origin[k]) > half[k]) return kInf;
      continue;
    }
    double t0 = (-half[k] - origin[k]) / dir[k];
    double t1 = (half[k] - origin[k]) / dir[k];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return kInf;
  }
  return t_in;
}

double RayToRoomWallM(const Point2& origin_W, double direction_rad, double half_size_m) {
  const double dx = std::cos(direction_rad), dy = std::sin(direction_rad);
  double t = kInf;
  if (dx > 1e-12) t = std::min(t, (half_size_m - origin_W.x_m) / dx);
  if (dx < -1e-12) t = std::min(t, (-half_size_m - origin_W.x_m) / dx);
  if (dy > 1e-12) t = std::min(t, (half_size_m - origin_W.y_m) / dy);
  if (dy < -1e-12) t = std::min(t, (-half_size_m - origin_W.y_m) / dy);
  return std::max(0.0, t);
}

Box ChildFootprintBox(const config::ChildSpec& child) {
  Box b;
  b.length_m = child.length_m;
  b.width_m = child.width_m;
  b.z_max_m = child.height_m;
  return b;
}

robot::RangeScan MotherRingScan(const config::RangeRingSpec& ring, const Pose2& X_WM,
                                const config::ChildSpec& child,
                                const std::vector<Pose2>& children_W, util::Random& noise) {
  robot::RangeScan scan;
  scan.beams = std::min(ring.beams, robot::RangeScan::kMaxBeams);
  const Box footprint = ChildFootprintBox(child);
  const Point2 centre{X_WM.x_m, X_WM.y_m};
  for (int i = 0; i < scan.beams; ++i) {
    double range_m = kInf;
    for (int k = 0; k < kRaysPerBeam; ++k) {
      const double direction_rad = X_WM.yaw_rad + scan.BearingRad(i) + RayOffsetRad(scan.beams, k);
      for (const Pose2& X_WK : children_W) {
        range_m = std::min(range_m, RayToBoxM(centre, direction_rad, footprint, X_WK));
      }
    }
    scan.range_m[i] = Read(ring, range_m, noise);
  }
  return scan;
}

robot::RangeScan ChildRingScan(const config::RangeRingSpec& ring, const config::ChildSpec& child,
                               std::size_t self, const std::vector<Pose2>& children_W,
                               const MotherParts& mother, const Pose2& X_WM,
                               const std::vector<Box>& clutter_W, double room_half_size_m,
                               util::Random& noise) {
  robot::RangeScan scan;
  scan.beams = std::min(ring.beams, robot::RangeScan::kMaxBeams);
  const Box footprint = ChildFootprintBox(child);
  const Pose2& X_WK = children_W[self];
  const Point2 centre{X_WK.x_m, X_WK.y_m};
  for (int i = 0; i < scan.beams; ++i) {
    double clearance_m = kInf;
    for (int k = 0; k < kRaysPerBeam; ++k) {
      const double bearing_rad = scan.BearingRad(i) + RayOffsetRad(scan.beams, k);
      const double direction_rad = X_WK.yaw_rad + bearing_rad;
      // From the centre out of its own footprint: the clearance is what lies beyond.
      const double c = std::abs(std::cos(bearing_rad)), s = std::abs(std::sin(bearing_rad));
      const double own_m = std::min(c > 1e-12 ? footprint.length_m / 2.0 / c : kInf,
                                    s > 1e-12 ? footprint.width_m / 2.0 / s : kInf);
      double range_m = RayToRoomWallM(centre, direction_rad, room_half_size_m);
      for (const Box* part : {&mother.body, &mother.left_wall, &mother.right_wall}) {
        range_m = std::min(range_m, RayToBoxM(centre, direction_rad, *part, X_WM));
      }
      for (std::size_t j = 0; j < children_W.size(); ++j) {
        if (j != self) {
          range_m = std::min(range_m, RayToBoxM(centre, direction_rad, footprint, children_W[j]));
        }
      }
      for (const Box& box : clutter_W) {
        range_m = std::min(range_m, RayToBoxM(centre, direction_rad, box, Pose2{}));
      }
      clearance_m = std::min(clearance_m, std::max(0.0, range_m - own_m));
    }
    scan.range_m[i] = Read(ring, clearance_m, noise);
  }
  return scan;
}

}  // namespace mdock::sim
