// mdock_bench: the benchmark detector against the memory floor, OpenCV and AprilTag, all
// on the same 640x480 frames, with a summary of ratios and targets at the end.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <opencv2/core.hpp>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include "bench_frames.hpp"
#include "mdock/vision/detector.hpp"
#include "opencv_baseline.hpp"
#include "summary.hpp"

namespace mdock::bench {
namespace {

using vision::Detection;
using vision::Detector;
using vision::DetectorImpl;
using vision::DetectorParams;
using vision::SimdLevel;

double Median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void FlushBenchmarkFrames() {
  for (const BenchFrame& f : BenchmarkFrames()) FlushFromCaches(f.bgr.data, f.bytes());
}

// One read of every byte of every benchmark frame.
void FloorPass() {
  for (const BenchFrame& f : BenchmarkFrames()) {
    std::uint64_t acc = OrReduceBytes(f.bgr.data, f.bytes());
    benchmark::DoNotOptimize(acc);
  }
  benchmark::ClobberMemory();
}

double SecondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `body` (one pass over a frame set of `frames` frames, `bytes` bytes) per iteration
// and times it alone. Cold: the benchmark frames are flushed from the caches before it,
// with the library's timer paused. Paired: each iteration also times, untimed by the
// library and in the same cache state, one floor pass over the benchmark frames, so that
// the ratio to the floor (x_floor) is measured under the same machine load, not minutes
// apart. Reports, per frame, the median over iterations (robust to the odd preemption on a
// shared machine) as us/frame, frames/s and bytes/s from it, and x_floor; the library's
// own Time column is the mean per pass. (Manual time would add "/manual_time" to every
// name, which --benchmark_filter users trip over.)
void TimedLoop(benchmark::State& state, std::size_t frames, std::size_t bytes, bool cold,
               bool paired, const std::function<void()>& body) {
  std::vector<double> seconds, floor_seconds;
  seconds.reserve(1 << 16);
  floor_seconds.reserve(1 << 16);
  for (auto _ : state) {
    if (cold || paired) {
      state.PauseTiming();
      if (paired) {
        if (cold) FlushBenchmarkFrames();
        floor_seconds.push_back(SecondsOf(FloorPass));
      }
      if (cold) FlushBenchmarkFrames();
      state.ResumeTiming();
    }
    seconds.push_back(SecondsOf(body));
  }
  if (seconds.empty()) return;
  const double median = Median(seconds);
  if (median <= 0) return;
  const double per_frame = median / static_cast<double>(frames);
  state.counters["us/frame"] = benchmark::Counter(per_frame * 1e6);
  state.counters["frames/s"] = benchmark::Counter(1.0 / per_frame);
  state.counters["bytes/s"] = benchmark::Counter(static_cast<double>(bytes) / median);
  double x_floor = 1.0;
  if (paired) {
    x_floor = per_frame / (Median(floor_seconds) / static_cast<double>(BenchmarkFrames().size()));
  }
  state.counters["x_floor"] = benchmark::Counter(x_floor);
}

// ---- sanity checks, once each, before the benchmarks that depend on them ----

bool Same(const Detection& a, const Detection& b) {
  return a.status == b.status && a.uh_px == b.uh_px && a.vh_px == b.vh_px && a.kh == b.kh &&
         a.su_px == b.su_px && a.ng == b.ng && a.num_candidates == b.num_candidates;
}

// The detectors find the benchmark, and the fast one agrees with the reference at every
// SIMD level (else the comparison would not be of like with like).
bool DetectorSanity() {
  static const bool ok = [] {
    const auto& frames = BenchmarkFrames();
    const DetectorParams params;
    Detector reference(params, DetectorImpl::kReference);
    std::vector<Detection> ref;
    int positives = 0, found = 0, false_found = 0;
    double max_err = 0;
    for (const BenchFrame& f : frames) {
      ref.push_back(reference.Detect(f.view));
      const Detection& d = ref.back();
      if (f.truth.present) {
        ++positives;
        if (d.found()) {
          ++found;
          max_err = std::max(max_err, std::hypot(d.uh_px - f.truth.uh_px, d.vh_px - f.truth.vh_px));
        }
      } else if (d.found()) {
        ++false_found;
      }
    }
    std::fprintf(stderr,
                 "[sanity] reference detector: found %d/%d benchmarks (max error %.2f px), "
                 "%d false detections on %d frames without it\n",
                 found, positives, max_err, false_found,
                 static_cast<int>(frames.size()) - positives);
    bool agree = true;
    for (const SimdLevel level : vision::AvailableSimdLevels()) {
      Detector fast(params, DetectorImpl::kFast, level);
      for (std::size_t i = 0; i < frames.size(); ++i) {
        const Detection d = fast.Detect(frames[i].view);
        if (!Same(d, ref[i])) {
          agree = false;
          std::fprintf(stderr,
                       "[sanity] MISMATCH fast/%s vs reference on frame %zu: %s (%.2f, %.2f) vs "
                       "%s (%.2f, %.2f)\n",
                       vision::ToString(level), i, vision::ToString(d.status), d.uh_px, d.vh_px,
                       vision::ToString(ref[i].status), ref[i].uh_px, ref[i].vh_px);
        }
      }
    }
    if (agree)
      std::fprintf(stderr, "[sanity] fast detector agrees with reference at every SIMD level\n");
    if (found == 0) std::fprintf(stderr, "[sanity] FAILED: the detector found no benchmark\n");
    return agree && found > 0;
  }();
  return ok;
}

bool OpenCvSanity() {
  static const bool ok = [] {
    OpenCvHsvBaseline baseline;
    bool all = true;
    double max_err = 0;
    int positives = 0;
    for (const BenchFrame& f : BenchmarkFrames()) {
      if (!f.truth.present) continue;
      ++positives;
      const HsvCrossing c = baseline.Find(f.bgr);
      const double err =
          c.found ? std::hypot(c.point.x - f.truth.uh_px, c.point.y - f.truth.vh_px) : -1;
      if (!c.found || err > 3.0) {
        all = false;
        std::fprintf(stderr,
                     "[sanity] FAILED: OpenCV baseline on the %.0f px benchmark: %s, point (%.1f, "
                     "%.1f), truth (%.1f, %.1f), %d red / %d green blobs\n",
                     f.spec.checker_width_px, c.found ? "off" : "not found", c.point.x, c.point.y,
                     f.truth.uh_px, f.truth.vh_px, c.red_blobs, c.green_blobs);
      } else {
        max_err = std::max(max_err, err);
      }
    }
    if (all) {
      std::fprintf(stderr, "[sanity] OpenCV baseline finds all %d crossings, max error %.2f px\n",
                   positives, max_err);
    }
    return all;
  }();
  return ok;
}

struct AprilTagDetector {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  AprilTagDetector() {
    apriltag_detector_add_family(detector, family);
    detector->quad_decimate = 2.0f;
    detector->nthreads = 1;
  }
  ~AprilTagDetector() {
    apriltag_detector_destroy(detector);
    tag36h11_destroy(family);
  }
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;
  // Detects on `grey` (not modified); returns the detections (caller destroys).
  zarray_t* Detect(const cv::Mat& grey) {
    image_u8_t im{grey.cols, grey.rows, static_cast<std::int32_t>(grey.step[0]),
                  const_cast<std::uint8_t*>(grey.ptr<std::uint8_t>(0))};
    return apriltag_detector_detect(detector, &im);
  }
};

bool AprilTagSanity() {
  static const bool ok = [] {
    AprilTagDetector at;
    bool all = true;
    int positives = 0;
    double max_err = 0;
    for (const TagFrame& f : TagFrames()) {
      zarray_t* dets = at.Detect(f.grey);
      bool hit = false;
      double err = -1;
      for (int i = 0; i < zarray_size(dets); ++i) {
        apriltag_detection_t* d = nullptr;
        zarray_get(dets, i, &d);
        if (f.present && d->id == f.tag_id) {
          err = std::hypot(d->c[0] - f.centre_u_px, d->c[1] - f.centre_v_px);
          hit = err <= 3.0;
        }
      }
      if (f.present) {
        ++positives;
        if (hit) {
          max_err = std::max(max_err, err);
        } else {
          all = false;
          std::fprintf(stderr,
                       "[sanity] FAILED: AprilTag missed the %.0f px tag %d (%d detections, "
                       "centre error %.2f px)\n",
                       f.width_px, f.tag_id, zarray_size(dets), err);
        }
      }
      apriltag_detections_destroy(dets);
    }
    if (all) {
      std::fprintf(stderr, "[sanity] AprilTag detects all %d tags, max centre error %.2f px\n",
                   positives, max_err);
    }
    return all;
  }();
  return ok;
}

std::set<std::string> g_failed_checks;  // sanity checks that failed (nonzero exit)

bool Require(benchmark::State& state, bool ok, const std::string& what) {
  if (ok) return true;
  g_failed_checks.insert(what);
  state.SkipWithError((what + " sanity check failed (see stderr)").c_str());
  return false;
}

// ---- the benchmarks ----

void BM_MemoryFloor(benchmark::State& state, bool cold) {
  const auto& frames = BenchmarkFrames();
  TimedLoop(state, frames.size(), TotalBytes(frames), cold, false, FloorPass);
}

void BM_ExtractReference(benchmark::State& state) {
  if (!Require(state, DetectorSanity(), "detector")) return;
  const auto& frames = BenchmarkFrames();
  Detector detector(DetectorParams{}, DetectorImpl::kReference);
  TimedLoop(state, frames.size(), TotalBytes(frames), false, true, [&] {
    for (const BenchFrame& f : frames) {
      Detection d = detector.Detect(f.view);
      benchmark::DoNotOptimize(d);
    }
  });
}

void BM_ExtractFast(benchmark::State& state, SimdLevel level, bool cold) {
  if (!Require(state, DetectorSanity(), "detector")) return;
  const auto& frames = BenchmarkFrames();
  Detector detector(DetectorParams{}, DetectorImpl::kFast, level);
  state.SetLabel(vision::ToString(detector.simd_level()));
  TimedLoop(state, frames.size(), TotalBytes(frames), cold, true, [&] {
    for (const BenchFrame& f : frames) {
      Detection d = detector.Detect(f.view);
      benchmark::DoNotOptimize(d);
    }
  });
}

// Steady state of tracking: each frame is searched around the detection of the frame
// before it, which (the benchmark standing still between frames) is its own detection.
// Frames without the benchmark have no previous detection and are searched whole.
void BM_ExtractTracked(benchmark::State& state, bool cold) {
  if (!Require(state, DetectorSanity(), "detector")) return;
  const auto& frames = BenchmarkFrames();
  Detector detector(DetectorParams{});
  std::vector<Detection> previous;
  int tracked = 0;
  for (const BenchFrame& f : frames) previous.push_back(detector.Detect(f.view));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    tracked += detector.DetectTracked(frames[i].view, previous[i]).tracked ? 1 : 0;
  }
  state.SetLabel(std::string(vision::ToString(detector.simd_level())) + ", " +
                 std::to_string(tracked) + "/" + std::to_string(frames.size()) + " in window");
  TimedLoop(state, frames.size(), TotalBytes(frames), cold, true, [&] {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      Detection d = detector.DetectTracked(frames[i].view, previous[i]);
      benchmark::DoNotOptimize(d);
    }
  });
}

