// The simulated world: a planar floor in a room, the mother with her docking station, the
// child with its camera, and clutter. Plain structs with defaults (config/world.yaml holds
// the same values); everything is in metres and radians.
//
// Frames (Drake's notation, X_AB = pose of frame B in frame A):
//   W  world: the floor plane, z up. The mother's centre stays at its origin (she only
//      turns on the spot), and at t = 0 her frame coincides with W.
//   M  mother: origin at her centre, +x her forward, +y her left. The station entrance
//      faces -x: the platform and the two walls stick out behind her body.
//   K  child: origin at the centre of its footprint, +x its heading, +y its left.
//   C  camera: at the child's front, Z_C its optical axis (tilted up by theta), X_C to the
//      image's right, Y_C down in the image (the paper's {C}).
// The paper's {R} (camera projected on the ground, Y_R the heading, X_R to the right) is
// K translated to the camera and turned by -90 degrees.
#pragma once

#include <cstdint>
#include <vector>

#include "mdock/robot/team_geometry.hpp"

namespace mdock::sim {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

// X_AC = X_AB * X_BC.
Pose2 Compose(const Pose2& X_AB, const Pose2& X_BC);
Pose2 Inverse(const Pose2& X_AB);
// p_A = X_AB * p_B.
Point2 Transform(const Pose2& X_AB, const Point2& p_B);

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

// An upright cuboid standing on (or floating above) the floor, placed in a parent frame P.
struct Box {
  Pose2 X_PB;             // centre of its footprint and its yaw
  double length_m = 0.0;  // along its own x
  double width_m = 0.0;   // along its own y
  double z_min_m = 0.0;
  double z_max_m = 0.0;
  Rgb colour;
};

struct MotherSpec {
  double body_length_m = 0.60;  // along x
  double body_width_m = 0.50;   // along y
  double body_height_m = 0.35;
  Rgb body_colour{70, 80, 95};
  double max_angular_speed_radps = 0.6;
  double max_angular_accel_radps2 = 2.0;
};

struct StationSpec {
  double entrance_width_m = 0.19;  // be: between the inner faces of the two walls
  double depth_m = 0.26;           // length of the walls and of the platform, along the entry axis
  double wall_thickness_m = 0.02;
  double wall_height_m = 0.12;
  double platform_thickness_m = 0.012;
  Rgb wall_colour{150, 150, 140};
  Rgb platform_colour{90, 90, 90};
};

// The red/green checker on its plate, hung at the back of the platform (on the mother's
// rear face), facing -x of M along the entry axis, centred on it.
struct BenchmarkSpec {
  double width_m = 0.12;        // length of H_GS: the checker's full width
  double height_m = 0.10;       // the checker's full height; H_GS at its middle
  double hgs_height_m = 0.20;   // height of H_GS above the floor
  double plate_margin_m = 0.02; // white plate around the checker
  double standoff_m = 0.005;    // gap between the plate and the mother's rear face
  Rgb red{200, 30, 30};
  Rgb green{30, 170, 50};
  Rgb plate{225, 225, 220};
};

struct ChildSpec {
  double length_m = 0.20;
  double width_m = 0.17;        // bc
  double height_m = 0.10;
  double wheel_base_m = 0.15;   // distance between the two wheels
  double camera_forward_m = 0.095;  // camera ahead of the footprint's centre
  double camera_height_m = 0.08;    // optical centre above the floor
  double max_speed_mps = 0.30;
  double max_accel_mps2 = 0.6;
  double max_angular_speed_radps = 1.5;
  double max_angular_accel_radps2 = 4.0;
  Rgb colour{200, 170, 40};
};

struct RoomSpec {
  double half_size_m = 4.0;     // square room [-s, s]^2 centred on the mother
  double wall_height_m = 1.2;
  Rgb floor_colour{120, 110, 100};
  Rgb wall_colour{185, 185, 175};
  std::vector<Box> clutter;     // in W; red and green objects included
};

struct WorldSpec {
  MotherSpec mother;
  StationSpec station;
  BenchmarkSpec benchmark;
  ChildSpec child;
  RoomSpec room;
};

// The parts of the mother in her frame M, derived from the spec.
struct MotherParts {
  Box body;
  Box left_wall;   // +y side
  Box right_wall;  // -y side
  Box platform;
  // The benchmark: Ih (centre of H_GS) in M, and the plane it lies in faces -x of M.
  double ih_x_m = 0.0;
  double ih_y_m = 0.0;
  double ih_z_m = 0.0;
  double rear_x_m = 0.0;      // x of the body's rear face
  double entrance_x_m = 0.0;  // x of the station entrance (the walls' outer ends)
};

MotherParts BuildMotherParts(const WorldSpec& world);

// The bodies as the robots' own laws know them (robot::TeamGeometry).
robot::TeamGeometry TeamGeometryOf(const WorldSpec& world);

// The footprint corners of a box in its parent frame, counter-clockwise.
std::vector<Point2> FootprintCorners(const Box& box);

// Pose of the camera's ground point ({R}'s origin) in K: forward of the centre.
Pose2 CameraGroundInChild(const ChildSpec& child);

}  // namespace mdock::sim
