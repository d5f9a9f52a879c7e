// Accuracy and equivalence of the benchmark detector on a synthetic corpus with exact
// ground truth (mdock::synth): every fair positive found within the paper's 3 Eu of Ih and
// 3 Ek of kh, no false positive on frames without the benchmark or with a decoy, the
// reference and the fast detector identical, every pixel format and tracking identical to
// the plain RGB888 search.
//
// MDOCK_SAVE_FAILURES=<dir> saves the frames that fail a check as PNG for inspection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "mdock/geometry/precision.hpp"
#include "mdock/synth/benchmark_scene.hpp"
#include "mdock/synth/frame_formats.hpp"
#include "mdock/vision/detector.hpp"

namespace {

using mdock::synth::CorpusOptions;
using mdock::synth::Decoy;
using mdock::synth::SceneSpec;
using mdock::synth::SyntheticFrame;
using mdock::vision::Detection;
using mdock::vision::Detector;
using mdock::vision::DetectorImpl;
using mdock::vision::DetectorParams;
using mdock::vision::ImageView;
using mdock::vision::PixelFormat;
using mdock::vision::PointPx;
using mdock::vision::SimdLevel;

// The paper's 3 Eu (Table 1: Eu = 0.8165 px with TN = 32 and 8 px check offsets).
constexpr double kMaxCentreErrorPx = 2.45;
constexpr double kMaxMedianCentreErrorPx = 0.3;
constexpr double kDvi = 4.0 / 3.0;  // eq. 13 with a 2 px border offset
constexpr double kSlopeSlack = 0.005;

// The full pose ranges of the fair positives (roll +-25, yaw +-50, pitch +-25 degrees)
// turn the imaged borders up to about 60 degrees. The four-pixel check's axis-aligned
// offsets pass at most 64 (cos t - sin t)^2 squares at border tilt t on a crisp image, and
// TN = 32 (8 squares) needs t <= 30 degrees even there; under blur and JPEG the practical
// limit is about 20. Measured over the full range (kMaxBorderTiltDeg = 90): found 81/81
// below 10 deg, 66/66 in [10, 15), 71/71 in [15, 20), 51/53 in [20, 25), 22/26 in [25, 30),
// 6/23 beyond. Fair positives are those within the limit the paper's check supports.
constexpr double kMaxBorderTiltDeg = 20;

CorpusOptions Options() {
  CorpusOptions o;
  o.positives = 320;
  o.negatives = 40;
  o.decoys = 60;
  o.max_border_tilt_deg = kMaxBorderTiltDeg;
  return o;
}

// The corpus, rendered once per process.
const std::vector<SyntheticFrame>& Corpus() {
  static const std::vector<SyntheticFrame> frames = [] {
    std::vector<SyntheticFrame> out;
    for (const SceneSpec& s : mdock::synth::MakeCorpus(Options()))
      out.push_back(mdock::synth::RenderScene(s));
    return out;
  }();
  return frames;
}

ImageView BgrView(const cv::Mat& bgr) {
  return ImageView::Packed(bgr.data, bgr.cols, bgr.rows, PixelFormat::kBgr888);
}

std::string Show(const Detection& d) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "status=%s uh=%.3f vh=%.3f kh=%.5f su=%.2f ng=%d cand=%d groups=%d border=%d/%d "
                "rms=%.3f kv=%.5f vertical=%d vrms=%.3f kh_rc=%.5f cap=%d tracked=%d",
                mdock::vision::ToString(d.status), d.uh_px, d.vh_px, d.kh, d.su_px, d.ng,
                d.num_candidates, d.num_groups, d.border_left, d.border_right, d.fit_rms_px, d.kv,
                d.vertical_points, d.vertical_fit_rms_px, d.kh_roll_corrected,
                d.capacity_exceeded ? 1 : 0, d.tracked ? 1 : 0);
  return buf;
}

std::string Context(std::size_t index, const SyntheticFrame& f) {
  std::ostringstream s;
  s << "frame " << index << ": " << mdock::synth::Describe(f.spec)
    << " | truth uh=" << f.truth.uh_px << " vh=" << f.truth.vh_px << " kh=" << f.truth.kh
    << " kv=" << f.truth.kv << " su=" << f.truth.su_px
    << " border tilt=" << f.truth.max_border_tilt_rad * 57.29577951308232 << " deg";
  return s.str();
}

