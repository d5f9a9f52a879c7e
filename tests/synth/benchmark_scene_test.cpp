// The synthetic scene generator: reproducible frames, the pixel-index convention of its
// ground truth, and the truth itself.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/synth/benchmark_scene.hpp"
#include "mdock/synth/frame_formats.hpp"
#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/detector.hpp"

namespace {

using mdock::synth::CorpusOptions;
using mdock::synth::Decoy;
using mdock::synth::GroundTruth;
using mdock::synth::SceneSpec;
using mdock::synth::SyntheticFrame;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int v = 0; v < a.rows; ++v) {
    if (std::memcmp(a.ptr(v), b.ptr(v), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

SceneSpec Busy(std::uint64_t seed, int background) {
  SceneSpec s;
  s.centre_u_px = 300.3;
  s.centre_v_px = 250.7;
  s.checker_width_px = 90;
  s.roll_rad = 0.1;
  s.yaw_rad = 0.5;
  s.pitch_rad = -0.2;
  s.gain = 0.8;
  s.cast_r = 1.1;
  s.cast_b = 0.9;
  s.blur_sigma_px = 0.7;
  s.noise_sigma = 4;
  s.jpeg_quality = 75;
  s.background = background;
  s.num_distractors = 6;
  s.seed = seed;
  return s;
}

// A frontal, crisp benchmark: no blur, noise, JPEG, gain or cast.
SceneSpec Crisp(double cu, double cv_, double width) {
  SceneSpec s;
  s.centre_u_px = cu;
  s.centre_v_px = cv_;
  s.checker_width_px = width;
  s.background = 1;
  s.seed = 7;
  return s;
}

cv::Vec3b At(const cv::Mat& bgr, int u, int v) { return bgr.at<cv::Vec3b>(v, u); }

TEST(BenchmarkScene, SameSpecGivesIdenticalBytes) {
  for (int bg = 0; bg < mdock::synth::kNumBackgrounds; ++bg) {
    const SceneSpec s = Busy(100 + bg, bg);
    const SyntheticFrame a = mdock::synth::RenderScene(s);
    const SyntheticFrame b = mdock::synth::RenderScene(s);
    ASSERT_EQ(a.bgr.type(), CV_8UC3);
    EXPECT_EQ(a.bgr.cols, s.width_px);
    EXPECT_EQ(a.bgr.rows, s.height_px);
    EXPECT_TRUE(SameBytes(a.bgr, b.bgr)) << "background " << bg;
    SceneSpec other = s;
    other.seed += 1;
    EXPECT_FALSE(SameBytes(a.bgr, mdock::synth::RenderScene(other).bgr)) << "background " << bg;
  }
  for (int k = 0; k <= mdock::synth::kNumDecoyKinds; ++k) {
    SceneSpec s = Busy(9, k);
    s.decoy = static_cast<Decoy>(k);
    EXPECT_TRUE(SameBytes(mdock::synth::RenderScene(s).bgr, mdock::synth::RenderScene(s).bgr));
  }
}

TEST(BenchmarkScene, MovingTheBenchmarkKeepsTheBackground) {
  SceneSpec s = Busy(5, 0);
  s.num_distractors = 0;
  s.blur_sigma_px = 0;
  s.noise_sigma = 0;
  s.jpeg_quality = 0;
  SceneSpec t = s;
  t.centre_u_px += 3;
  const SyntheticFrame a = mdock::synth::RenderScene(s), b = mdock::synth::RenderScene(t);
  // A corner far from the plate is untouched.
  EXPECT_TRUE(SameBytes(a.bgr(cv::Rect(0, 0, 60, 60)), b.bgr(cv::Rect(0, 0, 60, 60))));
}

// The scenery is never red or green itself, even under the corpus's strongest casts: the red
// and green in a frame are the benchmark, the decoys and the distractors.
TEST(BenchmarkScene, BackgroundsAreNeitherRedNorGreen) {
  const mdock::vision::ColourRule rule = mdock::vision::ColourRule::FromRatio(1.5, 40);
  const double casts[][3] = {
      {1.15, 0.85, 0.85}, {0.85, 1.15, 0.85}, {1.15, 0.85, 1.15}, {0.85, 1.15, 1.15}};
  for (int bg = 0; bg < mdock::synth::kNumBackgrounds; ++bg) {
    for (const auto& cast : casts) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        SceneSpec s;
        s.with_benchmark = false;
        s.background = bg;
        s.cast_r = cast[0];
        s.cast_g = cast[1];
        s.cast_b = cast[2];
        s.gain = seed == 1 ? 0.6 : 1.3;
        s.seed = seed * 1000 + bg;
        const SyntheticFrame f = mdock::synth::RenderScene(s);
        int coloured = 0;
        for (int v = 0; v < f.bgr.rows; ++v) {
          for (int u = 0; u < f.bgr.cols; ++u) {
            const cv::Vec3b p = At(f.bgr, u, v);
            const auto m = mdock::vision::ClassifyPixel(p[2], p[1], p[0], rule);
            coloured += m == mdock::vision::MainComponent::kRed ||
                        m == mdock::vision::MainComponent::kGreen;
          }
        }
        EXPECT_LT(coloured, f.bgr.cols * f.bgr.rows / 1000)
            << "background " << bg << " cast " << cast[0] << "," << cast[1] << "," << cast[2];
      }
    }
  }
}

TEST(BenchmarkScene, CorpusIsReproducibleAndCoversTheRanges) {
  CorpusOptions o;
  const std::vector<SceneSpec> a = mdock::synth::MakeCorpus(o);
  const std::vector<SceneSpec> b = mdock::synth::MakeCorpus(o);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(o.positives + o.negatives + o.decoys));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(mdock::synth::Describe(a[i]), mdock::synth::Describe(b[i]));
  }
  CorpusOptions other = o;
  other.seed += 1;
  EXPECT_NE(mdock::synth::Describe(mdock::synth::MakeCorpus(other)[0]),
            mdock::synth::Describe(a[0]));

  std::set<int> backgrounds, decoys, jpeg;
  double min_w = 1e9, max_w = 0, max_roll = 0, max_yaw = 0, max_pitch = 0;
  int with_distractors = 0, no_jpeg = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const SceneSpec& s = a[i];
    const GroundTruth t = mdock::synth::ComputeGroundTruth(s);
    const bool positive = static_cast<int>(i) < o.positives;
    const bool negative = !positive && static_cast<int>(i) < o.positives + o.negatives;
    EXPECT_EQ(t.present, positive) << i;
    EXPECT_EQ(s.with_benchmark, !negative) << i;
    EXPECT_GE(s.gain, 0.6);
    EXPECT_LE(s.gain, 1.3);
    for (double c : {s.cast_r, s.cast_g, s.cast_b}) {
      EXPECT_GE(c, 0.85);
      EXPECT_LE(c, 1.15);
    }
    EXPECT_GE(s.blur_sigma_px, 0.0);
    EXPECT_LE(s.blur_sigma_px, 1.0);
    EXPECT_GE(s.noise_sigma, 0.0);
    EXPECT_LE(s.noise_sigma, 6.0);
    EXPECT_TRUE(s.jpeg_quality == 0 || (s.jpeg_quality >= 60 && s.jpeg_quality <= 95));
    if (negative) {
      EXPECT_GT(s.num_distractors, 0);
      continue;
    }
    if (positive) {
      backgrounds.insert(s.background);
      jpeg.insert(s.jpeg_quality);
      no_jpeg += s.jpeg_quality == 0;
      with_distractors += s.num_distractors > 0;
      EXPECT_LE(s.num_distractors, 6);
    } else {
      decoys.insert(static_cast<int>(s.decoy));
    }
    // Fair: in range, fully in view, blocks larger than the check offset.
    EXPECT_GE(s.checker_width_px, o.min_width_px) << i;
    EXPECT_LE(s.checker_width_px, o.max_width_px) << i;
    EXPECT_LE(std::fabs(s.roll_rad), o.max_roll_deg * kDeg);
    EXPECT_LE(std::fabs(s.yaw_rad), o.max_yaw_deg * kDeg);
    EXPECT_LE(std::fabs(s.pitch_rad), o.max_pitch_deg * kDeg);
    EXPECT_GE(t.plate_margin_px, 4.0) << i;
    EXPECT_GE(t.min_half_border_px, o.min_half_border_px) << i;
    if (positive) {
      min_w = std::min(min_w, s.checker_width_px);
      max_w = std::max(max_w, s.checker_width_px);
      max_roll = std::max(max_roll, std::fabs(s.roll_rad));
      max_yaw = std::max(max_yaw, std::fabs(s.yaw_rad));
      max_pitch = std::max(max_pitch, std::fabs(s.pitch_rad));
    }
  }
  EXPECT_EQ(backgrounds.size(), static_cast<std::size_t>(mdock::synth::kNumBackgrounds));
  EXPECT_EQ(decoys.size(), static_cast<std::size_t>(mdock::synth::kNumDecoyKinds));
  EXPECT_GT(jpeg.size(), 10u);
  EXPECT_GT(no_jpeg, o.positives / 5);
  EXPECT_GT(with_distractors, o.positives / 2);
  // The ranges are used, not only their middle.
  EXPECT_LT(min_w, 30);
  EXPECT_GT(max_w, 200);
  EXPECT_GT(max_roll, 20 * kDeg);
  EXPECT_GT(max_yaw, 40 * kDeg);
  EXPECT_GT(max_pitch, 20 * kDeg);
}

