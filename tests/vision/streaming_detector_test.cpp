// The streaming detector against the whole-frame one: the same detection, field by field
// and bit for bit, on frames of every pixel format (random checkers with tilt, blur,
// noise and clutter, seeded), fed a row at a time.
#include "mdock/vision/streaming_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "mdock/vision/detector.hpp"

namespace mdock::vision {
namespace {

struct Scene {
  int width, height;
  std::vector<std::uint8_t> rgb;  // RGB888
};

// A 2x2 red/green checker centred at (cu, cv), half-size `block`, its borders turned by
// `roll_rad`, each pixel the mean of 4x4 sub-samples (blur), on grey with noise and a few
// red and green clutter boxes; all from the seed.
Scene RandomScene(std::uint32_t seed, int width, int height) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene s{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  const double cu = width * (0.15 + 0.7 * unit(rng)), cv = height * (0.15 + 0.7 * unit(rng));
  const double block = 6.0 + unit(rng) * std::min(width, height) * 0.4;
  const double roll = (unit(rng) - 0.5) * 0.6;
  const double c = std::cos(roll), sn = std::sin(roll);
  const int red[3] = {180 + static_cast<int>(60 * unit(rng)), 30, 40};
  const int green[3] = {40, 150 + static_cast<int>(60 * unit(rng)), 60};
  struct Box {
    double u0, v0, u1, v1;
    bool red;
  };
  std::vector<Box> boxes;
  const int clutter = static_cast<int>(unit(rng) * 6);
  for (int i = 0; i < clutter; ++i) {
    const double u0 = unit(rng) * width, v0 = unit(rng) * height;
    boxes.push_back({u0, v0, u0 + 4 + unit(rng) * 60, v0 + 4 + unit(rng) * 60, unit(rng) < 0.5});
  }
  std::normal_distribution<double> noise(0.0, 4.0 * unit(rng));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double acc[3] = {0, 0, 0};
      for (int sy = 0; sy < 4; ++sy) {
        for (int sx = 0; sx < 4; ++sx) {
          const double x = u + (sx + 0.5) / 4 - 0.5 - cu, y = v + (sy + 0.5) / 4 - 0.5 - cv;
          const double a = c * x + sn * y, b = -sn * x + c * y;  // in the checker's frame
          const int* col = nullptr;
          if (std::fabs(a) < block && std::fabs(b) < block) col = (a < 0) == (b < 0) ? red : green;
          for (const Box& box : boxes) {
            const double pu = u + (sx + 0.5) / 4 - 0.5, pv = v + (sy + 0.5) / 4 - 0.5;
            if (pu >= box.u0 && pu < box.u1 && pv >= box.v0 && pv < box.v1) {
              col = box.red ? red : green;
            }
          }
          for (int k = 0; k < 3; ++k) acc[k] += col ? col[k] : 120;
        }
      }
      for (int k = 0; k < 3; ++k) {
        const double x = acc[k] / 16 + noise(rng);
        s.rgb[(static_cast<std::size_t>(v) * width + u) * 3 + k] =
            static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0));
      }
    }
  }
  return s;
}

// The scene in a pixel format, packed.
std::vector<std::uint8_t> Encode(const Scene& s, PixelFormat format) {
  const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
  std::vector<std::uint8_t> out(n * BytesPerPixel(format));
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t r = s.rgb[3 * i], g = s.rgb[3 * i + 1], b = s.rgb[3 * i + 2];
    switch (format) {
      case PixelFormat::kRgb888: out[3 * i] = r, out[3 * i + 1] = g, out[3 * i + 2] = b; break;
      case PixelFormat::kBgr888: out[3 * i] = b, out[3 * i + 1] = g, out[3 * i + 2] = r; break;
      case PixelFormat::kRgb565: {
        const int x = ((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3);
        out[2 * i] = static_cast<std::uint8_t>(x & 0xff);
        out[2 * i + 1] = static_cast<std::uint8_t>(x >> 8);
        break;
      }
      case PixelFormat::kYuyv: {
        const int y = std::clamp((66 * r + 129 * g + 25 * b + 128) / 256 + 16, 0, 255);
        out[2 * i] = static_cast<std::uint8_t>(y);
        const int chroma = (i % 2 == 0) ? (-38 * r - 74 * g + 112 * b + 128) / 256 + 128
                                        : (112 * r - 94 * g - 18 * b + 128) / 256 + 128;
        out[2 * i + 1] = static_cast<std::uint8_t>(std::clamp(chroma, 0, 255));
        break;
      }
    }
  }
  return out;
}

