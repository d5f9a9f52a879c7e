// mdock itself: its version, every option's default in --help, a mistyped command named
// with the nearest one, and seeds that are not a 64-bit count refused rather than wrapped.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

TEST(Mdock, PrintsItsVersion) {
  const CliResult r = RunMdock("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "mdock 0.1.0\n");
}

TEST(Mdock, HelpShowsEachOptionsDefault) {
  const CliResult synth = RunMdock("synth --help");
  EXPECT_EQ(synth.exit_code, 0) << synth.err;
  EXPECT_NE(synth.out.find("--seed UINT:in [0, 2^64 - 1]=2024"), std::string::npos) << synth.out;
  EXPECT_NE(synth.out.find("--positives INT:INT in [0 - 100000]=8"), std::string::npos);
  const CliResult simulate = RunMdock("simulate --help");
  EXPECT_NE(simulate.out.find("--profile TEXT=realistic"), std::string::npos) << simulate.out;
  EXPECT_NE(simulate.out.find("--mode TEXT:{coordinated,independent}=coordinated"),
            std::string::npos);
}

TEST(Mdock, NamesAnUnknownCommandAndTheNearestOne) {
  const CliResult typo = RunMdock("simulat");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("unknown command 'simulat' (did you mean 'simulate'?)"),
            std::string::npos)
      << typo.err;
  EXPECT_EQ(CountLines(typo.err), 1);
  const CliResult prefix = RunMdock("exp");
  EXPECT_NE(prefix.err.find("did you mean 'experiment'?"), std::string::npos) << prefix.err;
  const CliResult nothing_near = RunMdock("dock");
  EXPECT_EQ(nothing_near.exit_code, 2);
  EXPECT_NE(nothing_near.err.find("unknown command 'dock'"), std::string::npos);
  EXPECT_EQ(nothing_near.err.find("did you mean"), std::string::npos) << nothing_near.err;
}

TEST(Mdock, SeedsOutsideASixtyFourBitCountAreRefused) {
  for (const char* command : {"simulate", "team", "synth", "experiment precision"}) {
    for (const char* seed : {"-1", "18446744073709551616", "99999999999999999999999", "1.5", "x"}) {
      const CliResult r = RunMdock(std::string(command) + " --seed " + seed);
      EXPECT_EQ(r.exit_code, 2) << command << " --seed " << seed;
      EXPECT_NE(r.err.find(std::string("--seed: must be an integer in [0, 18446744073709551615], "
                                       "got '") +
                           seed + "'"),
                std::string::npos)
          << command << " --seed " << seed << ": " << r.err;
    }
  }
  // The largest is a seed like any other.
  const CliResult largest =
      RunMdock("simulate --seed 18446744073709551615 --max-time 0.2 --json --profile ideal");
  EXPECT_NE(largest.exit_code, 2) << largest.err;
  EXPECT_NE(largest.out.find("\"seed\":18446744073709551615"), std::string::npos) << largest.out;
}

}  // namespace
}  // namespace mdock::testing