// Pixel (u, v) is centred at (u, v): a crisp frontal checker centred at (c - 0.5, r - 0.5)
// has its borders exactly between columns c - 1 and c and rows r - 1 and r, so those
// pixels are pure block colours; the truth says uh = c - 0.5, and the detector agrees.
TEST(BenchmarkScene, PixelCentreConventionOnACrispChecker) {
  const int c = 320, r = 240;
  const SceneSpec s = Crisp(c - 0.5, r - 0.5, 64);  // borders at 287.5, 319.5, 351.5
  const SyntheticFrame f = mdock::synth::RenderScene(s);
  EXPECT_DOUBLE_EQ(f.truth.uh_px, c - 0.5);
  EXPECT_DOUBLE_EQ(f.truth.vh_px, r - 0.5);
  EXPECT_NEAR(f.truth.kh, 0.0, 1e-12);
  EXPECT_NEAR(f.truth.su_px, 64.0, 1e-9);
  const mdock::vision::ColourRule rule = mdock::vision::ColourRule::FromRatio(1.5, 40);
  auto main = [&](int u, int v) {
    const cv::Vec3b p = At(f.bgr, u, v);
    return mdock::vision::ClassifyPixel(p[2], p[1], p[0], rule);
  };
  using mdock::vision::MainComponent;
  // Columns c - 1 | c and rows r - 1 | r straddle the borders; each is pure: equal (up to
  // the plate's faint print grain) to the pixel 3 further inside its block.
  for (int v = r - 30; v < r + 30; ++v) {
    const bool top = v < r;
    EXPECT_EQ(main(c - 1, v), top ? MainComponent::kRed : MainComponent::kGreen) << v;
    EXPECT_EQ(main(c, v), top ? MainComponent::kGreen : MainComponent::kRed) << v;
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(At(f.bgr, c - 1, v)[ch], At(f.bgr, c - 4, v)[ch], 8) << v;
      EXPECT_NEAR(At(f.bgr, c, v)[ch], At(f.bgr, c + 3, v)[ch], 8) << v;
    }
  }
  for (int u = c - 30; u < c + 30; ++u) {
    if (u == c - 1 || u == c) continue;
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(At(f.bgr, u, r - 1)[ch], At(f.bgr, u, r - 4)[ch], 8) << u;
      EXPECT_NEAR(At(f.bgr, u, r)[ch], At(f.bgr, u, r + 3)[ch], 8) << u;
    }
  }
  // The outer edges too: the checker spans columns 288..351 (edges at 287.5 and 351.5).
  EXPECT_EQ(main(288, r - 10), MainComponent::kRed);
  EXPECT_EQ(main(351, r - 10), MainComponent::kGreen);
  EXPECT_EQ(main(287, r - 10), MainComponent::kNone);
  EXPECT_EQ(main(352, r - 10), MainComponent::kNone);

  // The detector uses the same convention: on this symmetric image it lands exactly.
  mdock::vision::Detector detector(mdock::vision::DetectorParams{});
  const mdock::vision::Detection d = detector.Detect(mdock::vision::ImageView::Packed(
      f.bgr.data, f.bgr.cols, f.bgr.rows, mdock::vision::PixelFormat::kBgr888));
  ASSERT_TRUE(d.found()) << mdock::vision::ToString(d.status);
  EXPECT_DOUBLE_EQ(d.uh_px, c - 0.5);
  EXPECT_DOUBLE_EQ(d.vh_px, r - 0.5);
  EXPECT_NEAR(d.kh, 0.0, 1e-3);  // the print grain moves sub-pixel border rows a little
}

