#include "mdock/config/system_config.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::config {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseSystemConfig(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SystemConfig, PaperYamlIsTable1) {
  const SystemConfig c = LoadSystemConfig(std::string(MDOCK_SOURCE_DIR) + "/config/paper.yaml");
  EXPECT_EQ(c.camera.width_px, 640);
  EXPECT_DOUBLE_EQ(c.camera.tilt_deg, 15);
  EXPECT_DOUBLE_EQ(c.camera.fov_diagonal_deg, 61);
  EXPECT_DOUBLE_EQ(c.geometry.benchmark_height_cm, 23);
  EXPECT_DOUBLE_EQ(c.geometry.entrance_width_cm, 19);
  EXPECT_DOUBLE_EQ(c.geometry.child_width_cm, 17);
  EXPECT_EQ(c.docking.criterion_su_px, 203);
  EXPECT_EQ(c.detector.min_group_size, 32);
  EXPECT_EQ(c.detector.colours, "paper");  // section 3.1's colour rule
  EXPECT_EQ(c.detector.colour_rule(), vision::ColourRule::FromRatio(1.5, 40));
  EXPECT_TRUE(c.Validate().empty());
}

TEST(SystemConfig, AnUnknownColourModelIsNamedWithTheChoices) {
  const std::string e = ErrorOf("detector:\n  colours: rainbow\n");
  EXPECT_NE(e.find("detector.colours: must be one of paints, paper, got 'rainbow'"),
            std::string::npos)
      << e;
}

TEST(SystemConfig, EmptyFileGivesTheDefaults) {
  const SystemConfig c = ParseSystemConfig("", "empty.yaml");
  EXPECT_EQ(c.docking.criterion_su_px, SystemConfig{}.docking.criterion_su_px);
}

TEST(SystemConfig, AllBadFieldsAreReportedInOneLine) {
  const std::string e = ErrorOf(
      "camera:\n  tilt_deg: 95\n  width_px: abc\ndocking:\n  tolerance_k: .nan\n"
      "detector:\n  min_group_size: -4\n");
  EXPECT_NE(e.find("test.yaml: "), std::string::npos);
  EXPECT_NE(e.find("camera.width_px: expected an integer, got 'abc'"), std::string::npos) << e;
  EXPECT_NE(e.find("docking.tolerance_k: expected a finite number"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(SystemConfig, RangeProblemsNameTheField) {
  const std::string e = ErrorOf("camera:\n  tilt_deg: 95\ndetector:\n  min_group_size: -4\n");
  EXPECT_NE(e.find("camera.tilt_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("detector.min_group_size"), std::string::npos) << e;
}

TEST(SystemConfig, UnknownKeysAreTypos) {
  const std::string e = ErrorOf("camera:\n  tilt_degs: 15\nwrold: {}\n");
  EXPECT_NE(e.find("camera.tilt_degs: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("wrold: unknown key"), std::string::npos) << e;
}

TEST(SystemConfig, MalformedYamlNamesTheLine) {
  const std::string e = ErrorOf("camera:\n  tilt_deg: [15\n");
  EXPECT_NE(e.find("YAML syntax error at line"), std::string::npos) << e;
}

TEST(SystemConfig, WrongShapes) {
  EXPECT_NE(ErrorOf("- 1\n- 2\n").find("expected a mapping"), std::string::npos);
  EXPECT_NE(ErrorOf("camera: 5\n").find("camera: expected a mapping"), std::string::npos);
  EXPECT_NE(ErrorOf("camera:\n  tilt_deg: [1, 2]\n").find("camera.tilt_deg: expected a scalar"),
            std::string::npos);
}

TEST(SystemConfig, MissingFileIsNamed) {
  try {
    LoadSystemConfig("/nonexistent/mdock.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/mdock.yaml: cannot open the file");
  }
}

TEST(SystemConfig, PrecisionInputsCarryTheUnits) {
  const SystemConfig c;
  const auto in = c.precision_inputs();
  EXPECT_NEAR(in.tilt_rad, 15 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(in.criterion_distance_cm, 22);
  EXPECT_NEAR(c.intrinsics().kx_px, 679.06, 0.01);
}

}  // namespace
}  // namespace mdock::config