void BM_OpenCvHsvBaseline(benchmark::State& state) {
  if (!Require(state, OpenCvSanity(), "OpenCV")) return;
  const auto& frames = BenchmarkFrames();
  OpenCvHsvBaseline baseline;
  TimedLoop(state, frames.size(), TotalBytes(frames), false, true, [&] {
    for (const BenchFrame& f : frames) {
      HsvCrossing c = baseline.Find(f.bgr);
      benchmark::DoNotOptimize(c);
    }
  });
}

void BM_AprilTag36h11(benchmark::State& state) {
  if (!Require(state, AprilTagSanity(), "AprilTag")) return;
  const auto& frames = TagFrames();
  AprilTagDetector at;
  TimedLoop(state, frames.size(), TotalBytes(frames), false, true, [&] {
    for (const TagFrame& f : frames) {
      zarray_t* dets = at.Detect(f.grey);
      benchmark::DoNotOptimize(dets);
      apriltag_detections_destroy(dets);
    }
  });
}

benchmark::internal::Benchmark* Configure(benchmark::internal::Benchmark* b) {
  return b->Unit(benchmark::kMicrosecond);
}

void RegisterAll() {
  Configure(benchmark::RegisterBenchmark("BM_MemoryFloor", BM_MemoryFloor, false));
  Configure(benchmark::RegisterBenchmark("BM_MemoryFloor/cold", BM_MemoryFloor, true));
  Configure(benchmark::RegisterBenchmark("BM_ExtractReference", BM_ExtractReference));
  for (const SimdLevel level : vision::AvailableSimdLevels()) {
    const std::string name = std::string("BM_ExtractFast/") + vision::ToString(level);
    Configure(benchmark::RegisterBenchmark(name.c_str(), BM_ExtractFast, level, false));
    Configure(benchmark::RegisterBenchmark((name + "/cold").c_str(), BM_ExtractFast, level, true));
  }
  Configure(benchmark::RegisterBenchmark("BM_ExtractTracked", BM_ExtractTracked, false));
  Configure(benchmark::RegisterBenchmark("BM_ExtractTracked/cold", BM_ExtractTracked, true));
  Configure(benchmark::RegisterBenchmark("BM_OpenCvHsvBaseline", BM_OpenCvHsvBaseline));
  Configure(benchmark::RegisterBenchmark("BM_AprilTag36h11", BM_AprilTag36h11));
}

