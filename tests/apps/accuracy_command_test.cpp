// mdock accuracy: a small real-world run prints its tables and writes them with one CSV
// line per frame; the same seed gives the same numbers; bad input is one line and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSmall =
    "accuracy --real-world --positives 12 --negatives 6 --decoys 5 --seed 11";

TEST(AccuracyCommand, RealWorldRunPrintsAndWritesItsTables) {
  const fs::path dir = fs::temp_directory_path() / ("mdock_accuracy_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CliResult r = RunMdock(kSmall + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"real-world corpus, seed 11: 12 positives", "positives found",
                        "false positives: negatives 0/6, decoys 0/5",
                        "reference and fast detectors identical on 23/23 frames",
                        "by imaged border tilt (deg)", "by width su (px)", "by colour pair"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
  EXPECT_EQ(ReadAll((dir / "accuracy.txt").string()), r.out);
  EXPECT_EQ(CountLines(ReadAll((dir / "frames.csv").string())), 1 + 23);
  // Seeded: the same numbers again.
  const CliResult again = RunMdock(kSmall);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  fs::remove_all(dir);
}

TEST(AccuracyCommand, MissingPhotoDirectoryIsOneLineNamingIt) {
  const fs::path list = fs::temp_directory_path() / ("mdock_bg_" + std::to_string(::getpid()));
  std::ofstream(list) << "path,package,scene\n/nonexistent-mdock-photos/a.jpg,pkg-x,a\n";
  const CliResult r = RunMdock(kSmall + " --backgrounds " + list.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-mdock-photos: missing directory"), std::string::npos) << r.err;
  fs::remove(list);
}

TEST(AccuracyCommand, BadPaintFieldIsOneLineNamingIt) {
  const fs::path paints =
      fs::temp_directory_path() / ("mdock_paints_" + std::to_string(::getpid()));
  std::ofstream(paints) << "id,family,kind,r,g,b,name,source\nx,blue,paint,1,2,3,X,y\n";
  const CliResult r = RunMdock(kSmall + " --paints " + paints.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(":2: field 'family'"), std::string::npos) << r.err;
  fs::remove(paints);
}

}  // namespace
}  // namespace mdock::testing
