#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

TEST(PrecisionCommand, JsonWithTable1HasExactlyTheKeysAndThePapersValues) {
  const CliResult r = RunMdock("precision --json --config " MDOCK_SOURCE_DIR "/config/paper.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const char* keys[] = {"calibration", "seu_px",     "criterion_distance_cm",
                        "Duf",         "Eu",         "Dvi",
                        "Ek",          "dxe_cm",     "dalpha_deg",
                        "eq8_lhs_cm",  "eq8_rhs_cm", "feasible"};
  EXPECT_EQ(j.size(), std::size(keys));
  for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["calibration"].is_null()) << "Table 1's seu, no calibration file";
  EXPECT_EQ(j["seu_px"], 203);
  EXPECT_NEAR(j["Eu"].get<double>(), 0.8165, 5e-5);
  EXPECT_NEAR(j["Ek"].get<double>(), 0.001383, 5e-7);
  EXPECT_NEAR(j["dxe_cm"].get<double>(), 0.817, 5e-4);
  EXPECT_NEAR(j["dalpha_deg"].get<double>(), 1.637, 2e-3);
  EXPECT_TRUE(j["feasible"].get<bool>());
}

TEST(PrecisionCommand, DefaultIsTable1) {
  const CliResult a = RunMdock("precision --json");
  const CliResult b = RunMdock("precision --json --config " MDOCK_SOURCE_DIR "/config/paper.yaml");
  ASSERT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.out, b.out);
}

TEST(PrecisionCommand, TextOutputSaysFeasible) {
  const CliResult r = RunMdock("precision");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("docking feasible"), std::string::npos);
}

TEST(PrecisionCommand, BadConfigIsOneLineNamingTheFields) {
  const auto path = std::filesystem::temp_directory_path() / "mdock_bad_precision.yaml";
  std::ofstream(path) << "camera:\n  tilt_deg: -3\ngeometry:\n  child_width_cm: wide\n";
  const CliResult r = RunMdock("precision --config " + path.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("camera.tilt_deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("geometry.child_width_cm"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(PrecisionCommand, MissingConfigFile) {
  const CliResult r = RunMdock("precision --config /nonexistent.yaml");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent.yaml: cannot open the file"), std::string::npos);
}

TEST(PrecisionCommand, HelpWorks) {
  const CliResult r = RunMdock("precision --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--config"), std::string::npos);
}

TEST(PrecisionCommand, CalibrationFileSuppliesSeuAndDe) {
  // The default world: seu measured by `mdock calibrate` (334 px at de = 22 cm) makes Ek
  // smaller than Table 1's 203 px; h = 12 cm makes the dalpha bound larger.
  const CliResult r =
      RunMdock("precision --json --config " MDOCK_SOURCE_DIR
               "/config/world.yaml --calibration " MDOCK_SOURCE_DIR "/config/calibration.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["Ek"].get<double>(), 0.000655, 5e-6);
  EXPECT_NEAR(j["dxe_cm"].get<double>(), 0.817, 5e-4);
  EXPECT_GT(j["dalpha_deg"].get<double>(), 2.5);
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["calibration"], MDOCK_SOURCE_DIR "/config/calibration.yaml");
  EXPECT_EQ(j["seu_px"], 334);
  // Without --calibration a world file's own calibration_file is the one used, and named.
  const CliResult world = RunMdock("precision --config " MDOCK_SOURCE_DIR "/config/world.yaml");
  ASSERT_EQ(world.exit_code, 0) << world.err;
  EXPECT_NE(
      world.out.find("seu 334 px at de 22.0 cm, from " MDOCK_SOURCE_DIR "/config/calibration.yaml"),
      std::string::npos)
      << world.out;
  EXPECT_NE(world.out.find("|dalpha|     < 2.556 deg"), std::string::npos) << world.out;
  const CliResult table1 = RunMdock("precision");
  EXPECT_NE(table1.out.find("seu 203 px at de 22.0 cm, Table 1's"), std::string::npos);
  const CliResult bad = RunMdock("precision --calibration /nonexistent.yaml");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(CountLines(bad.err), 1);
  EXPECT_NE(bad.err.find("/nonexistent.yaml: cannot open the file"), std::string::npos) << bad.err;
}

TEST(PrecisionCommand, AWorldFileIsValidatedWholeAsSimulateDoes) {
  // A misspelt key in a world-only section, which the system sections alone would skip.
  const std::string world = ReadAll(MDOCK_SOURCE_DIR "/config/world.yaml");
  const std::size_t room = world.find("  room:");
  ASSERT_NE(room, std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "mdock_precision_misspelt";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "world.yaml").string();
  {
    std::ofstream out(path);
    out << world.substr(0, room) << "  rooom:" << world.substr(room + 7);
  }
  std::filesystem::copy_file(MDOCK_SOURCE_DIR "/config/calibration.yaml", dir / "calibration.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  for (const char* command : {"precision --config ", "features --config "}) {
    const CliResult r = RunMdock(command + path + (command[0] == 'f' ? " x.png" : ""));
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find("world.rooom: unknown key"), std::string::npos) << command << r.err;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mdock::testing