// A border through pixel centres or at a quarter: the straddling pixel mixes the two blocks
// in proportion to its area on each side (the antialiasing is exact area coverage).
TEST(BenchmarkScene, EdgePixelsMixByCoveredArea) {
  const int r = 240;
  for (const double frac : {0.5, 0.25, 0.75}) {
    // Vertical border at u = 320 - 0.5 + frac: pixel 320 covers [319.5, 320.5], of which
    // `frac` lies left of the border (red above H_GS).
    const SyntheticFrame f = mdock::synth::RenderScene(Crisp(319.5 + frac, r - 0.5, 40));
    for (int v = r - 12; v < r - 4; ++v) {
      const cv::Vec3b red = At(f.bgr, 316, v), green = At(f.bgr, 323, v), mix = At(f.bgr, 320, v);
      for (int ch = 0; ch < 3; ++ch) {
        const double expect = frac * red[ch] + (1 - frac) * green[ch];
        EXPECT_NEAR(mix[ch], expect, 6) << "frac " << frac << " v " << v << " ch " << ch;
      }
    }
  }
}

TEST(BenchmarkScene, GroundTruthOfSimplePoses) {
  SceneSpec s;
  s.centre_u_px = 250;
  s.centre_v_px = 190;
  s.checker_width_px = 100;
  GroundTruth t = mdock::synth::ComputeGroundTruth(s);
  EXPECT_TRUE(t.present);
  EXPECT_NEAR(t.uh_px, 250, 1e-9);
  EXPECT_NEAR(t.vh_px, 190, 1e-9);
  EXPECT_NEAR(t.kh, 0, 1e-12);
  EXPECT_NEAR(t.kv, 0, 1e-12);
  EXPECT_NEAR(t.su_px, 100, 1e-9);
  EXPECT_NEAR(t.min_half_border_px, 50, 1e-9);
  const cv::Point2d tl = mdock::synth::ProjectPlatePoint(t.plate_to_image, -1, -1);
  EXPECT_NEAR(tl.x, 200, 1e-9);
  EXPECT_NEAR(tl.y, 140, 1e-9);

  // Roll alone turns H_GS in the image plane.
  s.roll_rad = 20 * kDeg;
  t = mdock::synth::ComputeGroundTruth(s);
  EXPECT_NEAR(t.uh_px, 250, 1e-9);
  EXPECT_NEAR(t.kh, std::tan(20 * kDeg), 1e-12);
  // ... and the vertical border the other way in du/dv (v points down).
  EXPECT_NEAR(t.kv, -std::tan(20 * kDeg), 1e-12);
  EXPECT_NEAR(t.su_px, 100 * std::cos(20 * kDeg), 1e-9);

  // Yaw about the vertical axis through the optical axis leaves H_GS horizontal and
  // shortens it; the near half (x > 0 turned towards the camera for yaw > 0) is longer.
  s = SceneSpec{};
  s.centre_u_px = 0.5 * (s.width_px - 1);
  s.centre_v_px = 0.5 * (s.height_px - 1);
  s.checker_width_px = 100;
  s.yaw_rad = 40 * kDeg;
  t = mdock::synth::ComputeGroundTruth(s);
  EXPECT_NEAR(t.kh, 0, 1e-12);
  EXPECT_LT(t.su_px, 100);
  EXPECT_GT(t.su_px, 100 * std::cos(40 * kDeg) * 0.95);
  const cv::Point2d l = mdock::synth::ProjectPlatePoint(t.plate_to_image, -1, 0);
  const cv::Point2d rgt = mdock::synth::ProjectPlatePoint(t.plate_to_image, 1, 0);
  EXPECT_GT(rgt.x - t.uh_px, t.uh_px - l.x);

  // Any pose: Ih is the image of the plate origin, kh the slope between H_GS's ends, and
  // every point of H_GS lies on that line (a homography keeps lines straight).
  s = Busy(3, 0);
  t = mdock::synth::ComputeGroundTruth(s);
  EXPECT_NEAR(t.uh_px, s.centre_u_px, 1e-9);
  EXPECT_NEAR(t.vh_px, s.centre_v_px, 1e-9);
  for (double x = -1; x <= 1; x += 0.25) {
    const cv::Point2d p = mdock::synth::ProjectPlatePoint(t.plate_to_image, x, 0);
    EXPECT_NEAR(p.y - t.vh_px, t.kh * (p.x - t.uh_px), 1e-9) << x;
    const cv::Point2d q = mdock::synth::ProjectPlatePoint(t.plate_to_image, 0, x);
    EXPECT_NEAR(q.x - t.uh_px, t.kv * (q.y - t.vh_px), 1e-9) << x;
  }
  // Without the benchmark or with a decoy, nothing is present.
  s.with_benchmark = false;
  EXPECT_FALSE(mdock::synth::ComputeGroundTruth(s).present);
  s.with_benchmark = true;
  s.decoy = Decoy::kStripesVertical;
  EXPECT_FALSE(mdock::synth::ComputeGroundTruth(s).present);
}

