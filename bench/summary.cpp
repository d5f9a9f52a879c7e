#include "summary.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>

#include <unistd.h>

namespace mdock::bench {

CollectingReporter::CollectingReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner)
    : inner_(std::move(inner)) {}

bool CollectingReporter::ReportContext(const Context& context) {
  return inner_->ReportContext(context);
}

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void CollectingReporter::ReportRuns(const std::vector<Run>& reports) {
  for (const Run& run : reports) {
    if (run.error_occurred) continue;
    const std::string& name = run.run_name.function_name;
    for (const auto& [counter, value] : run.counters) {
      const Key key{name, counter};
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") medians_[key] = value.value;
      } else {
        iterations_[key].push_back(value.value);
      }
    }
  }
  inner_->ReportRuns(reports);
}

void CollectingReporter::Finalize() { inner_->Finalize(); }

double CollectingReporter::Value(const std::string& name, const std::string& counter) const {
  const Key key{name, counter};
  const auto m = medians_.find(key);
  if (m != medians_.end()) return m->second;
  const auto it = iterations_.find(key);
  if (it == iterations_.end() || it->second.empty()) return -1.0;
  return Median(it->second);
}

std::unique_ptr<benchmark::BenchmarkReporter> MakeDisplayReporter(int argc, char** argv,
                                                                  bool* console) {
  std::string format = "console", color = "auto";
  bool tabular = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag, std::string& out) {
      const std::string prefix = std::string("--") + flag + "=";
      if (a.rfind(prefix, 0) == 0) out = a.substr(prefix.size());
    };
    value("benchmark_format", format);
    value("benchmark_color", color);
    std::string t;
    value("benchmark_counters_tabular", t);
    if (!t.empty()) tabular = t == "true" || t == "1" || t == "yes";
    if (a == "--benchmark_counters_tabular") tabular = true;
  }
  *console = format == "console";
  if (format == "json") return std::make_unique<benchmark::JSONReporter>();
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
  if (format == "csv") return std::make_unique<benchmark::CSVReporter>();
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
  int opts = benchmark::ConsoleReporter::OO_None;
  const bool use_color = color == "true" || color == "yes" || color == "1" || color == "force" ||
                         ((color == "auto") && isatty(STDOUT_FILENO) && std::getenv("TERM") &&
                          std::strcmp(std::getenv("TERM"), "dumb") != 0);
  if (use_color) opts |= benchmark::ConsoleReporter::OO_Color;
  if (tabular) opts |= benchmark::ConsoleReporter::OO_Tabular;
  return std::make_unique<benchmark::ConsoleReporter>(
      static_cast<benchmark::ConsoleReporter::OutputOptions>(opts));
}

