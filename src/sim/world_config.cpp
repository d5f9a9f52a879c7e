#include "mdock/sim/world_config.hpp"

#include <cmath>
#include <sstream>

#include "config/system_sections.hpp"
#include "config/yaml_fields.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/util/range_check.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {

namespace {

using util::kPi;
constexpr double kDegToRad = util::kRadPerDeg;

std::string Format(double value, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << value;
  return s.str();
}

void ReadProfile(config::FieldReader& r, const YAML::Node& n, const std::string& p,
                 NoiseProfile& q) {
  r.Read(n, p, "pixel_noise_sigma", q.pixel_noise_sigma);
  r.Read(n, p, "gain_min", q.gain_min);
  r.Read(n, p, "gain_max", q.gain_max);
  r.Read(n, p, "colour_cast", q.colour_cast);
  r.Read(n, p, "blur_max_px", q.blur_max_px);
  r.Read(n, p, "latency_frames", q.latency_frames);
  r.Read(n, p, "mount_angle_error_deg", q.mount_angle_error_deg);
  r.Read(n, p, "mount_offset_error_mm", q.mount_offset_error_mm);
  r.Read(n, p, "wheel_speed_noise", q.wheel_speed_noise);
  r.Read(n, p, "wheel_speed_bias", q.wheel_speed_bias);
  r.Read(n, p, "link_loss", q.link_loss);
  r.Read(n, p, "link_delay_min_ms", q.link_delay_min_ms);
  r.Read(n, p, "link_delay_max_ms", q.link_delay_max_ms);
}

void ReadColour(config::FieldReader& r, const YAML::Node& n, const std::string& p, Rgb& colour) {
  std::vector<int> rgb;
  r.ReadList(n, p, "colour", rgb);
  if (rgb.empty()) return;
  if (rgb.size() != 3) {
    r.AddProblem(p + ".colour: expected [r, g, b]");
    return;
  }
  for (int c : rgb) {
    if (c < 0 || c > 255) {
      r.AddProblem(p + ".colour: each channel must be in [0, 255]");
      return;
    }
  }
  colour = {static_cast<std::uint8_t>(rgb[0]), static_cast<std::uint8_t>(rgb[1]),
            static_cast<std::uint8_t>(rgb[2])};
}

void ReadWorld(config::FieldReader& r, const YAML::Node& n, const std::string& p, WorldSpec& w) {
  r.Subsection(n, p, "mother", [&](const YAML::Node& m, const std::string& q) {
    r.Read(m, q, "body_length_m", w.mother.body_length_m);
    r.Read(m, q, "body_width_m", w.mother.body_width_m);
    r.Read(m, q, "body_height_m", w.mother.body_height_m);
    r.Read(m, q, "max_angular_speed_radps", w.mother.max_angular_speed_radps);
    r.Read(m, q, "max_angular_accel_radps2", w.mother.max_angular_accel_radps2);
  });
  r.Subsection(n, p, "station", [&](const YAML::Node& m, const std::string& q) {
    r.Read(m, q, "depth_m", w.station.depth_m);
    r.Read(m, q, "wall_thickness_m", w.station.wall_thickness_m);
    r.Read(m, q, "wall_height_m", w.station.wall_height_m);
    r.Read(m, q, "platform_thickness_m", w.station.platform_thickness_m);
  });
  r.Subsection(n, p, "benchmark", [&](const YAML::Node& m, const std::string& q) {
    r.Read(m, q, "width_m", w.benchmark.width_m);
    r.Read(m, q, "height_m", w.benchmark.height_m);
    r.Read(m, q, "hgs_height_m", w.benchmark.hgs_height_m);
    r.Read(m, q, "plate_margin_m", w.benchmark.plate_margin_m);
    r.Read(m, q, "standoff_m", w.benchmark.standoff_m);
  });
  r.Subsection(n, p, "child", [&](const YAML::Node& m, const std::string& q) {
    r.Read(m, q, "length_m", w.child.length_m);
    r.Read(m, q, "height_m", w.child.height_m);
    r.Read(m, q, "wheel_base_m", w.child.wheel_base_m);
    r.Read(m, q, "camera_forward_m", w.child.camera_forward_m);
    r.Read(m, q, "camera_height_m", w.child.camera_height_m);
    r.Read(m, q, "max_speed_mps", w.child.max_speed_mps);
    r.Read(m, q, "max_accel_mps2", w.child.max_accel_mps2);
    r.Read(m, q, "max_angular_speed_radps", w.child.max_angular_speed_radps);
    r.Read(m, q, "max_angular_accel_radps2", w.child.max_angular_accel_radps2);
  });
  r.Subsection(n, p, "room", [&](const YAML::Node& m, const std::string& q) {
    r.Read(m, q, "half_size_m", w.room.half_size_m);
    r.Read(m, q, "wall_height_m", w.room.wall_height_m);
    std::vector<Box> clutter;
    r.Sequence(m, q, "clutter", [&](const YAML::Node& b, const std::string& e) {
      Box box;
      double yaw_deg = 0.0;
      r.Read(b, e, "x_m", box.X_PB.x_m);
      r.Read(b, e, "y_m", box.X_PB.y_m);
      r.Read(b, e, "yaw_deg", yaw_deg);
      r.Read(b, e, "length_m", box.length_m);
      r.Read(b, e, "width_m", box.width_m);
      r.Read(b, e, "height_m", box.z_max_m);
      ReadColour(r, b, e, box.colour);
      box.X_PB.yaw_rad = yaw_deg * kDegToRad;
      clutter.push_back(box);
    });
    if (m["clutter"]) w.room.clutter = clutter;
  });
}

// The room's default clutter: furniture-like boxes along the walls (beyond 3.3 m from the
// mother, clear of every start up to 2.6 m from her), some of them red or green, so the
// detector sees the benchmark's colours where the benchmark is not.
std::vector<Box> DefaultClutter() {
  struct Item {
    double x, y, yaw_deg, l, w, h;
    Rgb c;
  };
  const Item items[] = {
      {-3.6, 1.5, 10, 0.5, 0.4, 0.45, {185, 35, 35}},  // red box
      {-3.5, -1.8, -20, 0.4, 0.4, 0.6, {40, 150, 60}},  // green box
      {-2.2, 3.65, 0, 0.9, 0.4, 0.7, {120, 85, 55}},  // brown cabinet
      {1.0, 3.6, 30, 0.35, 0.35, 0.35, {200, 40, 40}},  // red crate
      {3.3, 3.3, 0, 0.6, 0.6, 0.8, {60, 60, 160}},  // blue shelf
      {3.6, -0.5, 0, 0.4, 0.8, 0.5, {45, 160, 70}},  // green bin
      {1.6, -3.65, -15, 0.7, 0.4, 0.4, {170, 160, 150}},  // grey box
      {-1.2, -3.6, 5, 0.5, 0.5, 0.3, {190, 60, 40}},  // orange-red box
      {-3.5, -3.5, 0, 0.5, 0.5, 1.0, {50, 140, 50}},  // green plant stand
  };
  std::vector<Box> out;
  for (const Item& it : items) {
    Box b;
    b.X_PB = {it.x, it.y, it.yaw_deg * kDegToRad};
    b.length_m = it.l;
    b.width_m = it.w;
    b.z_min_m = 0.0;
    b.z_max_m = it.h;
    b.colour = it.c;
    out.push_back(b);
  }
  return out;
}

void ReadControl(config::FieldReader& r, const YAML::Node& n, const std::string& p,
                 control::ChildTaskParams& c, control::MotherTaskParams& m) {
  r.Subsection(n, p, "child", [&](const YAML::Node& x, const std::string& q) {
    control::ChildGains& g = c.gains;
    r.Read(x, q, "k_bearing_per_s", g.k_bearing_per_s);
    r.Read(x, q, "max_omega_radps", g.max_omega_radps);
    r.Read(x, q, "bearing_slowdown_rad", g.bearing_slowdown_rad);
    r.Read(x, q, "k_advance_per_s", g.k_advance_per_s);
    r.Read(x, q, "approach_min_speed_mps", g.approach_min_speed_mps);
    r.Read(x, q, "approach_max_speed_mps", g.approach_max_speed_mps);
    r.Read(x, q, "matching_min_speed_mps", g.matching_min_speed_mps);
    r.Read(x, q, "matching_max_speed_mps", g.matching_max_speed_mps);
    r.Read(x, q, "matching_centre_first_px", g.matching_centre_first_px);
    r.Read(x, q, "gate_band_m", g.gate_band_m);
    r.Read(x, q, "gate_dk_ratio", g.gate_dk_ratio);
    r.Read(x, q, "lookahead_fraction", g.lookahead_fraction);
    r.Read(x, q, "lookahead_min_m", g.lookahead_min_m);
    r.Read(x, q, "fov_margin_px", g.fov_margin_px);
    r.Read(x, q, "reposition_angle_rad", g.reposition_angle_rad);
    r.Read(x, q, "predock_distance_m", g.predock_distance_m);
    r.Read(x, q, "reposition_range_m", g.reposition_range_m);
    r.Read(x, q, "reposition_backoff_m", g.reposition_backoff_m);
    r.Read(x, q, "reposition_speed_mps", g.reposition_speed_mps);
    r.Read(x, q, "reposition_turn_radps", g.reposition_turn_radps);
    r.Read(x, q, "reposition_heading_gain_per_s", g.reposition_heading_gain_per_s);
    r.Read(x, q, "c4_move_on_speed_mps", c.c4_move_on_speed_mps);
    r.Read(x, q, "c4_move_on_max_s", c.c4_move_on_max_s);
    r.Read(x, q, "near_station_margin_m", c.near_station_margin_m);
    r.Read(x, q, "independent_backoff_confirm_s", c.independent_backoff_confirm_s);
    r.Read(x, q, "backoff_speed_mps", c.backoff_speed_mps);
    r.Read(x, q, "undock_speed_mps", c.undock_speed_mps);
    r.Read(x, q, "stall_window_s", c.stall_window_s);
    r.Read(x, q, "stall_min_ratio", c.stall_min_ratio);
    r.Read(x, q, "stall_min_speed_mps", c.stall_min_speed_mps);
    r.Read(x, q, "c1_frames", c.c1_frames);
    r.Read(x, q, "c2_frames", c.c2_frames);
    r.Read(x, q, "c3_frames", c.c3_frames);
    r.Read(x, q, "lost_frames_for_c4", c.lost_frames_for_c4);
    r.Read(x, q, "c4_move_on_m", c.c4_move_on_m);
    r.Read(x, q, "c4_move_on_matching_m", c.c4_move_on_matching_m);
    r.Read(x, q, "link_turn_speed_radps", c.link_turn_speed_radps);
    r.Read(x, q, "matching_stuck_s", c.matching_stuck_s);
    r.Read(x, q, "backoff_distance_m", c.backoff_distance_m);
    r.Read(x, q, "max_retries", c.max_retries);
    r.Read(x, q, "directed_speed_mps", c.directed_speed_mps);
    r.Read(x, q, "directed_heading_gain_per_s", c.directed_heading_gain_per_s);
    r.Read(x, q, "trim_time_constant_s", c.trim_time_constant_s);
    r.Read(x, q, "undock_distance_m", c.undock_distance_m);
    r.Subsection(x, q, "timeouts", [&](const YAML::Node& t, const std::string& tq) {
      r.Read(t, tq, "linking_s", c.timeouts.linking_s);
      r.Read(t, tq, "approaching_s", c.timeouts.approaching_s);
      r.Read(t, tq, "matching_s", c.timeouts.matching_s);
      r.Read(t, tq, "directed_s", c.timeouts.directed_s);
      r.Read(t, tq, "backing_off_s", c.timeouts.backing_off_s);
      r.Read(t, tq, "repositioning_s", c.timeouts.repositioning_s);
      r.Read(t, tq, "undocking_s", c.timeouts.undocking_s);
    });
  });
  r.Subsection(n, p, "mother", [&](const YAML::Node& x, const std::string& q) {
    r.Read(x, q, "k_align_radps", m.gains.k_align_radps);
    r.Read(x, q, "max_omega_radps", m.gains.max_omega_radps);
    r.Read(x, q, "min_omega_radps", m.gains.min_omega_radps);
    r.Read(x, q, "dead_band", m.gains.dead_band);
    r.Read(x, q, "max_su_scale", m.gains.max_su_scale);
    r.Read(x, q, "link_omega_radps", m.link_omega_radps);
    r.Read(x, q, "feature_timeout_s", m.feature_timeout_s);
    r.Read(x, q, "lift_delay_s", m.lift_delay_s);
    r.Read(x, q, "relink_s", m.relink_s);
    r.Subsection(x, q, "timeouts", [&](const YAML::Node& t, const std::string& tq) {
      r.Read(t, tq, "linking_s", m.timeouts.linking_s);
      r.Read(t, tq, "aligning_s", m.timeouts.aligning_s);
      r.Read(t, tq, "directing_s", m.timeouts.directing_s);
      r.Read(t, tq, "lifting_s", m.timeouts.lifting_s);
      r.Read(t, tq, "lowering_s", m.timeouts.lowering_s);
    });
  });
}

}  // namespace

