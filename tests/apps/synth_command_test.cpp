// mdock synth: a corpus written into a folder that held a larger one leaves no frame of
// the old one behind (which `features DIR` would read), and touches nothing else there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

TEST(SynthCommand, ASmallerCorpusReplacesALargerOnesFramesOnly) {
  const fs::path dir = fs::temp_directory_path() / ("mdock_synth_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CliResult first =
      RunMdock("synth --out " + dir.string() + " --positives 4 --negatives 0 --decoys 0");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(dir / "frame_0003.png"));
  { std::ofstream(dir / "notes.txt") << "mine\n"; }
  { std::ofstream(dir / "frame_best.png") << "not one of synth's\n"; }
  const CliResult second =
      RunMdock("synth --out " + dir.string() + " --positives 1 --negatives 0 --decoys 0");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.out.find("removed 4 frames of an earlier corpus"), std::string::npos)
      << second.out;
  EXPECT_TRUE(fs::exists(dir / "frame_0000.png"));
  for (const char* gone : {"frame_0001.png", "frame_0002.png", "frame_0003.png"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "frame_best.png"));
  // The new corpus reads as usual.
  const CliResult f = RunMdock("features --json " + (dir / "frame_0000.png").string());
  EXPECT_EQ(f.exit_code, 0) << f.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mdock::testing