namespace {

std::string Fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string Us(double us) { return us < 0 ? "n/a" : Fmt("%.1f", us); }

std::string GBps(double bytes, double us) {
  return us > 0 ? Fmt("%.1f GB/s", bytes / us / 1e3) : "n/a GB/s";
}

double Ratio(double a, double b) { return (a < 0 || b <= 0) ? -1.0 : a / b; }

std::string X(double r) { return r < 0 ? "n/a" : Fmt(r < 10 ? "%.2fx" : "%.0fx", r); }

std::string Pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

int PrintSummary(std::ostream& out, const CollectingReporter& results, const SummaryContext& ctx) {
  const double floor_warm = results.MicrosPerFrame("BM_MemoryFloor");
  const double floor_cold = results.MicrosPerFrame("BM_MemoryFloor/cold");
  auto name = [](const std::string& level, bool cold) {
    return "BM_ExtractFast/" + level + (cold ? "/cold" : "");
  };
  auto fast = [&](const std::string& level, bool cold) {
    return results.MicrosPerFrame(name(level, cold));
  };
  auto fast_x = [&](const std::string& level, bool cold) {
    return results.TimesFloor(name(level, cold));
  };
  const double best_warm = fast(ctx.best_level, false);

  out << "\n==== mdock_bench summary ====\n";
  out << ctx.frames << " frames of 640x480 BGR (" << ctx.positives << " with the benchmark, "
      << ctx.frames - ctx.positives << " without); times per frame, the median iteration "
      << "(median over repetitions when repeated).\n";
  out << "warm: the frame set (" << Fmt("%.1f", ctx.frames * ctx.frame_bytes / (1 << 20))
      << " MiB) cycles through the caches; cold: every frame flushed from all cache levels "
      << "(clflush) before each iteration. LLC: " << ctx.llc << ".\n";
  out << "memory floor (one " << ctx.floor_isa << " read of every byte): warm " << Us(floor_warm)
      << " us (" << GBps(ctx.frame_bytes, floor_warm) << "), cold " << Us(floor_cold) << " us ("
      << GBps(ctx.frame_bytes, floor_cold) << ")\n";
  out << "x floor: time over a floor pass timed within the same iterations, in the same "
      << "cache state (robust to load drifting during the run).\n";
  if (!ctx.load_note.empty()) out << ctx.load_note << "\n";
  out << "\n";

  out << Pad("fast detector", 18) << Pad("warm us", 10) << Pad("cold us", 10)
      << Pad("x floor warm", 14) << Pad("x floor cold", 14) << "\n";
  for (const std::string& level : ctx.simd_levels) {
    out << Pad(level, 18) << Pad(Us(fast(level, false)), 10) << Pad(Us(fast(level, true)), 10)
        << Pad(X(fast_x(level, false)), 14) << Pad(X(fast_x(level, true)), 14) << "\n";
  }
  const double tracked_warm = results.MicrosPerFrame("BM_ExtractTracked");
  const double tracked_cold = results.MicrosPerFrame("BM_ExtractTracked/cold");
  out << Pad("tracked (" + ctx.best_level + ")", 18) << Pad(Us(tracked_warm), 10)
      << Pad(Us(tracked_cold), 10) << Pad(X(results.TimesFloor("BM_ExtractTracked")), 14)
      << Pad(X(results.TimesFloor("BM_ExtractTracked/cold")), 14) << "\n\n";

  const double reference = results.MicrosPerFrame("BM_ExtractReference");
  const double opencv = results.MicrosPerFrame("BM_OpenCvHsvBaseline");
  const double apriltag = results.MicrosPerFrame("BM_AprilTag36h11");
  out << "vs fast/" << ctx.best_level << " (warm " << Us(best_warm) << " us):\n";
  out << "  reference/fast        " << Pad(X(Ratio(reference, best_warm)), 10) << "(reference "
      << Us(reference) << " us)\n";
  out << "  OpenCV_baseline/fast  " << Pad(X(Ratio(opencv, best_warm)), 10) << "(OpenCV "
      << Us(opencv) << " us: cvtColor HSV, inRange x3, 3x3 opening x2, findContours x2; 1 "
      << "thread)\n";
  out << "  AprilTag36h11/fast    " << Pad(X(Ratio(apriltag, best_warm)), 10) << "(AprilTag "
      << Us(apriltag) << " us: 640x480 grey, quad_decimate 2, 1 thread)\n";
  out << "  tracked/fast          " << X(Ratio(tracked_warm, best_warm)) << "\n\n";

  int missed = 0;
  out << "targets:\n";
  auto target = [&](const std::string& what, double value, double bound, bool at_most,
                    const std::string& why_na) {
    std::string verdict;
    if (value < 0) {
      verdict = "n/a (" + why_na + ")";
    } else if (at_most ? value <= bound : value >= bound) {
      verdict = "PASS";
    } else {
      verdict = "MISS";
      ++missed;
    }
    out << "  " << Pad(what, 40) << Pad(X(value), 10)
        << Pad(std::string(at_most ? "<= " : ">= ") + X(bound), 10) << verdict << "\n";
  };
  auto has = [&](const char* level) {
    return std::find(ctx.simd_levels.begin(), ctx.simd_levels.end(), level) !=
           ctx.simd_levels.end();
  };
  target("fast/avx512 cold, x floor cold", fast_x("avx512", true), 2.0, true,
         has("avx512") ? "not run" : "CPU or build lacks AVX-512");
  target("fast/sse2 cold, x floor cold", fast_x("sse2", true), 7.0, true,
         has("sse2") ? "not run" : "not x86");
  target("OpenCV_baseline / fast/" + ctx.best_level, Ratio(opencv, best_warm), 30.0, false,
         "not run");
  target("AprilTag36h11 / fast/" + ctx.best_level, Ratio(apriltag, best_warm), 100.0, false,
         "not run");
  // Simulated time over the loop's CPU time of whole dockings (render + detect + control).
  target("whole docking (realistic), x real time",
         results.Value("BM_WholeDocking/realistic", "x_realtime"), 50.0, false, "not run");
  // A whole 3-child mission: three cameras and three detectors per step.
  target("3-child mission (realistic), x real time",
         results.Value("BM_WholeTeamMission", "x_realtime"), 30.0, false, "not run");
  // The features' one-way latency between two processes on loopback (half a round trip),
  // against a raw UDP datagram's in the same run.
  const double dds_p99 = results.Value("BM_FeaturesEchoLatency", "one_way_us_p99");
  const double udp_p99 = results.Value("BM_UdpEchoLatency", "one_way_us_p99");
  if (dds_p99 >= 0) {
    const bool pass = dds_p99 <= 1000.0;
    if (!pass) ++missed;
    out << "  " << Pad("features one-way p99 (DDS, 2 processes)", 40)
        << Pad(Us(dds_p99) + " us", 10) << Pad("<= 1000 us", 10) << (pass ? "PASS" : "MISS");
    if (udp_p99 > 0)
      out << "  (" << X(Ratio(dds_p99, udp_p99)) << " raw UDP's " << Us(udp_p99) << " us)";
    out << "\n";
  } else {
    out << "  " << Pad("features one-way p99 (DDS, 2 processes)", 40) << Pad("n/a", 10)
        << Pad("<= 1000 us", 10) << "n/a (not run)\n";
  }
  return missed;
}

}  // namespace mdock::bench