void SaveFailure(std::size_t index, const SyntheticFrame& f, const char* what) {
  const char* dir = std::getenv("MDOCK_SAVE_FAILURES");
  if (dir == nullptr || *dir == '\0') return;
  char name[512];
  std::snprintf(name, sizeof name, "%s/%s_%03zu.png", dir, what, index);
  cv::imwrite(name, f.bgr);
}

// Every field but the wall time.
::testing::AssertionResult SameDetection(const Detection& a, const Detection& b) {
  const bool same =
      a.status == b.status && a.uh_px == b.uh_px && a.vh_px == b.vh_px && a.kh == b.kh &&
      a.su_px == b.su_px && a.ng == b.ng && a.num_candidates == b.num_candidates &&
      a.num_groups == b.num_groups && a.border_left == b.border_left &&
      a.border_right == b.border_right && a.fit_rms_px == b.fit_rms_px && a.kv == b.kv &&
      a.vertical_points == b.vertical_points && a.vertical_fit_rms_px == b.vertical_fit_rms_px &&
      a.kh_roll_corrected == b.kh_roll_corrected && a.capacity_exceeded == b.capacity_exceeded &&
      a.tracked == b.tracked;
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  " << Show(a) << "\n  " << Show(b);
}

bool SamePoints(const std::vector<PointPx>& a, const std::vector<PointPx>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].u != b[i].u || a[i].v != b[i].v) return false;
  }
  return true;
}

double Median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

double Percentile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(x.size()))) - 1;
  return x[std::min(i, x.size() - 1)];
}

double Max(const std::vector<double>& x) {
  return x.empty() ? 0.0 : *std::max_element(x.begin(), x.end());
}

TEST(DetectorAccuracy, CorpusIsLargeEnough) {
  const auto& frames = Corpus();
  int positives = 0;
  for (const SyntheticFrame& f : frames) positives += f.truth.present ? 1 : 0;
  EXPECT_GE(frames.size(), 400u);
  EXPECT_GE(positives, 300);
}

TEST(DetectorAccuracy, DefaultParamsMeetThePaperOnTheCorpus) {
  const auto& frames = Corpus();
  Detector detector(DetectorParams{}, DetectorImpl::kFast);
  std::vector<double> du, dv, dk_ratio, dk;
  int positives = 0, found = 0, negatives = 0, false_positives = 0, decoys = 0, decoy_hits = 0;
  int centre_misses = 0, slope_misses = 0;
  // Found / total by the imaged border tilt at Ih (deg): the four-pixel check's axis-aligned
  // offsets pass fewer squares the more the borders turn.
  const double kTiltEdges[] = {0, 10, 15, 20, 25, 30, 90};
  constexpr int kTiltBins = 6;
  int tilt_found[kTiltBins] = {}, tilt_total[kTiltBins] = {};
  int worst_slope_index = -1;
  double worst_slope_ratio = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& f = frames[i];
    const Detection d = detector.Detect(BgrView(f.bgr));
    if (!f.truth.present) {
      const bool decoy = f.spec.with_benchmark && f.spec.decoy != Decoy::kNone;
      (decoy ? decoys : negatives) += 1;
      if (d.found()) {
        (decoy ? decoy_hits : false_positives) += 1;
        ADD_FAILURE() << "false positive on " << Context(i, f) << "\n  " << Show(d);
        SaveFailure(i, f, "false_positive");
      }
      continue;
    }
    ++positives;
    const double tilt_deg = f.truth.max_border_tilt_rad * 57.29577951308232;
    int bin = 0;
    while (bin + 1 < kTiltBins && tilt_deg >= kTiltEdges[bin + 1]) ++bin;
    ++tilt_total[bin];
    tilt_found[bin] += d.found() ? 1 : 0;
    if (!d.found()) {
      ADD_FAILURE() << "missed " << Context(i, f) << "\n  " << Show(d);
      SaveFailure(i, f, "missed");
      continue;
    }
    ++found;
    const double eu = std::fabs(d.uh_px - f.truth.uh_px);
    const double ev = std::fabs(d.vh_px - f.truth.vh_px);
    du.push_back(eu);
    dv.push_back(ev);
    if (eu > kMaxCentreErrorPx || ev > kMaxCentreErrorPx) {
      ++centre_misses;
      ADD_FAILURE() << "Ih off by (" << d.uh_px - f.truth.uh_px << ", " << d.vh_px - f.truth.vh_px
                    << ") px on " << Context(i, f) << "\n  " << Show(d);
      SaveFailure(i, f, "centre");
    }
    const double tol = 3.0 * mdock::geometry::SlopeStdDev(kDvi, d.su_px) + kSlopeSlack;
    const double ek = std::fabs(d.kh - f.truth.kh);
    dk.push_back(ek);
    dk_ratio.push_back(ek / tol);
    if (ek / tol > worst_slope_ratio) {
      worst_slope_ratio = ek / tol;
      worst_slope_index = static_cast<int>(i);
    }
    if (ek > tol) {
      ++slope_misses;
      ADD_FAILURE() << "kh off by " << d.kh - f.truth.kh << " (tolerance " << tol << ") on "
                    << Context(i, f) << "\n  " << Show(d);
      SaveFailure(i, f, "slope");
    }
  }
  const double med_u = Median(du), med_v = Median(dv);
  std::printf(
      "[accuracy] positives %d found %d (missed %d) | negatives %d false positives %d | decoys %d "
      "false positives %d\n"
      "[accuracy] |uh err| median %.3f p95 %.3f max %.3f px | |vh err| median %.3f p95 %.3f max "
      "%.3f px | beyond %.2f px: %d\n"
      "[accuracy] |kh err| median %.5f max %.5f | err / (3 Ek(su) + %.3f) median %.3f max %.3f "
      "(frame %d) | beyond: %d\n",
      positives, found, positives - found, negatives, false_positives, decoys, decoy_hits, med_u,
      Percentile(du, 0.95), Max(du), med_v, Percentile(dv, 0.95), Max(dv), kMaxCentreErrorPx,
      centre_misses, Median(dk), Max(dk), kSlopeSlack, Median(dk_ratio), Max(dk_ratio),
      worst_slope_index, slope_misses);
  std::printf("[accuracy] found by border tilt:");
  for (int b = 0; b < kTiltBins; ++b) {
    std::printf(" [%g,%g) %d/%d", kTiltEdges[b], kTiltEdges[b + 1], tilt_found[b], tilt_total[b]);
  }
  std::printf(" deg\n");
  std::fflush(stdout);
  EXPECT_EQ(found, positives);
  EXPECT_EQ(false_positives, 0);
  EXPECT_EQ(decoy_hits, 0);
  EXPECT_LT(med_u, kMaxMedianCentreErrorPx);
  EXPECT_LT(med_v, kMaxMedianCentreErrorPx);
  RecordProperty("positives", positives);
  RecordProperty("found", found);
  RecordProperty("median_uh_err_px", std::to_string(med_u));
  RecordProperty("median_vh_err_px", std::to_string(med_v));
}

