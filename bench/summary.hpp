// The end-of-run summary of mdock_bench: ratios between benchmarks of the same run and
// PASS/MISS per speed target.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

namespace mdock::bench {

// Forwards every report to the reporter the command line asked for (console, JSON or
// CSV) and keeps each benchmark's microseconds per frame for the summary.
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  explicit CollectingReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner);
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& reports) override;
  void Finalize() override;

  // Median over repetitions of `counter` ("us/frame", "x_floor") of the benchmark
  // registered as `name` (e.g. "BM_ExtractFast/avx512/cold"); < 0 when it did not run.
  double Value(const std::string& name, const std::string& counter) const;
  double MicrosPerFrame(const std::string& name) const { return Value(name, "us/frame"); }
  double TimesFloor(const std::string& name) const { return Value(name, "x_floor"); }
  bool AnyResult() const { return !iterations_.empty() || !medians_.empty(); }

 private:
  using Key = std::pair<std::string, std::string>;  // benchmark, counter
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<Key, std::vector<double>> iterations_;
  std::map<Key, double> medians_;
};

// Builds the reporter from the --benchmark_format / --benchmark_color /
// --benchmark_counters_tabular flags (read before benchmark::Initialize strips them).
std::unique_ptr<benchmark::BenchmarkReporter> MakeDisplayReporter(int argc, char** argv,
                                                                  bool* console);

struct SummaryContext {
  std::vector<std::string> simd_levels;  // levels benchmarked, scalar .. best
  std::string best_level;
  std::string floor_isa;
  std::string llc;
  int frames = 0, positives = 0;
  double frame_bytes = 0;
  std::string load_note;  // a warning when other processes compete for the CPUs
};

// Prints the ratio table and the targets; returns the number of targets missed.
int PrintSummary(std::ostream& out, const CollectingReporter& results, const SummaryContext& ctx);

}  // namespace mdock::bench