void ExpectSame(const Detection& a, const Detection& b) {
  EXPECT_EQ(ToString(a.status), ToString(b.status));
  EXPECT_EQ(a.uh_px, b.uh_px);
  EXPECT_EQ(a.vh_px, b.vh_px);
  EXPECT_EQ(a.kh, b.kh);
  EXPECT_EQ(a.su_px, b.su_px);
  EXPECT_EQ(a.ng, b.ng);
  EXPECT_EQ(a.num_candidates, b.num_candidates);
  EXPECT_EQ(a.num_groups, b.num_groups);
  EXPECT_EQ(a.border_left, b.border_left);
  EXPECT_EQ(a.border_right, b.border_right);
  EXPECT_EQ(a.fit_rms_px, b.fit_rms_px);
  EXPECT_EQ(a.kv, b.kv);
  EXPECT_EQ(a.kv_measured, b.kv_measured);
  EXPECT_EQ(a.vertical_points, b.vertical_points);
  EXPECT_EQ(a.vertical_fit_rms_px, b.vertical_fit_rms_px);
  EXPECT_EQ(a.kh_roll_corrected, b.kh_roll_corrected);
  EXPECT_EQ(a.capacity_exceeded, b.capacity_exceeded);
}

class StreamingMatchesDetector : public ::testing::TestWithParam<PixelFormat> {};

TEST_P(StreamingMatchesDetector, OnRandomScenesBitForBit) {
  const PixelFormat format = GetParam();
  const DetectorParams params = StreamingParams({});
  Detector reference(params, DetectorImpl::kReference);
  Detector fast(params, DetectorImpl::kFast);
  int found = 0;
  const int kScenes = 60;
  for (int i = 0; i < kScenes; ++i) {
    const std::uint32_t seed = 1000 + i;
    const int width = i % 3 == 0 ? 320 : 640, height = i % 3 == 0 ? 240 : 480;
    SCOPED_TRACE(testing::Message() << "seed " << seed << " " << ToString(format));
    const Scene scene = RandomScene(seed, width, height);
    const std::vector<std::uint8_t> bytes = Encode(scene, format);
    const ImageView view = ImageView::Packed(bytes.data(), width, height, format);
    StreamingDetector streaming(params, width, height, format);
    streaming.BeginFrame();
    for (int v = 0; v < height; ++v) streaming.PushRow(view.Row(v));
    const Detection s = streaming.EndFrame();
    ASSERT_FALSE(s.capacity_exceeded)
        << streaming.peak_runs() << " runs, " << streaming.peak_samples() << " samples";
    const Detection r = reference.Detect(view);
    ExpectSame(s, r);
    ExpectSame(s, fast.Detect(view));
    found += s.found();
  }
  // The scenes must exercise the traces, not only the candidate search.
  EXPECT_GE(found, kScenes / 2);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, StreamingMatchesDetector,
                         ::testing::Values(PixelFormat::kRgb888, PixelFormat::kBgr888,
                                           PixelFormat::kRgb565, PixelFormat::kYuyv),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(StreamingDetector, AnotherColourRuleClassifiesRgb565AsTheReference) {
  // Not the default rule: its RGB565 table is built at start-up, not taken from flash.
  DetectorParams params = StreamingParams({});
  params.colours = "paper";
  params.dominance_ratio = 1.3;
  params.min_intensity = 25;
  Detector reference(params, DetectorImpl::kReference);
  StreamingDetector streaming(params, 640, 480, PixelFormat::kRgb565);
  EXPECT_GT(
      streaming.memory().band,
      StreamingDetector::MemoryFor(StreamingParams({}), 640, 480, PixelFormat::kRgb565, {}).band);
  int found = 0;
  for (std::uint32_t seed = 500; seed < 520; ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const Scene scene = RandomScene(seed, 640, 480);
    const std::vector<std::uint8_t> bytes = Encode(scene, PixelFormat::kRgb565);
    const ImageView view = ImageView::Packed(bytes.data(), 640, 480, PixelFormat::kRgb565);
    const Detection s = streaming.Detect(view);
    ExpectSame(s, reference.Detect(view));
    found += s.found();
  }
  EXPECT_GE(found, 10);
}

TEST(StreamingDetector, RowsWrittenInPlaceEqualRowsPushed) {
  // The zero-copy path (a DMA writes into RowBuffer()) against PushRow.
  const Scene scene = RandomScene(11, 640, 480);
  const std::vector<std::uint8_t> bytes = Encode(scene, PixelFormat::kYuyv);
  const ImageView view = ImageView::Packed(bytes.data(), 640, 480, PixelFormat::kYuyv);
  StreamingDetector streaming(StreamingParams({}), 640, 480, PixelFormat::kYuyv);
  const Detection pushed = streaming.Detect(view);
  streaming.BeginFrame();
  for (int v = 0; v < 480; ++v) {
    std::copy(view.Row(v), view.Row(v) + 640 * 2, streaming.RowBuffer());
    streaming.CommitRow();
  }
  ExpectSame(streaming.EndFrame(), pushed);
}

TEST(StreamingDetector, AFrameIsReusedAndRepeatsItsAnswer) {
  const Scene scene = RandomScene(7, 640, 480);
  const std::vector<std::uint8_t> bytes = Encode(scene, PixelFormat::kRgb565);
  const ImageView view = ImageView::Packed(bytes.data(), 640, 480, PixelFormat::kRgb565);
  StreamingDetector streaming(StreamingParams({}), 640, 480, PixelFormat::kRgb565);
  const Detection first = streaming.Detect(view);
  ExpectSame(streaming.Detect(view), first);
}

TEST(StreamingDetector, AFrameWithTooFewOrTooManyRowsIsInvalid) {
  std::vector<std::uint8_t> row(640 * 2, 0);
  StreamingDetector streaming(StreamingParams({}), 640, 480, PixelFormat::kRgb565);
  streaming.BeginFrame();
  for (int v = 0; v < 479; ++v) streaming.PushRow(row.data());
  EXPECT_EQ(streaming.EndFrame().status, DetectStatus::kInvalidImage);
  streaming.BeginFrame();
  for (int v = 0; v < 481; ++v) streaming.PushRow(row.data());
  EXPECT_EQ(streaming.EndFrame().status, DetectStatus::kInvalidImage);
  streaming.BeginFrame();
  for (int v = 0; v < 480; ++v) streaming.PushRow(row.data());
  EXPECT_EQ(streaming.EndFrame().status, DetectStatus::kNoCandidates);
}

TEST(StreamingDetector, TooFewRunsIsSaidNotHidden) {
  // A benchmark needs about one run per column of H_GS and per row of the vertical border.
  Scene scene;
  std::uint32_t seed = 1;
  Detection full;
  Detector reference(StreamingParams({}), DetectorImpl::kReference);
  do {  // the first seeded scene where the benchmark is found
    scene = RandomScene(seed++, 640, 480);
    full = reference.Detect(ImageView::Packed(scene.rgb.data(), 640, 480, PixelFormat::kRgb888));
  } while (!full.found() || full.su_px < 100);
  StreamingLimits limits;
  limits.max_runs = 40;
  StreamingDetector streaming(StreamingParams({}), 640, 480, PixelFormat::kRgb888, limits);
  const Detection d =
      streaming.Detect(ImageView::Packed(scene.rgb.data(), 640, 480, PixelFormat::kRgb888));
  EXPECT_TRUE(d.capacity_exceeded);
  EXPECT_LE(streaming.peak_runs(), 40);
}

TEST(StreamingDetector, BadArgumentsAreNamedTogether) {
  DetectorParams params = StreamingParams({});
  params.check_offset_px = 0;
  StreamingLimits limits;
  limits.max_runs = -3;
  const auto problems = StreamingDetector::Validate(params, 0, 480, PixelFormat::kYuyv, limits);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("check_offset_px"), std::string::npos);
  EXPECT_NE(problems[1].find("limits.max_runs"), std::string::npos);
  EXPECT_NE(problems[2].find("frame size"), std::string::npos);
  EXPECT_THROW(StreamingDetector(params, 0, 480, PixelFormat::kYuyv, limits),
               std::invalid_argument);
  EXPECT_TRUE(
      StreamingDetector::Validate(StreamingParams({}), 641, 480, PixelFormat::kYuyv, {}).size() ==
      1);
}