double LoadAverage() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  double one_minute = -1;
  if (f != nullptr) {
    if (std::fscanf(f, "%lf", &one_minute) != 1) one_minute = -1;
    std::fclose(f);
  }
  return one_minute;
}

// Compute slows down under competition more than memory reads do, so the ratios to the
// floor come out pessimistic on a busy machine: say so.
std::string LoadNote(double before) {
  const double after = LoadAverage();
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  const double load = std::max(before, after);
  if (load < 0 || cpus <= 0 || load < 0.75 * static_cast<double>(cpus)) return "";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "WARNING: load average %.2f on %ld CPUs before/after the run: other processes "
                "competed for the cores, so compute-bound times (and ratios to the floor) are "
                "pessimistic; rerun on a quiet machine.",
                load, cpus);
  return buf;
}

}  // namespace
}  // namespace mdock::bench

#ifdef MDOCK_BENCH_DDS
namespace mdock::bench {
int RunFeaturesEcho();  // transport_bench.cpp: the far end of BM_FeaturesEchoLatency
}
#endif

int main(int argc, char** argv) {
  using namespace mdock::bench;
#ifdef MDOCK_BENCH_DDS
  if (argc == 2 && std::string(argv[1]) == "--mdock_features_echo") return RunFeaturesEcho();
#endif
  bool strict = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mdock_strict") {  // exit nonzero when a speed target is missed
      strict = true;
      continue;
    }
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  bool console = true;
  auto display = MakeDisplayReporter(n, args.data(), &console);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  // Single-threaded comparisons throughout (AprilTag runs with nthreads = 1 too).
  cv::setNumThreads(1);
  const double load_before = LoadAverage();
  RegisterAll();
  CollectingReporter reporter(std::move(display));
  benchmark::RunSpecifiedBenchmarks(&reporter);

  SummaryContext ctx;
  for (const mdock::vision::SimdLevel level : mdock::vision::AvailableSimdLevels()) {
    ctx.simd_levels.push_back(mdock::vision::ToString(level));
  }
  ctx.best_level = ctx.simd_levels.back();
  ctx.floor_isa = OrReduceIsa();
  ctx.llc = LastLevelCacheDescription();
  const auto& frames = BenchmarkFrames();
  ctx.frames = static_cast<int>(frames.size());
  for (const BenchFrame& f : frames) ctx.positives += f.truth.present ? 1 : 0;
  ctx.frame_bytes = static_cast<double>(frames.front().bytes());
  ctx.load_note = LoadNote(load_before);
  if (!reporter.AnyResult()) {
    benchmark::Shutdown();
    return g_failed_checks.empty() ? 0 : 1;
  }
  const int missed = PrintSummary(console ? std::cout : std::cerr, reporter, ctx);
  benchmark::Shutdown();
  if (!g_failed_checks.empty()) {
    std::cerr << g_failed_checks.size() << " sanity check(s) failed\n";
    return 1;
  }
  return strict && missed > 0 ? 2 : 0;
}
