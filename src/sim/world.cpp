#include "mdock/sim/world.hpp"
#include "mdock/util/angles.hpp"

#include <cmath>

namespace mdock::sim {

Pose2 Compose(const Pose2& X_AB, const Pose2& X_BC) {
  const double c = std::cos(X_AB.yaw_rad), s = std::sin(X_AB.yaw_rad);
  return {X_AB.x_m + c * X_BC.x_m - s * X_BC.y_m, X_AB.y_m + s * X_BC.x_m + c * X_BC.y_m,
          util::WrapToPi(X_AB.yaw_rad + X_BC.yaw_rad)};
}

Pose2 Inverse(const Pose2& X_AB) {
  const double c = std::cos(X_AB.yaw_rad), s = std::sin(X_AB.yaw_rad);
  return {-c * X_AB.x_m - s * X_AB.y_m, s * X_AB.x_m - c * X_AB.y_m, util::WrapToPi(-X_AB.yaw_rad)};
}

Point2 Transform(const Pose2& X_AB, const Point2& p_B) {
  const double c = std::cos(X_AB.yaw_rad), s = std::sin(X_AB.yaw_rad);
  return {X_AB.x_m + c * p_B.x_m - s * p_B.y_m, X_AB.y_m + s * p_B.x_m + c * p_B.y_m};
}

MotherParts BuildMotherParts(const WorldSpec& world) {
  const MotherSpec& m = world.mother;
  const StationSpec& st = world.station;
  const BenchmarkSpec& b = world.benchmark;
  const robot::StationLayout layout = robot::LayOutStation(config::TeamGeometryOf(world));
  MotherParts parts;
  parts.rear_x_m = layout.rear_x_m;
  parts.entrance_x_m = layout.entrance_x_m;

  parts.body.X_PB = {0.0, 0.0, 0.0};
  parts.body.length_m = m.body_length_m;
  parts.body.width_m = m.body_width_m;
  parts.body.z_min_m = 0.0;
  parts.body.z_max_m = m.body_height_m;
  parts.body.colour = m.body_colour;

  const double wall_centre_x = parts.rear_x_m - st.depth_m / 2.0;
  const double wall_centre_y = st.entrance_width_m / 2.0 + st.wall_thickness_m / 2.0;
  for (Box* wall : {&parts.left_wall, &parts.right_wall}) {
    wall->length_m = st.depth_m;
    wall->width_m = st.wall_thickness_m;
    wall->z_min_m = 0.0;
    wall->z_max_m = st.wall_height_m;
    wall->colour = st.wall_colour;
  }
  parts.left_wall.X_PB = {wall_centre_x, wall_centre_y, 0.0};
  parts.right_wall.X_PB = {wall_centre_x, -wall_centre_y, 0.0};

  parts.platform.X_PB = {wall_centre_x, 0.0, 0.0};
  parts.platform.length_m = st.depth_m;
  parts.platform.width_m = st.entrance_width_m;
  parts.platform.z_min_m = 0.0;
  parts.platform.z_max_m = st.platform_thickness_m;
  parts.platform.colour = st.platform_colour;

  parts.ih_x_m = layout.ih_x_m;
  parts.ih_y_m = 0.0;
  parts.ih_z_m = b.hgs_height_m;
  return parts;
}

std::vector<Point2> FootprintCorners(const Box& box) {
  const double hx = box.length_m / 2.0, hy = box.width_m / 2.0;
  const Point2 local[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::vector<Point2> out;
  out.reserve(4);
  for (const Point2& p : local) out.push_back(Transform(box.X_PB, p));
  return out;
}

Box ClutterBox::ToBox() const {
  Box b;
  b.X_PB = {x_m, y_m, yaw_deg * util::kRadPerDeg};
  b.length_m = length_m;
  b.width_m = width_m;
  b.z_min_m = bottom_m;
  b.z_max_m = height_m;
  b.colour = {static_cast<std::uint8_t>(colour[0]), static_cast<std::uint8_t>(colour[1]),
              static_cast<std::uint8_t>(colour[2])};
  return b;
}

std::vector<Box> RoomSpec::ClutterBoxes() const {
  std::vector<Box> boxes;
  boxes.reserve(clutter.size());
  for (const ClutterBox& c : clutter) boxes.push_back(c.ToBox());
  return boxes;
}

Pose2 CameraGroundInChild(const ChildSpec& child) { return {child.camera_forward_m, 0.0, 0.0}; }

}  // namespace mdock::sim