WorldConfig WorldConfig::Defaults() {
  WorldConfig c;
  // Table 1, except h: H_GS 0.20 m above the floor and the camera at 0.08 m give
  // h = 12 cm, which keeps H_GS in view down to the criterion distance de = 22 cm
  // (Table 1's h = 23 cm does not: see README, "The default world").
  c.system.geometry.benchmark_height_cm =
      (c.world.benchmark.hgs_height_m - c.world.child.camera_height_m) * 100.0;
  c.world.station.entrance_width_m = c.system.geometry.entrance_width_cm / 100.0;
  c.world.child.width_m = c.system.geometry.child_width_cm / 100.0;
  c.world.room.clutter = DefaultClutter();
  c.profiles["realistic"] = RealisticProfile();
  c.profiles["ideal"] = IdealProfile();
  return c;
}

std::vector<std::string> WorldConfig::Validate() const {
  using util::Bound;
  using util::CheckRange;
  std::vector<std::string> p = system.Validate();
  const WorldSpec& w = world;
  CheckRange(p, "world.mother.body_length_m", w.mother.body_length_m, 0.05, 5.0);
  CheckRange(p, "world.mother.body_width_m", w.mother.body_width_m, 0.05, 5.0);
  CheckRange(p, "world.mother.body_height_m", w.mother.body_height_m, 0.05, 3.0);
  CheckRange(p, "world.mother.max_angular_speed_radps", w.mother.max_angular_speed_radps, 0.0, 10.0,
             Bound::kOpen);
  CheckRange(p, "world.mother.max_angular_accel_radps2", w.mother.max_angular_accel_radps2, 0.0,
             100.0, Bound::kOpen);
  CheckRange(p, "world.station.depth_m", w.station.depth_m, 0.05, 2.0);
  CheckRange(p, "world.station.wall_thickness_m", w.station.wall_thickness_m, 0.001, 0.5);
  CheckRange(p, "world.station.wall_height_m", w.station.wall_height_m, 0.0, 2.0);
  CheckRange(p, "world.station.platform_thickness_m", w.station.platform_thickness_m, 0.0, 0.2);
  CheckRange(p, "world.benchmark.width_m", w.benchmark.width_m, 0.01, 1.0);
  CheckRange(p, "world.benchmark.height_m", w.benchmark.height_m, 0.01, 1.0);
  CheckRange(p, "world.benchmark.hgs_height_m", w.benchmark.hgs_height_m, 0.0, 3.0, Bound::kOpen);
  CheckRange(p, "world.benchmark.plate_margin_m", w.benchmark.plate_margin_m, 0.0, 0.5);
  CheckRange(p, "world.benchmark.standoff_m", w.benchmark.standoff_m, 0.0, 0.5);
  CheckRange(p, "world.child.length_m", w.child.length_m, 0.02, 2.0);
  CheckRange(p, "world.child.height_m", w.child.height_m, 0.01, 2.0);
  CheckRange(p, "world.child.wheel_base_m", w.child.wheel_base_m, 0.01, 2.0);
  CheckRange(p, "world.child.camera_forward_m", w.child.camera_forward_m, 0.0, w.child.length_m / 2.0);
  CheckRange(p, "world.child.camera_height_m", w.child.camera_height_m, 0.0, 2.0, Bound::kOpen);
  CheckRange(p, "world.child.max_speed_mps", w.child.max_speed_mps, 0.0, 5.0, Bound::kOpen);
  CheckRange(p, "world.child.max_accel_mps2", w.child.max_accel_mps2, 0.0, 50.0, Bound::kOpen);
  CheckRange(p, "world.child.max_angular_speed_radps", w.child.max_angular_speed_radps, 0.0, 20.0,
             Bound::kOpen);
  CheckRange(p, "world.child.max_angular_accel_radps2", w.child.max_angular_accel_radps2, 0.0,
             200.0, Bound::kOpen);
  const double mother_reach_m =
      std::hypot(w.mother.body_length_m / 2.0 + w.station.depth_m, w.mother.body_width_m / 2.0);
  CheckRange(p, "world.room.half_size_m", w.room.half_size_m, mother_reach_m + 0.5, 100.0);
  CheckRange(p, "world.room.wall_height_m", w.room.wall_height_m, 0.0, 10.0, Bound::kOpen);
  for (std::size_t i = 0; i < w.room.clutter.size(); ++i) {
    const Box& b = w.room.clutter[i];
    const std::string e = "world.room.clutter[" + std::to_string(i) + "]";
    CheckRange(p, e + ".length_m", b.length_m, 0.0, 10.0, Bound::kOpen);
    CheckRange(p, e + ".width_m", b.width_m, 0.0, 10.0, Bound::kOpen);
    CheckRange(p, e + ".height_m", b.z_max_m, 0.0, 10.0, Bound::kOpen);
  }
  CheckRange(p, "simulation.camera_rate_hz", simulation.camera_rate_hz, 1.0, 200.0);
  CheckRange(p, "simulation.physics_substeps", simulation.physics_substeps, 1.0, 100.0);
  CheckRange(p, "simulation.max_time_s", simulation.max_time_s, 0.0, 36000.0, Bound::kOpen);
  CheckRange(p, "simulation.platform_lift_time_s", simulation.platform_lift_time_s, 0.0, 60.0);
  CheckRange(p, "calibration.matching_distance_m", calibration.matching_distance_m,
             system.docking.criterion_distance_cm / 100.0, 5.0);
  CheckRange(p, "calibration.max_angle_deg", calibration.max_angle_deg, 0.0, 85.0);
  CheckRange(p, "calibration.angle_step_deg", calibration.angle_step_deg, 0.1, 90.0);
  for (const char* name : {"realistic", "ideal"}) {
    if (!profiles.count(name)) p.push_back(std::string("profiles.") + name + ": missing");
  }
  for (const auto& [name, profile] : profiles) {
    for (std::string& q : profile.Validate("profiles." + name)) p.push_back(std::move(q));
  }

  // The robots' tuning; the task machines' own checks name the fields.
  for (std::string& q : child.Validate()) {
    if (q.rfind("gains.", 0) == 0) q = q.substr(6);
    p.push_back("control.child." + q);
  }
  for (std::string& q : mother.Validate()) {
    if (q.rfind("gains.", 0) == 0) q = q.substr(6);
    p.push_back("control.mother." + q);
  }

  // Consistency between the paper's parameters and the world they describe.
  const double h_world_cm = (w.benchmark.hgs_height_m - w.child.camera_height_m) * 100.0;
  if (std::abs(system.geometry.benchmark_height_cm - h_world_cm) > 0.05) {
    p.push_back("geometry.benchmark_height_cm: " + Format(system.geometry.benchmark_height_cm) +
                " disagrees with world.benchmark.hgs_height_m - world.child.camera_height_m = " +
                Format(h_world_cm) + " cm");
  }
  if (h_world_cm <= 0.0) {
    p.push_back("world.benchmark.hgs_height_m: H_GS must be above the camera (h > 0)");
  }
  if (w.child.width_m >= w.station.entrance_width_m) {
    p.push_back("geometry.child_width_cm: the child (" + Format(w.child.width_m * 100.0) +
                " cm) does not fit the entrance (" + Format(w.station.entrance_width_m * 100.0) +
                " cm)");
  }
  if (w.child.length_m > w.station.depth_m) {
    p.push_back("world.child.length_m: the child (" + Format(w.child.length_m) +
                " m) is longer than the platform (world.station.depth_m " +
                Format(w.station.depth_m) + " m)");
  }
  if (w.benchmark.width_m + 2.0 * w.benchmark.plate_margin_m > w.station.entrance_width_m) {
    p.push_back("world.benchmark.width_m: the plate (" +
                Format(w.benchmark.width_m + 2.0 * w.benchmark.plate_margin_m) +
                " m wide) does not fit between the station walls");
  }
  // H_GS must be in the camera's view at the criterion distance, or eq. 7 can never hold
  // (Table 1's h = 23 cm at de = 22 cm is not: it needs de >= 33.5 cm).
  if (h_world_cm > 0.0 && system.Validate().empty()) {
    const geometry::CameraIntrinsics cam = system.intrinsics();
    const double half_vfov_rad = std::atan((cam.height_px - 1) / 2.0 / cam.ky_px);
    const double tilt_rad = system.camera.tilt_deg * kDegToRad;
    // Keep the check offset's worth of rows above H_GS inside the image.
    const double margin_rad = std::atan(2.0 * system.detector.check_offset_px / cam.ky_px);
    const double max_elevation_rad = tilt_rad + half_vfov_rad - margin_rad;
    const double de_cm = system.docking.criterion_distance_cm;
    const double elevation_rad = std::atan2(h_world_cm, de_cm);
    if (elevation_rad > max_elevation_rad) {
      p.push_back("docking.criterion_distance_cm: at " + Format(de_cm) + " cm, H_GS (h = " +
                  Format(h_world_cm) + " cm) is outside the camera's view; it is in view from " +
                  Format(h_world_cm / std::tan(max_elevation_rad), 3) + " cm");
    }
  }
  return p;
}