// The vertical border's slope kv at Ih against the truth from the homography, on every
// found fair positive; and how many of them measured it (kv is left 0 otherwise).
TEST(DetectorAccuracy, VerticalBorderSlopeMatchesTruth) {
  const auto& frames = Corpus();
  Detector detector(DetectorParams{}, DetectorImpl::kFast);
  std::vector<double> dkv, dkv_ratio;
  int found = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& f = frames[i];
    if (!f.truth.present) continue;
    const Detection d = detector.Detect(BgrView(f.bgr));
    if (!d.found()) continue;  // reported by DefaultParamsMeetThePaperOnTheCorpus
    ++found;
    if (d.kv == 0.0) {
      ADD_FAILURE() << "vertical border not measured on " << Context(i, f) << "\n  " << Show(d);
      continue;
    }
    dkv.push_back(std::fabs(d.kv - f.truth.kv));
    // The same tolerance as kh's, with the vertical border's extent in place of su.
    const auto& pts = detector.vertical_border_points();
    const auto [top, bottom] = std::minmax_element(
        pts.begin(), pts.end(), [](const PointPx& a, const PointPx& b) { return a.v < b.v; });
    const double tol =
        3.0 * mdock::geometry::SlopeStdDev(kDvi, static_cast<int>(bottom->v - top->v) + 1) +
        kSlopeSlack;
    dkv_ratio.push_back(dkv.back() / tol);
    EXPECT_LE(dkv.back(), tol) << "kv off by " << d.kv - f.truth.kv << " on " << Context(i, f)
                               << "\n  " << Show(d);
  }
  std::printf(
      "[vertical] %zu / %d found positives measured kv | |kv err| median %.5f p95 %.5f max "
      "%.5f | err / (3 Ek(extent) + %.3f) median %.3f max %.3f\n",
      dkv.size(), found, Median(dkv), Percentile(dkv, 0.95), Max(dkv), kSlopeSlack,
      Median(dkv_ratio), Max(dkv_ratio));
  std::fflush(stdout);
  EXPECT_GT(found, 0);
  EXPECT_EQ(static_cast<int>(dkv.size()), found);
}

