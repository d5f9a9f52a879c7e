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

#include <array>
#include <cstdint>
#include <vector>

#include "mdock/config/team_spec.hpp"
#include "mdock/robot/team_geometry.hpp"
#include "mdock/util/fields.hpp"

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

using config::BenchmarkSpec;
using config::ChildSpec;
using config::MotherSpec;
using config::Rgb;
using config::StationSpec;

// An upright cuboid standing on (or floating above) the floor, placed in a parent frame P.
struct Box {
  Pose2 X_PB;             // centre of its footprint and its yaw
  double length_m = 0.0;  // along its own x
  double width_m = 0.0;   // along its own y
  double z_min_m = 0.0;
  double z_max_m = 0.0;
  Rgb colour;
};

// A box of furniture as the world file gives it (world.room.clutter), in W.
struct ClutterBox {
  double x_m = 0.0, y_m = 0.0, yaw_deg = 0.0;
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;  // none: the file must give them
  double bottom_m = 0.0;                                 // above the floor (one box on another)
  std::array<int, 3> colour{0, 0, 0};                    // r, g, b

  template <class Archive>
  void Serialize(Archive& a) {
    const util::Range size = util::In(0.0, 10.0, util::Bound::kOpen);
    // Within the largest room (half_size_m <= 100) and a few turns: finite, and far from
    // where the geometry's arithmetic would lose its digits.
    a.Field("x_m", x_m, util::In(-100.0, 100.0));
    a.Field("y_m", y_m, util::In(-100.0, 100.0));
    a.Field("yaw_deg", yaw_deg, util::In(-3600.0, 3600.0));
    a.Field("length_m", length_m, size);
    a.Field("width_m", width_m, size);
    a.Field("height_m", height_m, size);
    a.Field("bottom_m", bottom_m,
            util::In(0.0, height_m, util::Bound::kClosed, util::Bound::kOpen));
    a.Field("colour", colour, util::In(0, 255));
  }
  Box ToBox() const;
};

struct RoomSpec {
  double half_size_m = 4.0;  // square room [-s, s]^2 centred on the mother
  double wall_height_m = 1.2;
  Rgb floor_colour{120, 110, 100};
  Rgb wall_colour{185, 185, 175};
  std::vector<ClutterBox> clutter;  // red and green objects included

  // min_half_size_m: the mother must fit, with room to spare.
  template <class Archive>
  void Serialize(Archive& a, double min_half_size_m) {
    a.Field("half_size_m", half_size_m, util::In(min_half_size_m, 100.0));
    a.Field("wall_height_m", wall_height_m, util::In(0.0, 10.0, util::Bound::kOpen));
    a.List("clutter", clutter);
  }
  // The clutter as boxes standing on the floor, in W.
  std::vector<Box> ClutterBoxes() const;
};

// The bodies (config::TeamSpec: mother, station, benchmark, child) and the room.
struct WorldSpec : config::TeamSpec {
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

// The footprint corners of a box in its parent frame, counter-clockwise.
std::vector<Point2> FootprintCorners(const Box& box);

// Pose of the camera's ground point ({R}'s origin) in K: forward of the centre.
Pose2 CameraGroundInChild(const ChildSpec& child);

}  // namespace mdock::sim