// The rendered plate is where the truth says: sample block centres through the homography
// under a strong pose and check their colours.
TEST(BenchmarkScene, RenderedBlocksLieWhereTheHomographyPutsThem) {
  SceneSpec s = Busy(11, 2);
  s.blur_sigma_px = 0;
  s.noise_sigma = 0;
  s.jpeg_quality = 0;
  s.cast_r = s.cast_g = s.cast_b = 1;
  const SyntheticFrame f = mdock::synth::RenderScene(s);
  const mdock::vision::ColourRule rule = mdock::vision::ColourRule::FromRatio(1.5, 40);
  using mdock::vision::MainComponent;
  const struct {
    double x, y;
    MainComponent expect;
  } samples[] = {{-0.5, -0.5, MainComponent::kRed},  {0.5, -0.5, MainComponent::kGreen},
                 {-0.5, 0.5, MainComponent::kGreen}, {0.5, 0.5, MainComponent::kRed},
                 {-0.1, -0.1, MainComponent::kRed},  {0.1, -0.1, MainComponent::kGreen},
                 {-0.1, 0.1, MainComponent::kGreen}, {0.1, 0.1, MainComponent::kRed},
                 {-1.2, 0.0, MainComponent::kNone},  {1.2, 0.0, MainComponent::kNone}};
  for (const auto& sm : samples) {
    const cv::Point2d p = mdock::synth::ProjectPlatePoint(f.truth.plate_to_image, sm.x, sm.y);
    const cv::Vec3b c =
        At(f.bgr, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    EXPECT_EQ(mdock::vision::ClassifyPixel(c[2], c[1], c[0], rule), sm.expect)
        << "plate (" << sm.x << ", " << sm.y << ")";
  }
}

// Under a strong pose, the rendered H_GS runs where the truth line v = vh + kh (u - uh)
// says, to a small fraction of a pixel: in each column the red share of the pixels across
// the border adds up to the border's height there (exact area coverage).
TEST(BenchmarkScene, RenderedBorderFollowsTheTruthLine) {
  SceneSpec s;
  s.centre_u_px = 300.3;
  s.centre_v_px = 230.6;
  s.checker_width_px = 160;
  s.roll_rad = 0.3;
  s.yaw_rad = 0.6;
  s.pitch_rad = 0.35;
  s.background = 2;
  s.seed = 31;
  const SyntheticFrame f = mdock::synth::RenderScene(s);
  const GroundTruth& t = f.truth;
  ASSERT_GT(std::fabs(t.kh), 0.15);  // a clearly sloped border
  const cv::Point2d left = mdock::synth::ProjectPlatePoint(t.plate_to_image, -1, 0);
  const cv::Point2d right = mdock::synth::ProjectPlatePoint(t.plate_to_image, 1, 0);
  int columns = 0;
  double worst = 0, sum = 0;
  for (int u = static_cast<int>(std::ceil(left.x)) + 6; u <= static_cast<int>(right.x) - 6; ++u) {
    if (std::fabs(u - t.uh_px) < 8) continue;  // the crossing, where V_GS is near
    const bool left_side = u < t.uh_px;
    const double v_line = t.vh_px + t.kh * (u - t.uh_px);
    const int v0 = static_cast<int>(std::floor(v_line)) - 3;
    // Block colours just above and below, in this column (the light varies slowly).
    double g_above = 0, g_below = 0;
    for (int k = 0; k < 3; ++k) {
      g_above += At(f.bgr, u, v0 - 2 - k)[1] / 3.0;
      g_below += At(f.bgr, u, v0 + 9 + k)[1] / 3.0;
    }
    ASSERT_GT(std::fabs(g_above - g_below), 80) << u;
    // Share of the upper block's colour in rows v0 .. v0 + 6; rows above v0 are all of it.
    double height = v0 - 0.5;
    for (int v = v0; v <= v0 + 6; ++v) {
      const double share = (At(f.bgr, u, v)[1] - g_below) / (g_above - g_below);
      height += std::clamp(share, 0.0, 1.0);
    }
    worst = std::max(worst, std::fabs(height - v_line));
    sum += height - v_line;
    // Within the supersampling's resolution (1 / (2 s), s >= 4 sub-pixels a side) and the
    // print grain.
    EXPECT_NEAR(height, v_line, 0.15) << "column " << u << (left_side ? " (left)" : " (right)");
    ++columns;
  }
  EXPECT_GT(columns, 60);
  EXPECT_NEAR(sum / columns, 0.0, 0.02);  // and no bias
  RecordProperty("worst_border_offset_px", std::to_string(worst));
}

TEST(FrameFormats, EncodersRoundTripThroughTheDecoder) {
  const SyntheticFrame f = mdock::synth::RenderScene(Busy(21, 3));
  const int w = f.bgr.cols, h = f.bgr.rows;
  std::vector<std::uint8_t> back(static_cast<std::size_t>(w) * h * 3);
  using mdock::vision::ImageView;
  using mdock::vision::PixelFormat;
  const std::vector<std::uint8_t> rgb = mdock::synth::ToRgb888(f.bgr);
  const std::vector<std::uint8_t> rgb565 = mdock::synth::ToRgb565(f.bgr);
  const std::vector<std::uint8_t> yuyv = mdock::synth::ToYuyv(f.bgr);
  ASSERT_EQ(rgb565.size(), static_cast<std::size_t>(w) * h * 2);
  ASSERT_EQ(yuyv.size(), static_cast<std::size_t>(w) * h * 2);
  mdock::vision::DecodeToRgb888(ImageView::Packed(rgb565.data(), w, h, PixelFormat::kRgb565),
                                back.data());
  int worst565 = 0;
  for (std::size_t i = 0; i < back.size(); ++i)
    worst565 = std::max(worst565, std::abs(back[i] - rgb[i]));
  EXPECT_LE(worst565, 4);  // 5 bits: half a step of 8.2
  // YUYV shares chroma between a pixel pair: compare on pairs of equal colour (grey
  // pixels of a uniform wall would do; here, any pair whose two pixels are equal).
  mdock::vision::DecodeToRgb888(ImageView::Packed(yuyv.data(), w, h, PixelFormat::kYuyv),
                                back.data());
  int pairs = 0, worst_yuv = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; u += 2) {
      const std::size_t i = (static_cast<std::size_t>(v) * w + u) * 3;
      if (rgb[i] != rgb[i + 3] || rgb[i + 1] != rgb[i + 4] || rgb[i + 2] != rgb[i + 5]) continue;
      // Only colours inside the YCbCr gamut round trip; the benchmark's are.
      ++pairs;
      for (int ch = 0; ch < 3; ++ch)
        worst_yuv = std::max(worst_yuv, std::abs(back[i + ch] - rgb[i + ch]));
    }
  }
  EXPECT_GT(pairs, 100);
  EXPECT_LE(worst_yuv, 3);
}

}  // namespace
