#include "mdock/sim/world_config.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mdock::sim {
namespace {

std::string Problems(const std::string& yaml) {
  try {
    ParseWorldConfig(yaml, "test.yaml", ".");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldConfig, ShippedWorldFileEqualsTheDefaults) {
  const WorldConfig file = LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml");
  const WorldConfig d = WorldConfig::Defaults();
  EXPECT_DOUBLE_EQ(file.system.geometry.benchmark_height_cm, d.system.geometry.benchmark_height_cm);
  EXPECT_DOUBLE_EQ(file.system.docking.criterion_distance_cm,
                   d.system.docking.criterion_distance_cm);
  EXPECT_DOUBLE_EQ(file.world.benchmark.hgs_height_m, d.world.benchmark.hgs_height_m);
  EXPECT_DOUBLE_EQ(file.world.child.camera_height_m, d.world.child.camera_height_m);
  EXPECT_DOUBLE_EQ(file.world.station.depth_m, d.world.station.depth_m);
  EXPECT_DOUBLE_EQ(file.world.station.entrance_width_m, 0.19);
  EXPECT_DOUBLE_EQ(file.world.child.width_m, 0.17);
  ASSERT_EQ(file.world.room.clutter.size(), d.world.room.clutter.size());
  for (std::size_t i = 0; i < d.world.room.clutter.size(); ++i) {
    EXPECT_DOUBLE_EQ(file.world.room.clutter[i].x_m, d.world.room.clutter[i].x_m);
    EXPECT_DOUBLE_EQ(file.world.room.clutter[i].yaw_deg, d.world.room.clutter[i].yaw_deg);
    EXPECT_EQ(file.world.room.clutter[i].colour, d.world.room.clutter[i].colour);
  }
  EXPECT_DOUBLE_EQ(file.simulation.camera_rate_hz, d.simulation.camera_rate_hz);
  EXPECT_DOUBLE_EQ(file.calibration.matching_distance_m, d.calibration.matching_distance_m);
  EXPECT_DOUBLE_EQ(file.profiles.at("realistic").link_loss, 0.05);
  EXPECT_DOUBLE_EQ(file.profiles.at("ideal").pixel_noise_sigma, 0.0);
  EXPECT_EQ(file.profiles.at("realistic").latency_frames, 1);
  EXPECT_TRUE(d.Validate().empty());
  EXPECT_EQ(file.CalibrationPath(), std::string(MDOCK_SOURCE_DIR "/config/calibration.yaml"));
  // The control section repeats the task machines' defaults.
  EXPECT_DOUBLE_EQ(file.child.gains.k_bearing_per_s, d.child.gains.k_bearing_per_s);
  EXPECT_DOUBLE_EQ(file.child.gains.gate_dk_ratio, d.child.gains.gate_dk_ratio);
  EXPECT_DOUBLE_EQ(file.child.directed_heading_gain_per_s, d.child.directed_heading_gain_per_s);
  EXPECT_EQ(file.child.max_retries, d.child.max_retries);
  EXPECT_DOUBLE_EQ(file.child.timeouts.repositioning_s, d.child.timeouts.repositioning_s);
  EXPECT_DOUBLE_EQ(file.mother.gains.k_align_radps, d.mother.gains.k_align_radps);
  EXPECT_DOUBLE_EQ(file.mother.timeouts.aligning_s, d.mother.timeouts.aligning_s);
}

TEST(WorldConfig, TableOneGeometryIsRejectedAsInconsistent) {
  // Table 1's h = 23 cm at de = 22 cm: H_GS is out of view.
  const std::string p = Problems(
      "geometry: {benchmark_height_cm: 23}\n"
      "world: {benchmark: {hgs_height_m: 0.31}}\n");
  EXPECT_NE(p.find("docking.criterion_distance_cm: at 22 cm, H_GS (h = 23 cm) is outside the "
                   "camera's view; it is in view from"),
            std::string::npos)
      << p;
}

TEST(WorldConfig, HeightThatDisagreesWithTheWorldIsRejected) {
  const std::string p = Problems("geometry: {benchmark_height_cm: 23}\n");
  EXPECT_NE(p.find("geometry.benchmark_height_cm: 23 disagrees with world.benchmark.hgs_height_m - "
                   "world.child.camera_height_m = 12 cm"),
            std::string::npos)
      << p;
}

TEST(WorldConfig, EveryBadFieldInOneLine) {
  const std::string p = Problems(
      "world:\n"
      "  child: {lenght_m: 0.2, max_speed_mps: .nan}\n"
      "  room: {clutter: [{x_m: 1, y_m: 1, length_m: 0.2, width_m: 0.2, height_m: 0.3, colour: "
      "[300, 0, 0]}]}\n"
      "profiles: {realistic: {link_loss: 1.5}}\n"
      "docking: {criterion_su_px: 200}\n");
  EXPECT_EQ(p.find('\n'), std::string::npos) << p;
  EXPECT_NE(p.find("test.yaml: "), std::string::npos) << p;
  EXPECT_NE(p.find("world.child.lenght_m: unknown key"), std::string::npos) << p;
  EXPECT_NE(p.find("world.child.max_speed_mps: expected a finite number"), std::string::npos) << p;
  EXPECT_NE(p.find("world.room.clutter[0].colour[0]: must be in [0, 255], got 300"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("profiles.realistic.link_loss: must be in [0, 1)"), std::string::npos) << p;
  EXPECT_NE(p.find("docking.criterion_su_px: in a world file seu is measured"), std::string::npos)
      << p;
}

TEST(WorldConfig, ClutterFarOutsideAnyRoomIsRefused) {
  const std::string p = Problems(
      "world:\n"
      "  room: {clutter: [{x_m: 1e308, y_m: -1e308, yaw_deg: 1e300, length_m: 0.2, width_m: 0.2, "
      "height_m: 0.3, colour: [10, 10, 10]}]}\n");
  EXPECT_NE(p.find("world.room.clutter[0].x_m: must be in [-100, 100], got 1e+308"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("world.room.clutter[0].y_m: must be in [-100, 100]"), std::string::npos) << p;
  EXPECT_NE(p.find("world.room.clutter[0].yaw_deg: must be in [-3600, 3600]"), std::string::npos)
      << p;
}

TEST(WorldConfig, ImpossibleGeometryIsRejected) {
  EXPECT_NE(Problems("geometry: {child_width_cm: 20}\n").find("does not fit the entrance"),
            std::string::npos);
  EXPECT_NE(Problems("world: {child: {length_m: 0.4}}\n").find("longer than the platform"),
            std::string::npos);
  EXPECT_NE(Problems("world: {benchmark: {hgs_height_m: 0.05}, child: {camera_height_m: 0.08}}\n"
                     "geometry: {benchmark_height_cm: -3}\n")
                .find("H_GS must be above the camera"),
            std::string::npos);
  EXPECT_NE(Problems("world: {room: {half_size_m: 0.5}}\n").find("world.room.half_size_m"),
            std::string::npos);
}

TEST(WorldConfig, SyntaxErrorsAndWrongShapesNameTheirPlace) {
  EXPECT_NE(Problems("world: {child: [1, 2\n").find("YAML syntax error at line"),
            std::string::npos);
  EXPECT_NE(Problems("- 1\n- 2\n").find("top level: expected a mapping"), std::string::npos);
  EXPECT_NE(Problems("world: {room: {clutter: 3}}\n").find("world.room.clutter: expected a list"),
            std::string::npos);
  EXPECT_NE(Problems("world: {mother: 3}\n").find("world.mother: expected a mapping"),
            std::string::npos);
  EXPECT_NE(Problems("simulation: {physics_substeps: two}\n")
                .find("simulation.physics_substeps: expected an integer"),
            std::string::npos);
}

TEST(WorldConfig, ControlSectionIsReadAndChecked) {
  const WorldConfig c = ParseWorldConfig(
      "control: {child: {k_bearing_per_s: 3.5, timeouts: {linking_s: 12}}, mother: {dead_band: "
      "0.004}}\n",
      "test.yaml", ".");
  EXPECT_DOUBLE_EQ(c.child.gains.k_bearing_per_s, 3.5);
  EXPECT_DOUBLE_EQ(c.child.timeouts.linking_s, 12.0);
  EXPECT_DOUBLE_EQ(c.mother.gains.dead_band, 0.004);
  const std::string p = Problems(
      "control: {child: {k_bearing_per_s: -1, kbearing: 2}, mother: {feature_timeout_s: .nan}}\n");
  EXPECT_NE(p.find("control.child.k_bearing_per_s: must be in"), std::string::npos) << p;
  EXPECT_NE(p.find("control.child.kbearing: unknown key"), std::string::npos) << p;
  EXPECT_NE(p.find("control.mother.feature_timeout_s: expected a finite number"), std::string::npos)
      << p;
}

TEST(WorldConfig, MissingFileIsNamed) {
  try {
    LoadWorldConfig("/nonexistent/world.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/world.yaml: cannot open the file");
  }
}

TEST(WorldConfig, SystemLoaderAcceptsAWorldFile) {
  // `mdock features --config config/world.yaml` reads its camera and detector sections.
  const config::SystemConfig c = config::LoadSystemConfig(MDOCK_SOURCE_DIR "/config/world.yaml");
  EXPECT_DOUBLE_EQ(c.geometry.benchmark_height_cm, 12.0);
}

}  // namespace
}  // namespace mdock::sim