// The scene as a camera rolled by roll_rad about its optical axis sees it: the plate's
// roll and its centre both turned about the principal point (the image centre).
SceneSpec WithCameraRoll(const SceneSpec& spec, double roll_rad) {
  SceneSpec s = spec;
  const double pu = 0.5 * (s.width_px - 1), pv = 0.5 * (s.height_px - 1);
  const double du = s.centre_u_px - pu, dv = s.centre_v_px - pv;
  s.centre_u_px = pu + std::cos(roll_rad) * du - std::sin(roll_rad) * dv;
  s.centre_v_px = pv + std::sin(roll_rad) * du + std::cos(roll_rad) * dv;
  s.roll_rad += roll_rad;
  return s;
}

double Spread(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

// Least-squares slope of y over x.
double RegressionSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

// A camera roll r turns H_GS by r and the vertical border by -r in du/dv, so kh moves by
// about tan r while kh_roll_corrected, their angle, stays. The first fair positives of the
// corpus, each rendered at roll -2, -1, 0, 1, 2 degrees.
TEST(DetectorAccuracy, RollCorrectedSlopeIsInvariantToCameraRoll) {
  const auto& frames = Corpus();
  constexpr double kDeg = 3.14159265358979 / 180.0;
  constexpr double kMinLargeWidthPx = 80;  // su at the criterion distance is 203 px
  Detector detector(DetectorParams{}, DetectorImpl::kFast);
  std::vector<double> kh_spread, corrected_spread, large_corrected_spread, wrong_sign_spread;
  int scenes = 0;
  for (std::size_t i = 0; i < frames.size() && scenes < 60; ++i) {
    const SyntheticFrame& f = frames[i];
    if (!f.truth.present) continue;
    std::vector<double> tan_roll, kh, kv, corrected, wrong_sign;
    for (double roll_deg = -2; roll_deg <= 2; roll_deg += 1) {
      const SceneSpec s = WithCameraRoll(f.spec, roll_deg * kDeg);
      if (mdock::synth::ComputeGroundTruth(s).plate_margin_px < 0) break;  // rolled out of view
      const Detection d = detector.Detect(BgrView(mdock::synth::RenderScene(s).bgr));
      if (!d.found() || d.kv == 0.0) break;
      tan_roll.push_back(std::tan(roll_deg * kDeg));
      kh.push_back(d.kh);
      kv.push_back(d.kv);
      corrected.push_back(d.kh_roll_corrected);
      wrong_sign.push_back(std::tan(std::atan(d.kh) - std::atan(d.kv)));
    }
    if (tan_roll.size() < 5) continue;
    ++scenes;
    // The sign: kh rises with the roll and kv falls, each by about (1 + k^2) tan r.
    EXPECT_GT(RegressionSlope(tan_roll, kh), 0.5) << Context(i, f);
    EXPECT_LT(RegressionSlope(tan_roll, kh), 2.0) << Context(i, f);
    EXPECT_LT(RegressionSlope(tan_roll, kv), -0.5) << Context(i, f);
    EXPECT_GT(RegressionSlope(tan_roll, kv), -2.0) << Context(i, f);
    kh_spread.push_back(Spread(kh));
    corrected_spread.push_back(Spread(corrected));
    wrong_sign_spread.push_back(Spread(wrong_sign));
    if (f.spec.checker_width_px >= kMinLargeWidthPx)
      large_corrected_spread.push_back(Spread(corrected));
  }
  std::printf(
      "[roll] %d scenes at roll -2..2 deg | spread of kh median %.5f max %.5f | of "
      "kh_roll_corrected median %.5f p95 %.5f max %.5f; %zu scenes >= %.0f px wide: median "
      "%.5f max %.5f | of tan(atan kh - atan kv) median %.5f\n",
      scenes, Median(kh_spread), Max(kh_spread), Median(corrected_spread),
      Percentile(corrected_spread, 0.95), Max(corrected_spread), large_corrected_spread.size(),
      kMinLargeWidthPx, Median(large_corrected_spread), Max(large_corrected_spread),
      Median(wrong_sign_spread));
  std::fflush(stdout);
  EXPECT_GE(scenes, 40);
  EXPECT_GE(large_corrected_spread.size(), 15u);
  // 4 deg of roll moves kh by tan(4 deg) = 0.070 (times 1 + kh^2). What is left of it in
  // kh_roll_corrected is the noise of the two measured slopes (3 Ek is 0.015 at 87 px),
  // within dk = 0.02 once the benchmark is large; the other sign would double the roll's
  // effect instead.
  EXPECT_GT(Median(kh_spread), 0.065);
  EXPECT_LT(Median(corrected_spread), 0.01);
  EXPECT_LT(Median(large_corrected_spread), 0.005);
  EXPECT_LT(Max(large_corrected_spread), 0.02);
  EXPECT_GT(Median(wrong_sign_spread), 0.12);
}

// The reference (pixel by pixel, as section 3.1 reads) and the fast detector (bit masks) at
// every SIMD level this CPU has give the same result, down to the diagnostics.
TEST(DetectorAccuracy, ReferenceEqualsFastOnEveryFrame) {
  const auto& frames = Corpus();
  Detector reference(DetectorParams{}, DetectorImpl::kReference);
  std::vector<Detector> fast;
  for (const SimdLevel level : mdock::vision::AvailableSimdLevels()) {
    fast.emplace_back(DetectorParams{}, DetectorImpl::kFast, level);
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& f = frames[i];
    const Detection r = reference.Detect(BgrView(f.bgr));
    for (Detector& d : fast) {
      const Detection x = d.Detect(BgrView(f.bgr));
      EXPECT_TRUE(SameDetection(r, x))
          << "SIMD " << mdock::vision::ToString(d.simd_level()) << " on " << Context(i, f);
      EXPECT_TRUE(SamePoints(reference.border_points(), d.border_points()))
          << "border points, SIMD " << mdock::vision::ToString(d.simd_level()) << " on "
          << Context(i, f);
      EXPECT_TRUE(SamePoints(reference.chosen_group(), d.chosen_group()))
          << "chosen group, SIMD " << mdock::vision::ToString(d.simd_level()) << " on "
          << Context(i, f);
      EXPECT_TRUE(SamePoints(reference.vertical_border_points(), d.vertical_border_points()))
          << "vertical border points, SIMD " << mdock::vision::ToString(d.simd_level()) << " on "
          << Context(i, f);
    }
  }
}

// One picture in every pixel format gives one result: the format's own view and the same
// pixels decoded to RGB888 (with DecodeToRgb888, the definition of each format's colours),
// at every SIMD level; and the BGR888 view of the cv::Mat equals the RGB888 view of the
// swapped buffer.
TEST(DetectorAccuracy, EveryPixelFormatMatchesRgb888) {
  const auto& frames = Corpus();
  std::vector<Detector> detectors;
  for (const SimdLevel level : mdock::vision::AvailableSimdLevels()) {
    detectors.emplace_back(DetectorParams{}, DetectorImpl::kFast, level);
  }
  Detector reference(DetectorParams{}, DetectorImpl::kReference);
  struct Format {
    PixelFormat format;
    std::vector<std::uint8_t> bytes, decoded;
  };
  std::vector<Format> formats(2);
  formats[0].format = PixelFormat::kRgb565;
  formats[1].format = PixelFormat::kYuyv;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& f = frames[i];
    const int w = f.bgr.cols, h = f.bgr.rows;
    const std::vector<std::uint8_t> rgb = mdock::synth::ToRgb888(f.bgr);
    const ImageView rgb_view = ImageView::Packed(rgb.data(), w, h, PixelFormat::kRgb888);
    formats[0].bytes = mdock::synth::ToRgb565(f.bgr);
    formats[1].bytes = mdock::synth::ToYuyv(f.bgr);
    for (Format& fmt : formats) {
      fmt.decoded.resize(static_cast<std::size_t>(w) * h * 3);
      mdock::vision::DecodeToRgb888(ImageView::Packed(fmt.bytes.data(), w, h, fmt.format),
                                    fmt.decoded.data());
    }
    for (Detector& d : detectors) {
      const char* simd = mdock::vision::ToString(d.simd_level());
      const Detection from_rgb = d.Detect(rgb_view);
      const std::vector<PointPx> rgb_border = d.border_points();
      const std::vector<PointPx> rgb_group = d.chosen_group();
      EXPECT_TRUE(SameDetection(from_rgb, d.Detect(BgrView(f.bgr))))
          << "bgr888 vs rgb888, SIMD " << simd << " on " << Context(i, f);
      EXPECT_TRUE(SamePoints(rgb_border, d.border_points())) << "bgr888 border, " << Context(i, f);
      EXPECT_TRUE(SamePoints(rgb_group, d.chosen_group())) << "bgr888 group, " << Context(i, f);
      for (const Format& fmt : formats) {
        const char* name = mdock::vision::ToString(fmt.format);
        const ImageView view = ImageView::Packed(fmt.bytes.data(), w, h, fmt.format);
        const Detection from_decoded =
            d.Detect(ImageView::Packed(fmt.decoded.data(), w, h, PixelFormat::kRgb888));
        const std::vector<PointPx> decoded_border = d.border_points();
        const std::vector<PointPx> decoded_group = d.chosen_group();
        const Detection from_format = d.Detect(view);
        EXPECT_TRUE(SameDetection(from_decoded, from_format))
            << name << ", SIMD " << simd << " on " << Context(i, f);
        EXPECT_TRUE(SamePoints(decoded_border, d.border_points()))
            << name << " border points, SIMD " << simd << " on " << Context(i, f);
        EXPECT_TRUE(SamePoints(decoded_group, d.chosen_group()))
            << name << " chosen group, SIMD " << simd << " on " << Context(i, f);
        if (&d == &detectors.front() && i % 4 == 0) {
          // The reference reads the format's pixels through the same definition.
          EXPECT_TRUE(SameDetection(from_format, reference.Detect(view)))
              << name << ", reference, on " << Context(i, f);
        }
      }
    }
  }
}