robot::RobotConfig WorldConfig::robot() const {
  robot::RobotConfig r;
  r.camera = system.intrinsics();
  r.tilt_rad = system.camera.tilt_deg * kDegToRad;
  r.tolerance_u_px = system.docking.tolerance_u_px;
  r.tolerance_k = system.docking.tolerance_k;
  r.criterion_distance_m = system.docking.criterion_distance_cm / 100.0;
  r.detector = system.detector;
  r.team = TeamGeometryOf(world);
  r.camera_rate_hz = simulation.camera_rate_hz;
  r.max_task_time_s = simulation.max_time_s;
  r.child = child;
  r.mother = mother;
  return r;
}

std::string WorldConfig::CalibrationPath() const {
  const std::string& f = simulation.calibration_file;
  if (f.empty() || f.front() == '/' || source_dir.empty()) return f;
  return source_dir + "/" + f;
}

WorldConfig ParseWorldConfig(const std::string& yaml_text, const std::string& source_name,
                             const std::string& source_dir) {
  const YAML::Node root = config::LoadYamlDocument(yaml_text, source_name);
  WorldConfig c = WorldConfig::Defaults();
  c.source_dir = source_dir;
  config::FieldReader r;
  config::ReadSystemSections(r, root, c.system);
  if (root["docking"] && root["docking"]["criterion_su_px"]) {
    r.AddProblem("docking.criterion_su_px: in a world file seu is measured by `mdock calibrate` "
                 "and read from the calibration file");
  }
  r.Section(root, "world", [&](const YAML::Node& n, const std::string& p) {
    ReadWorld(r, n, p, c.world);
  });
  r.Section(root, "simulation", [&](const YAML::Node& n, const std::string& p) {
    r.Read(n, p, "camera_rate_hz", c.simulation.camera_rate_hz);
    r.Read(n, p, "physics_substeps", c.simulation.physics_substeps);
    r.Read(n, p, "max_time_s", c.simulation.max_time_s);
    r.Read(n, p, "platform_lift_time_s", c.simulation.platform_lift_time_s);
    r.Read(n, p, "calibration_file", c.simulation.calibration_file);
  });
  r.Section(root, "calibration", [&](const YAML::Node& n, const std::string& p) {
    r.Read(n, p, "matching_distance_m", c.calibration.matching_distance_m);
    r.Read(n, p, "max_angle_deg", c.calibration.max_angle_deg);
    r.Read(n, p, "angle_step_deg", c.calibration.angle_step_deg);
  });
  r.Section(root, "profiles", [&](const YAML::Node& n, const std::string& p) {
    for (const auto& kv : n) {
      const std::string name = kv.first.Scalar();
      NoiseProfile profile = name == "ideal" ? IdealProfile() : RealisticProfile();
      r.Subsection(n, p, name, [&](const YAML::Node& m, const std::string& q) {
        ReadProfile(r, m, q, profile);
      });
      c.profiles[name] = profile;
    }
  });
  r.Section(root, "control", [&](const YAML::Node& n, const std::string& p) {
    ReadControl(r, n, p, c.child, c.mother);
  });
  r.RejectUnknown(root, "");
  // The world takes be and bc from the paper's geometry section: one value each.
  c.world.station.entrance_width_m = c.system.geometry.entrance_width_cm / 100.0;
  c.world.child.width_m = c.system.geometry.child_width_cm / 100.0;
  // Fields that failed to parse kept their defaults, so validating the rest adds no
  // false reports.
  std::vector<std::string> problems = r.problems();
  for (std::string& q : c.Validate()) problems.push_back(std::move(q));
  if (!problems.empty()) throw config::ConfigError(source_name, problems);
  return c;
}

WorldConfig LoadWorldConfig(const std::string& path) {
  const std::string text = config::ReadTextFile(path);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  return ParseWorldConfig(text, path, dir);
}

}  // namespace mdock::sim
