// mdock calibrate colours: the colour model fitted to images of a benchmark, written as a
// detector section that the other commands read; and its refusals, one line each.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / (name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CalibrateColoursCommand, FitsTheBenchmarkInImagesAndOtherCommandsReadTheModel) {
  const fs::path dir = TempDir("mdock_colours_");
  ASSERT_EQ(RunMdock("synth --out " + (dir / "frames").string() +
                     " --positives 6 --negatives 0 --decoys 0 --seed 5")
                .exit_code,
            0);
  const std::string model = (dir / "model.yaml").string();
  const CliResult r =
      RunMdock("calibrate colours " + (dir / "frames").string() + " --out " + model);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ReadAll(model);
  EXPECT_EQ(text, r.out);
  for (const char* s :
       {"6 of 6 frames in which the benchmark was found", "detector:\n", "  colours: paints\n",
        "  red_over_green: ", "  green_over_blue: ", "  green_min_intensity: "}) {
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
  }
  // The model is a configuration the detector takes: it finds the benchmark with it.
  const CliResult f =
      RunMdock("features --json --config " + model + " " + (dir / "frames").string());
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(CountLines(f.out), 6);
  EXPECT_EQ(f.out.find("\"found\":false"), std::string::npos) << f.out;
  fs::remove_all(dir);
}

TEST(CalibrateColoursCommand, NoBenchmarkAnywhereIsOneLineAndExit1) {
  const fs::path dir = TempDir("mdock_colours_none_");
  ASSERT_EQ(
      RunMdock("synth --out " + dir.string() + " --positives 0 --negatives 2 --decoys 0").exit_code,
      0);
  const CliResult r = RunMdock("calibrate colours " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the benchmark was found in none of the 2 frames"), std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

TEST(CalibrateColoursCommand, NeitherImagesNorRealWorldIsRefused) {
  const CliResult r = RunMdock("calibrate colours");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("give IMAGES or --real-world"), std::string::npos) << r.err;
  const CliResult missing = RunMdock("calibrate colours /nonexistent-mdock-image.png");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent-mdock-image.png"), std::string::npos) << missing.err;
}

// The built-in model is what --real-world fits (seed 7, 600 frames): the numbers in
// include/mdock/vision/colour_rule.hpp, but for green over red, which the built-in model
// raises to 1.25 (the synthetic corpus's green-cast greys).
TEST(CalibrateColoursCommand, RealWorldFitGivesTheBuiltInModel) {
  const CliResult r = RunMdock("calibrate colours --real-world");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s :
       {"  red_over_green: 1.7812", "  red_over_blue: 2.0625", "  green_over_red: 1.1562",
        "  green_over_blue: 1.2188", "  red_min_intensity: 28\n", "  green_min_intensity: 12\n"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
}

}  // namespace
}  // namespace mdock::testing