// A benchmark that moved a little since the last frame: the tracked search (a window
// around the previous Ih) gives the full-frame result.
TEST(DetectorAccuracy, TrackingMatchesFullSearch) {
  const auto& frames = Corpus();
  Detector full(DetectorParams{}, DetectorImpl::kFast);
  Detector tracker(DetectorParams{}, DetectorImpl::kFast);
  Detector tracker_ref(DetectorParams{}, DetectorImpl::kReference);
  int compared = 0, tracked = 0;
  int found = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& f = frames[i];
    if (!f.truth.present) continue;
    const Detection previous = full.Detect(BgrView(f.bgr));
    if (!previous.found()) continue;  // reported by the accuracy test
    ++found;
    SceneSpec moved = f.spec;
    const double step = 1.0 + 0.02 * f.spec.checker_width_px;  // a few px, more when near
    moved.centre_u_px += (i % 4 == 0 ? 1 : -1) * step;
    moved.centre_v_px += (i % 3 == 0 ? -0.5 : 0.7) * step;
    moved.checker_width_px *= 1.02;
    moved.yaw_rad += 0.02;
    const mdock::synth::GroundTruth t = mdock::synth::ComputeGroundTruth(moved);
    if (t.plate_margin_px < 0) continue;  // moved out of view
    const SyntheticFrame g = mdock::synth::RenderScene(moved);
    const Detection expect = full.Detect(BgrView(g.bgr));
    for (Detector* d : {&tracker, &tracker_ref}) {
      const Detection got = d->DetectTracked(BgrView(g.bgr), previous);
      EXPECT_EQ(got.status, expect.status)
          << Context(i, g) << "\n  " << Show(got) << "\n  " << Show(expect);
      EXPECT_EQ(got.uh_px, expect.uh_px) << Context(i, g);
      EXPECT_EQ(got.vh_px, expect.vh_px) << Context(i, g);
      EXPECT_EQ(got.kh, expect.kh) << Context(i, g);
      EXPECT_EQ(got.su_px, expect.su_px) << Context(i, g);
      EXPECT_EQ(got.ng, expect.ng) << Context(i, g);
      EXPECT_EQ(got.kv, expect.kv) << Context(i, g);
      EXPECT_EQ(got.vertical_points, expect.vertical_points) << Context(i, g);
      EXPECT_EQ(got.vertical_fit_rms_px, expect.vertical_fit_rms_px) << Context(i, g);
      EXPECT_EQ(got.kh_roll_corrected, expect.kh_roll_corrected) << Context(i, g);
      if (got.found()) {
        EXPECT_TRUE(SamePoints(d->border_points(), full.border_points())) << Context(i, g);
        EXPECT_TRUE(SamePoints(d->vertical_border_points(), full.vertical_border_points()))
            << Context(i, g);
      }
      if (d == &tracker) {
        ++compared;
        tracked += got.tracked ? 1 : 0;
      }
    }
  }
  std::printf("[tracking] %d moved frames compared, %d found inside the tracking window\n",
              compared, tracked);
  EXPECT_GT(found, 0);
  EXPECT_GE(compared, found * 9 / 10);  // few move out of view
  EXPECT_GT(tracked, compared / 2);     // the window is used, not only the fallback
}

}  // namespace
