// The calibration file: what is written loads back to the same values, whatever its source
// says (quotes, backslashes, a colon); a recorded angle outside a turn is refused by name.
#include "mdock/config/calibration_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mdock/config/yaml_archive.hpp"

namespace mdock::config {
namespace {

CalibrationFile Sample(const std::string& source) {
  CalibrationFile f;
  f.source = source;
  f.calibration.matching_distance_m = 0.5;
  f.calibration.criterion_distance_m = 0.22;
  f.calibration.seu_px = 334.0;
  for (int i = 0; i < 5; ++i) {
    f.calibration.flist.push_back({0.02 * i - 0.04, 80.0 + 2.0 * i});
    f.angles_deg.push_back(i == 2 ? std::nan("") : -60.0 + 30.0 * i);
  }
  return f;
}

TEST(CalibrationFile, WhatIsWrittenLoadsBackWhateverTheSourceSays) {
  for (const std::string source :
       {std::string("mdock calibrate --config config/world.yaml"),
        std::string("a \"quoted\" run: on 'a' bench \\ with a backslash"), std::string("#"),
        std::string("- [x]: {y}"), std::string("")}) {
    const CalibrationFile f = Sample(source);
    const std::string text = FormatCalibrationFile(f, "a test");
    const CalibrationFile back = ParseCalibrationFile(text, "test.yaml");
    EXPECT_EQ(back.source, source) << text;
    ASSERT_EQ(back.calibration.flist.size(), f.calibration.flist.size());
    for (std::size_t i = 0; i < f.calibration.flist.size(); ++i) {
      EXPECT_DOUBLE_EQ(back.calibration.flist[i].kh, f.calibration.flist[i].kh);
      EXPECT_DOUBLE_EQ(back.calibration.flist[i].su_px, f.calibration.flist[i].su_px);
      EXPECT_EQ(std::isnan(back.angles_deg[i]), std::isnan(f.angles_deg[i])) << i;
    }
    EXPECT_DOUBLE_EQ(back.calibration.seu_px, 334.0);
  }
}

TEST(CalibrationFile, AnAngleOutsideATurnIsRefusedByName) {
  std::string text = FormatCalibrationFile(Sample("x"), "a test");
  const std::size_t at = text.find("angle_deg: -60");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, std::string("angle_deg: -60").size(), "angle_deg: 1e300");
  try {
    ParseCalibrationFile(text, "test.yaml");
    FAIL() << "accepted angle_deg 1e300";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("angle_deg: must be in [-360, 360]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mdock::config