// What needs the whole frame (the rotated check and the other offsets, the white balance,
// the blocks' pixels, the ends' sub-pixel contrast and a second look) is refused by name,
// not run half.
TEST(StreamingDetector, FrameOnlyFeaturesAreRefusedByName) {
  DetectorParams params;
  params.white_balance = true;  // off by default
  params.second_look = true;    // off by default
  const auto problems = StreamingDetector::Validate(params, 640, 480, PixelFormat::kRgb565, {});
  std::string all;
  for (const std::string& p : problems) all += p + "\n";
  for (const char* field : {"rotated_check", "small_check_offset_px", "large_check_offset_px",
                            "white_balance", "check_blocks", "subpixel_ends", "second_look"}) {
    EXPECT_NE(all.find(std::string(field) + ":"), std::string::npos) << field << "\n" << all;
  }
  EXPECT_EQ(problems.size(), 7u) << all;
  EXPECT_TRUE(
      StreamingDetector::Validate(StreamingParams({}), 640, 480, PixelFormat::kRgb565, {}).empty());
}

TEST(StreamingDetector, MemoryGrowsWithTheSidesNotTheArea) {
  // No frame buffer: doubling both sides (four times the pixels) about doubles the memory.
  const DetectorParams params = StreamingParams({});
  const std::size_t vga =
      StreamingDetector::MemoryFor(params, 640, 480, PixelFormat::kRgb565, {}).total();
  const std::size_t twice =
      StreamingDetector::MemoryFor(params, 1280, 960, PixelFormat::kRgb565, {}).total();
  EXPECT_LT(twice, 2 * vga);
  EXPECT_LT(vga, 640u * 480u * 2u / 8u);  // under an eighth of one VGA RGB565 frame
  EXPECT_EQ(StreamingDetector(params, 640, 480, PixelFormat::kRgb565).memory().total(), vga);
}

}  // namespace
}  // namespace mdock::vision
