// The bodies of the team as the world file's `world` section describes them (SI units):
// the mother's body and turn limits, her docking station, the benchmark on it, and the
// child. The robots take what their laws need of them (robot::TeamGeometry); the
// simulator draws and collides them. The colours are how the simulator draws them; they
// are not in the file.
#pragma once

#include <cstdint>

#include "mdock/robot/team_geometry.hpp"
#include "mdock/util/fields.hpp"

namespace mdock::config {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

// A ring of range sensors on a robot (robot::RangeScan): beams evenly spaced all round.
struct RangeRingSpec {
  int beams = 36;                // 0: none fitted
  double max_range_m = 1.0;      // a beam sees nothing farther
  double noise_sigma_m = 0.003;  // Gaussian, fresh for every beam and reading

  template <class Archive>
  void Serialize(Archive& a) {
    using util::In;
    a.Field("beams", beams, In(0, 36));
    a.Field("max_range_m", max_range_m, In(0.0, 20.0, util::Bound::kOpen));
    a.Field("noise_sigma_m", noise_sigma_m, In(0.0, 1.0));
  }
};

struct MotherSpec {
  double body_length_m = 0.60;  // along x
  double body_width_m = 0.50;   // along y
  double body_height_m = 0.35;
  Rgb body_colour{70, 80, 95};
  double max_angular_speed_radps = 0.6;
  double max_angular_accel_radps2 = 2.0;
  // Her proximity ring, measuring from her centre: 36 beams (10 deg apart, so that a child
  // at the sweep's edge is always seen by at least one), reaching 1 m.
  RangeRingSpec proximity{36, 1.0, 0.003};

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("body_length_m", body_length_m, In(0.05, 5.0));
    a.Field("body_width_m", body_width_m, In(0.05, 5.0));
    a.Field("body_height_m", body_height_m, In(0.05, 3.0));
    a.Field("max_angular_speed_radps", max_angular_speed_radps, In(0.0, 10.0, Bound::kOpen));
    a.Field("max_angular_accel_radps2", max_angular_accel_radps2, In(0.0, 100.0, Bound::kOpen));
    a.Section("proximity", proximity);
  }
};

struct StationSpec {
  double entrance_width_m =
      0.19;               // be: between the walls' inner faces (geometry.entrance_width_cm)
  double depth_m = 0.26;  // length of the walls and of the platform, along the entry axis
  double wall_thickness_m = 0.02;
  double wall_height_m = 0.12;
  double platform_thickness_m = 0.012;
  // Storing capsules above the platform: it lifts a docked child to capsule k's level
  // (k + 1) / capsules of its travel, and brings it down from there.
  int capsules = 3;
  Rgb wall_colour{150, 150, 140};
  Rgb platform_colour{90, 90, 90};

  template <class Archive>
  void Serialize(Archive& a) {
    using util::In;
    a.Field("depth_m", depth_m, In(0.05, 2.0));
    a.Field("wall_thickness_m", wall_thickness_m, In(0.001, 0.5));
    a.Field("wall_height_m", wall_height_m, In(0.0, 2.0));
    a.Field("platform_thickness_m", platform_thickness_m, In(0.0, 0.2));
    a.Field("capsules", capsules, In(1, 8));
  }
};

// The red/green checker on its plate, hung at the back of the platform (on the mother's
// rear face), facing -x of M along the entry axis, centred on it.
struct BenchmarkSpec {
  double width_m = 0.12;         // length of H_GS: the checker's full width
  double height_m = 0.10;        // the checker's full height; H_GS at its middle
  double hgs_height_m = 0.20;    // height of H_GS above the floor
  double plate_margin_m = 0.02;  // white plate around the checker
  double standoff_m = 0.005;     // gap between the plate and the mother's rear face
  Rgb red{200, 30, 30};
  Rgb green{30, 170, 50};
  Rgb plate{225, 225, 220};

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("width_m", width_m, In(0.01, 1.0));
    a.Field("height_m", height_m, In(0.01, 1.0));
    a.Field("hgs_height_m", hgs_height_m, In(0.0, 3.0, Bound::kOpen));
    a.Field("plate_margin_m", plate_margin_m, In(0.0, 0.5));
    a.Field("standoff_m", standoff_m, In(0.0, 0.5));
  }
};

struct ChildSpec {
  double length_m = 0.20;
  double width_m = 0.17;  // bc (geometry.child_width_cm)
  double height_m = 0.10;
  double wheel_base_m = 0.15;       // distance between the two wheels
  double camera_forward_m = 0.095;  // camera ahead of the footprint's centre
  double camera_height_m = 0.08;    // optical centre above the floor
  double max_speed_mps = 0.30;
  double max_accel_mps2 = 0.6;
  double max_angular_speed_radps = 1.5;
  double max_angular_accel_radps2 = 4.0;
  // Its proximity ring, measuring clearance from its footprint: 16 beams, 0.6 m.
  RangeRingSpec proximity{16, 0.6, 0.005};
  Rgb colour{200, 170, 40};

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    constexpr Bound kOpen = Bound::kOpen;
    a.Field("length_m", length_m, In(0.02, 2.0));
    a.Field("height_m", height_m, In(0.01, 2.0));
    a.Field("wheel_base_m", wheel_base_m, In(0.01, 2.0));
    a.Field("camera_forward_m", camera_forward_m, In(0.0, length_m / 2.0));
    a.Field("camera_height_m", camera_height_m, In(0.0, 2.0, kOpen));
    a.Field("max_speed_mps", max_speed_mps, In(0.0, 5.0, kOpen));
    a.Field("max_accel_mps2", max_accel_mps2, In(0.0, 50.0, kOpen));
    a.Field("max_angular_speed_radps", max_angular_speed_radps, In(0.0, 20.0, kOpen));
    a.Field("max_angular_accel_radps2", max_angular_accel_radps2, In(0.0, 200.0, kOpen));
    a.Section("proximity", proximity);
  }
};

// The world section's bodies (the simulator adds the room).
struct TeamSpec {
  MotherSpec mother;
  StationSpec station;
  BenchmarkSpec benchmark;
  ChildSpec child;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Section("mother", mother);
    a.Section("station", station);
    a.Section("benchmark", benchmark);
    a.Section("child", child);
  }
};

// How far the mother reaches from her centre (her body's corners, or her station's).
double MotherReachM(const TeamSpec& team);

// The bodies as the robots' own laws know them.
robot::TeamGeometry TeamGeometryOf(const TeamSpec& team);

}  // namespace mdock::config
