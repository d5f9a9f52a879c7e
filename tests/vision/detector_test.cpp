// Behaviour of the detector on hand-made frames whose answer is known exactly.
#include "mdock/vision/detector.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <vector>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counts every heap allocation of this test binary.
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too: a sanitizer's runtime replaces every form it is not given, and its
// nothrow new would then meet the free of this delete (tests/robot/count_allocations.hpp).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace mdock::vision {
namespace {

constexpr std::uint8_t kRed[3] = {200, 35, 40};
constexpr std::uint8_t kGreen[3] = {40, 170, 60};
constexpr std::uint8_t kGrey[3] = {120, 120, 120};

struct Frame {
  int width = 640, height = 480;
  std::vector<std::uint8_t> rgb = std::vector<std::uint8_t>(640 * 480 * 3, 120);
  ImageView view() const {
    return ImageView::Packed(rgb.data(), width, height, PixelFormat::kRgb888);
  }
  void Set(int u, int v, const std::uint8_t* c) {
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(v) * width + u) * 3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
};

// A 2x2 checker with its crossing between columns cu - 1 | cu and rows cv - 1 | cv, blocks
// of `block` px; the horizontal border is v = cv - 0.5 + slope (u - (cu - 0.5)), the
// vertical one u = cu - 0.5 + vertical_slope (v - (cv - 0.5)).
Frame Checker(int cu, int cv, int block, double slope = 0.0, double vertical_slope = 0.0) {
  Frame f;
  for (int v = cv - block; v < cv + block; ++v) {
    for (int u = cu - block; u < cu + block; ++u) {
      const double border_v = cv - 0.5 + slope * (u - (cu - 0.5));
      const double border_u = cu - 0.5 + vertical_slope * (v - (cv - 0.5));
      const bool top = v < border_v;
      const bool left = u < border_u;
      f.Set(u, v, top == left ? kRed : kGreen);
    }
  }
  return f;
}

TEST(Detector, AxisAlignedCheckerGivesTheExactCrossing) {
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(DetectorParams{}, impl);
    const Detection d = detector.Detect(Checker(301, 201, 40).view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_DOUBLE_EQ(d.uh_px, 300.5);
    EXPECT_DOUBLE_EQ(d.vh_px, 200.5);
    EXPECT_DOUBLE_EQ(d.kh, 0.0);
    // The 8 x 8 corners whose square straddles the crossing, four pixel points each.
    EXPECT_EQ(d.ng, 256);
    EXPECT_EQ(d.num_candidates, 64);
    EXPECT_EQ(d.num_groups, 1);
    EXPECT_EQ(d.su_px, 80);  // every column of both blocks
    EXPECT_TRUE(d.su_subpixel);
    EXPECT_EQ(d.border_left, 40);
    EXPECT_EQ(d.border_right, 40);
    EXPECT_DOUBLE_EQ(d.fit_rms_px, 0.0);
    EXPECT_EQ(detector.chosen_group().size(), 64u);
    EXPECT_EQ(detector.border_points().size(), 80u);
    // The vertical border, every row of both blocks but the 2 next to H_GS on each side.
    EXPECT_EQ(d.vertical_points, 76);
    EXPECT_EQ(detector.vertical_border_points().size(), 76u);
    EXPECT_DOUBLE_EQ(d.kv, 0.0);
    EXPECT_DOUBLE_EQ(d.vertical_fit_rms_px, 0.0);
    EXPECT_DOUBLE_EQ(d.kh_roll_corrected, 0.0);
    for (const PointPx& p : detector.vertical_border_points()) EXPECT_FLOAT_EQ(p.u, 300.5f);
  }
}

TEST(Detector, TiltedVerticalBorderGivesItsSlope) {
  for (double vertical_slope : {-0.3, -0.1, 0.04, 0.2}) {
    for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
      Detector detector(DetectorParams{}, impl);
      const Detection d = detector.Detect(Checker(320, 240, 60, 0.0, vertical_slope).view());
      ASSERT_TRUE(d.found()) << vertical_slope;
      EXPECT_NEAR(d.kv, vertical_slope, 0.01) << vertical_slope;
      EXPECT_GT(d.vertical_points, 100) << vertical_slope;
      EXPECT_LT(d.vertical_fit_rms_px, 0.5) << vertical_slope;
    }
  }
}

// A checker turned in the image plane by r: H_GS has dv/du = tan r, the vertical border
// du/dv = -tan r, and the slope of H_GS from the vertical border's perpendicular is 0.
TEST(Detector, RollCorrectedSlopeOfARotatedCheckerIsZero) {
  for (double roll_deg : {-8.0, -2.0, 1.0, 5.0}) {
    const double t = std::tan(roll_deg * 3.14159265358979 / 180.0);
    Detector detector(DetectorParams{});
    const Detection d = detector.Detect(Checker(320, 240, 60, t, -t).view());
    ASSERT_TRUE(d.found()) << roll_deg;
    EXPECT_NEAR(d.kh, t, 0.01) << roll_deg;
    EXPECT_NEAR(d.kv, -t, 0.01) << roll_deg;
    EXPECT_NEAR(d.kh_roll_corrected, 0.0, 0.01) << roll_deg;
  }
}

// Too short a vertical border does not reject the benchmark; kh is then left as it is.
TEST(Detector, UnseenVerticalBorderLeavesKhUncorrected) {
  DetectorParams p;
  p.min_border_points_per_side = 39;  // H_GS gives 40 a side here, the vertical border 38
  Detector detector(p);
  const Detection d = detector.Detect(Checker(301, 201, 40, 0.1, 0.1).view());
  ASSERT_TRUE(d.found()) << ToString(d.status);
  EXPECT_EQ(d.kv, 0.0);
  EXPECT_GT(d.vertical_points, 0);
  EXPECT_LT(d.vertical_points, 2 * 39);
  EXPECT_EQ(d.kh_roll_corrected, d.kh);
}

TEST(Detector, SlopedBorderGivesItsSlope) {
  for (double slope : {-0.3, -0.08, 0.05, 0.25}) {
    Detector detector(DetectorParams{}, DetectorImpl::kReference);
    const Detection d = detector.Detect(Checker(320, 240, 60, slope).view());
    ASSERT_TRUE(d.found()) << slope;
    EXPECT_NEAR(d.kh, slope, 0.01) << slope;
    EXPECT_NEAR(d.uh_px, 319.5, 1.0);
    EXPECT_NEAR(d.vh_px, 239.5, 1.0);
  }
}

// A detection says where its su comes from: between the sub-pixel ends, or from the
// columns of border points.
TEST(Detector, SuSaysWhetherItLiesBetweenSubpixelEnds) {
  DetectorParams columns;
  columns.subpixel_ends = false;
  Detector detector(columns);
  const Detection d = detector.Detect(Checker(301, 201, 40).view());
  ASSERT_TRUE(d.found());
  EXPECT_EQ(d.su_px, 80);
  EXPECT_FALSE(d.su_subpixel);
  EXPECT_FALSE(Detector(columns).Detect(Frame{}.view()).su_subpixel);
  // Sub-pixel ends do not depend on the block check.
  DetectorParams unchecked;
  unchecked.check_blocks = false;
  const Detection e = Detector(unchecked).Detect(Checker(301, 201, 40).view());
  ASSERT_TRUE(e.found());
  EXPECT_TRUE(e.su_subpixel);
}

TEST(Detector, EmptyFrameHasNoCandidates) {
  Detector detector(DetectorParams{});
  const Detection d = detector.Detect(Frame{}.view());
  EXPECT_FALSE(d.found());
  EXPECT_EQ(d.status, DetectStatus::kNoCandidates);
}

TEST(Detector, AtTheCheckOffsetAloneBlocksOfHalfItOrLessAreNotSeen) {
  DetectorParams p;
  p.small_check_offset_px = 0;  // the paper's one offset
  p.large_check_offset_px = 0;
  Detector detector(p);
  EXPECT_EQ(detector.Detect(Checker(320, 240, 4).view()).status, DetectStatus::kNoCandidates);
  // 5 px blocks pass for 2 x 2 corners only: NG = 16 < TN = 32.
  Detection d = detector.Detect(Checker(320, 240, 5).view());
  EXPECT_EQ(d.status, DetectStatus::kGroupTooSmall);
  EXPECT_EQ(d.ng, 16);
  // 6 px blocks: 4 x 4 corners, NG = 64.
  d = detector.Detect(Checker(320, 240, 6).view());
  EXPECT_EQ(d.ng, 64);
  EXPECT_TRUE(d.found()) << ToString(d.status);
}

// Range: a benchmark too narrow for the check offset is found by the search at the small
// offset, on the same classification, and says so.
// A checker whose upper right block is a pale green (plate colour under a green cast:
// green by the colour model, chromaticity g 0.40 against the other green block's 0.63)
// is two paints, not the benchmark; with the chromaticity test off it passes every other
// check.
TEST(Detector, BlocksOfOneColourInTwoPaintsAreNotAChecker) {
  constexpr std::uint8_t kPaleGreen[3] = {150, 200, 150};
  Frame f = Checker(301, 201, 40);
  for (int v = 201 - 40; v < 201; ++v) {
    for (int u = 301; u < 301 + 40; ++u) f.Set(u, v, kPaleGreen);
  }
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector strict(DetectorParams{}, impl);
    EXPECT_EQ(strict.Detect(f.view()).status, DetectStatus::kNotAChecker);
    DetectorParams off;
    off.max_block_chroma_difference = 1.0;
    Detector loose(off, impl);
    const Detection d = loose.Detect(f.view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_DOUBLE_EQ(d.uh_px, 300.5);
    // The same checker in one green: found with the test on.
    EXPECT_TRUE(strict.Detect(Checker(301, 201, 40).view()).found());
  }
}

// A plate of `plate` colour 1.4 x `block` about the crossing at (cu, cv), and on it a
// checker of `red` and `green` blocks.
Frame CheckerOnPlate(int cu, int cv, int block, const std::uint8_t* plate, const std::uint8_t* red,
                     const std::uint8_t* green) {
  Frame f;
  const int margin = block * 14 / 10;
  for (int v = cv - margin; v < cv + margin; ++v) {
    for (int u = cu - margin; u < cu + margin; ++u) {
      const bool inside = u >= cu - block && u < cu + block && v >= cv - block && v < cv + block;
      f.Set(u, v, !inside ? plate : (v < cv) == (u < cu) ? red : green);
    }
  }
  return f;
}

// Green that fades towards the blocks' outer ends (a dull paint in uneven light) stops the
// trace of H_GS where it no longer classifies as green; the red-green contrast across H_GS
// goes on to the blocks' real ends, and su is measured there, not at the trace's ends.
TEST(Detector, SuReachesTheBlocksEndsWhereTheTraceStopsEarly) {
  constexpr std::uint8_t kDullGreen[3] = {60, 70, 62};  // G/R 1.17: not green
  constexpr std::uint8_t kGrey[3] = {128, 128, 128};
  Frame f = CheckerOnPlate(301, 201, 40, kGrey, kRed, kGreen);
  for (int v = 161; v < 241; ++v) {
    for (int u = 261; u < 341; ++u) {
      const bool green = (v < 201) != (u < 301);
      if (green && std::abs(u - 300.5) > 12) f.Set(u, v, kDullGreen);
    }
  }
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(DetectorParams{}, impl);
    const Detection d = detector.Detect(f.view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_LT(d.border_left, 20);  // the trace stopped where the green fades
    EXPECT_LT(d.border_right, 20);
    EXPECT_TRUE(d.su_subpixel);
    EXPECT_NEAR(d.su_px, 80.0, 1.0);
  }
}

// The second look on (DetectorParams::second_look, off by default).
DetectorParams SecondLook() {
  DetectorParams p;
  p.second_look = true;
  return p;
}

// RAL 6019 pastel green (G/R 1.25) falls just short of the paints' wedge (1.25, strictly
// above); the second look's wider one takes it, and the blocks stand out from the white
// plate as green by 1.25 and 1.3 (>= min_plate_contrast).
TEST(Detector, PastelGreenOnAWhitePlateIsFoundByTheSecondLook) {
  constexpr std::uint8_t kPastelGreen[3] = {189, 236, 182};
  constexpr std::uint8_t kWhite[3] = {230, 230, 230};
  const Frame f = CheckerOnPlate(301, 201, 40, kWhite, kRed, kPastelGreen);
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(SecondLook(), impl);
    const Detection d = detector.Detect(f.view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_TRUE(d.second_look);
    EXPECT_DOUBLE_EQ(d.uh_px, 300.5);
    EXPECT_DOUBLE_EQ(d.vh_px, 200.5);
    // Tracking keeps it, in the window as in the frame.
    const Detection t = detector.DetectTracked(f.view(), d);
    EXPECT_TRUE(t.tracked && t.found() && t.second_look);
    EXPECT_DOUBLE_EQ(t.su_px, d.su_px);
    Detector first_look_only(DetectorParams{}, impl);  // off by default
    EXPECT_FALSE(first_look_only.Detect(f.view()).found());
    // A detection of the first look says so.
    EXPECT_FALSE(detector.Detect(Checker(301, 201, 40).view()).second_look);
  }
}

// The second look takes the light green of a plate under a green cast for green: two red
// blocks on it make a checker's crossing, which the plate test refuses (its "green" blocks
// are the plate), and which it alone refuses.
// The second look refuses the frame, and `lenient` (the second look with one of its
// tests relaxed) takes it: that test alone refuses it.
void ExpectRefusedByTheSecondLookOnlyFor(const Frame& f, const DetectorParams& lenient) {
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(SecondLook(), impl);
    EXPECT_FALSE(detector.Detect(f.view()).found());
    Detector without(lenient, impl);
    const Detection d = without.Detect(f.view());
    EXPECT_TRUE(d.found() && d.second_look) << ToString(d.status);
  }
}

TEST(Detector, PlateColouredBlocksAreRefusedByThePlateTest) {
  constexpr std::uint8_t kCastPlate[3] = {200, 230, 195};  // G/R 1.15, G/B 1.18
  DetectorParams no_test = SecondLook();
  no_test.min_plate_contrast = 1.0;
  ExpectRefusedByTheSecondLookOnlyFor(CheckerOnPlate(301, 201, 40, kCastPlate, kRed, kCastPlate),
                                      no_test);
  // Nor is a checker on a wall of its green taken (no plate of its own to stand out from).
  constexpr std::uint8_t kPaleGreen[3] = {190, 225, 180};
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(SecondLook(), impl);
    EXPECT_FALSE(
        detector.Detect(CheckerOnPlate(301, 201, 40, kPaleGreen, kRed, kPaleGreen).view()).found());
  }
}

// A "plate" darker than min_plate_intensity is clutter in shadow: its colours are noise.
TEST(Detector, TheSecondLookRefusesADarkPlate) {
  constexpr std::uint8_t kDarkPlate[3] = {50, 50, 50};
  constexpr std::uint8_t kDimRed[3] = {120, 20, 20};
  constexpr std::uint8_t kDimGreen[3] = {25, 29, 25};  // G/R 1.16: the second look's only
  DetectorParams any_plate = SecondLook();
  any_plate.min_plate_intensity = 0;
  ExpectRefusedByTheSecondLookOnlyFor(CheckerOnPlate(301, 201, 40, kDarkPlate, kDimRed, kDimGreen),
                                      any_plate);
}

// Under a blue light (the whole frame's greys bluish) a bluish green has blue within 3 % of
// green: the second look's green ratios, adapted to the frame's greys, take it; the plate
// test then sees it green by 1.19 and more.
TEST(Detector, TheSecondLookAdaptsGreenToTheFramesLight) {
  constexpr std::uint8_t kBluishGrey[3] = {100, 108, 125};
  constexpr std::uint8_t kBluishPlate[3] = {200, 215, 250};
  constexpr std::uint8_t kBluishGreen[3] = {60, 80, 78};
  constexpr std::uint8_t kRedUnderBlue[3] = {190, 40, 50};
  Frame f;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) f.Set(u, v, kBluishGrey);
  const Frame checker = CheckerOnPlate(301, 201, 40, kBluishPlate, kRedUnderBlue, kBluishGreen);
  for (int v = 201 - 56; v < 201 + 56; ++v)
    for (int u = 301 - 56; u < 301 + 56; ++u)
      f.Set(u, v, &checker.rgb[(static_cast<std::size_t>(v) * checker.width + u) * 3]);
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(SecondLook(), impl);
    const Detection d = detector.Detect(f.view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_TRUE(d.second_look);
    EXPECT_DOUBLE_EQ(d.uh_px, 300.5);
    DetectorParams fixed = SecondLook();
    fixed.second_look_white_balance = false;
    Detector unadapted(fixed, impl);
    EXPECT_FALSE(unadapted.Detect(f.view()).found());
    // With the first look's white balance on too, the second adapts green once, as here.
    DetectorParams both = SecondLook();
    both.white_balance = true;
    Detector balanced(both, impl);
    const Detection b = balanced.Detect(f.view());
    EXPECT_TRUE(b.found() && b.second_look) << ToString(b.status);
    EXPECT_DOUBLE_EQ(b.uh_px, 300.5);
  }
}

// Sheared and blurred so that the squares between the blurred borders are too few at 8
// (some pass, too few for TN), a large checker is found at large_check_offset_px, and not
// without it. (Blurred twice as much, it has no candidate at 8, and the large offset is
// not tried: DetectorParams::large_check_offset_px.)
TEST(Detector, ABlurredLargeCheckerIsFoundAtTheLargeOffset) {
  // Sheared (H_GS at slope 0.3, the vertical border upright: a yawed plate seen from above).
  Frame f = Checker(321, 241, 60, 0.3);
  // A 9 x 9 box blur: every border a ramp 8 px wide.
  for (int pass = 0; pass < 1; ++pass) {
    const std::vector<std::uint8_t> src = f.rgb;
    for (int v = 4; v < f.height - 4; ++v) {
      for (int u = 4; u < f.width - 4; ++u) {
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int dv = -4; dv <= 4; ++dv)
            for (int du = -4; du <= 4; ++du)
              sum += src[(static_cast<std::size_t>(v + dv) * f.width + u + du) * 3 + c];
          f.rgb[(static_cast<std::size_t>(v) * f.width + u) * 3 + c] =
              static_cast<std::uint8_t>((sum + 40) / 81);
        }
      }
    }
  }
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(DetectorParams{}, impl);
    const Detection d = detector.Detect(f.view());
    ASSERT_TRUE(d.found()) << ToString(d.status);
    EXPECT_EQ(d.check_offset_px, 12);
    EXPECT_NEAR(d.uh_px, 320.5, 0.5);
    EXPECT_NEAR(d.vh_px, 240.5, 0.5);
    EXPECT_NEAR(d.su_px, 120.0, 0.02 * 120);
    DetectorParams p;
    p.large_check_offset_px = 0;
    Detector without(p, impl);
    const Detection w = without.Detect(f.view());
    EXPECT_TRUE(!w.found() || w.check_offset_px != 8) << ToString(w.status);
  }
}

// The search steps down 8, 6, 4 and stops at the first offset whose group reaches TN
// (32 points at 8, 12 below, 4 a square): with blocks of b px, min(o, 2 b - o) corners
// a row pass at offset o, so b >= 6 is found at 8, b 4-5 at 6 and b 3 at 4.
TEST(Detector, BlocksTooSmallForTheCheckOffsetAreFoundAtTheSmallOffset) {
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(DetectorParams{}, impl);
    for (int block : {3, 4, 5, 6, 8}) {
      const Detection d = detector.Detect(Checker(320, 240, block).view());
      ASSERT_TRUE(d.found()) << block << " " << ToString(d.status);
      EXPECT_EQ(d.check_offset_px, block >= 6 ? 8 : block >= 4 ? 6 : 4) << block;
      EXPECT_DOUBLE_EQ(d.uh_px, 319.5) << block;
      EXPECT_DOUBLE_EQ(d.vh_px, 239.5) << block;
      EXPECT_EQ(d.su_px, 2 * block) << block;
    }
    // 2 px blocks pass for no corner at either offset.
    EXPECT_EQ(detector.Detect(Checker(320, 240, 2).view()).status, DetectStatus::kNoCandidates);
  }
}

// A checker turned by `deg` about (cu, cv), blocks of `half` px, on grey, each pixel the
// mean of 4 x 4 samples (an imaged edge's mixed pixels).
Frame TurnedChecker(double cu, double cv, double half, double deg, bool swapped = false) {
  Frame f;
  const double c = std::cos(deg * 3.14159265358979 / 180.0);
  const double s = std::sin(deg * 3.14159265358979 / 180.0);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      double acc[3] = {0, 0, 0};
      for (int i = 0; i < 16; ++i) {
        const double du = u + (i % 4 + 0.5) / 4 - 0.5 - cu, dv = v + (i / 4 + 0.5) / 4 - 0.5 - cv;
        const double x = c * du + s * dv, y = -s * du + c * dv;  // into the checker's frame
        const std::uint8_t* col = kGrey;
        if (std::fabs(x) < half && std::fabs(y) < half) {
          col = ((x < 0) == (y < 0)) != swapped ? kRed : kGreen;
        }
        for (int k = 0; k < 3; ++k) acc[k] += col[k];
      }
      const std::uint8_t px[3] = {static_cast<std::uint8_t>(std::lround(acc[0] / 16)),
                                  static_cast<std::uint8_t>(std::lround(acc[1] / 16)),
                                  static_cast<std::uint8_t>(std::lround(acc[2] / 16))};
      f.Set(u, v, px);
    }
  }
  return f;
}

// Steep views: the rotated check finds a checker turned to 45 deg either way, with kh and
// the roll-corrected slope as for a small turn; the axis-aligned check alone does not.
TEST(Detector, RotatedCheckFindsACheckerTurnedTo45Degrees) {
  for (double deg : {-45.0, -38.0, -30.0, -22.0, 15.0, 26.0, 34.0, 41.0, 45.0}) {
    const Frame f = TurnedChecker(320.3, 240.6, 40, deg);
    const double t = std::tan(deg * 3.14159265358979 / 180.0);
    for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
      Detector detector(DetectorParams{}, impl);
      const Detection d = detector.Detect(f.view());
      ASSERT_TRUE(d.found()) << deg << " " << ToString(d.status);
      EXPECT_NEAR(d.uh_px, 320.3, 0.6) << deg;
      EXPECT_NEAR(d.vh_px, 240.6, 0.6) << deg;
      EXPECT_NEAR(d.kh, t, 0.03) << deg;
      EXPECT_NEAR(d.kh_roll_corrected, 0.0, 0.03) << deg;
      // su: H_GS's horizontal extent, 2 x 40 cos(deg).
      EXPECT_NEAR(d.su_px, 80 * std::cos(deg * 3.14159265358979 / 180.0), 2.5) << deg;
    }
    if (std::fabs(deg) >= 38) {
      DetectorParams axis_only;
      axis_only.rotated_check = false;
      EXPECT_FALSE(Detector(axis_only).Detect(f.view()).found()) << deg;
    }
  }
}

// Turned by 90 deg a checker is its colour-swapped twin: beyond 45 deg what the detector
// would trace as H_GS is the steeper border, which it refuses.
TEST(Detector, ASwappedCheckerTurnedBelow45DegreesIsNotTheBenchmark) {
  for (double deg : {-40.0, -20.0, 0.0, 10.0, 30.0, 42.0}) {
    Detector detector(DetectorParams{});
    EXPECT_FALSE(detector.Detect(TurnedChecker(320, 240, 40, deg, true).view()).found()) << deg;
  }
}

TEST(Detector, GroupBelowTnIsRejected) {
  DetectorParams p;
  p.min_group_size = 257;       // more than the 4 x 64 a crisp crossing gives
  p.small_check_offset_px = 0;  // TN of the paper's one search
  p.large_check_offset_px = 0;
  Detector detector(p);
  const Detection d = detector.Detect(Checker(320, 240, 40).view());
  EXPECT_EQ(d.status, DetectStatus::kGroupTooSmall);
  EXPECT_EQ(d.ng, 256);
}

TEST(Detector, SwappedCheckerIsNotTheBenchmark) {
  Frame f;
  for (int v = 200; v < 280; ++v)
    for (int u = 280; u < 360; ++u) f.Set(u, v, (v < 240) == (u < 320) ? kGreen : kRed);
  Detector detector(DetectorParams{});
  EXPECT_FALSE(detector.Detect(f.view()).found());
}

TEST(Detector, InvalidViewIsANormalResult) {
  Detector detector(DetectorParams{});
  ImageView v;
  EXPECT_EQ(detector.Detect(v).status, DetectStatus::kInvalidImage);
}

TEST(Detector, LargestGroupWins) {
  Frame f = Checker(200, 200, 30);
  // A second, smaller crossing: blocks of 10 px give fewer passing pixels... still 64 on a
  // crisp image, so make the second one partial by cutting its top-right block short.
  for (int v = 300; v < 340; ++v)
    for (int u = 440; u < 480; ++u) {
      const bool top = v < 320, left = u < 460;
      if (top && !left && u >= 464) continue;
      f.Set(u, v, top == left ? kRed : kGreen);
    }
  Detector detector(DetectorParams{});
  const Detection d = detector.Detect(f.view());
  ASSERT_TRUE(d.found());
  EXPECT_EQ(d.num_groups, 2);
  EXPECT_DOUBLE_EQ(d.uh_px, 199.5);
}

TEST(Detector, TrackedEqualsFullFrameAndMarksIt) {
  Detector detector(DetectorParams{});
  const Detection first = detector.Detect(Checker(300, 220, 40).view());
  ASSERT_TRUE(first.found());
  const Frame moved = Checker(306, 224, 40);
  const Detection full = detector.Detect(moved.view());
  const Detection tracked = detector.DetectTracked(moved.view(), first);
  EXPECT_TRUE(tracked.tracked);
  EXPECT_FALSE(full.tracked);
  EXPECT_EQ(tracked.uh_px, full.uh_px);
  EXPECT_EQ(tracked.vh_px, full.vh_px);
  EXPECT_EQ(tracked.kh, full.kh);
  EXPECT_EQ(tracked.su_px, full.su_px);
  EXPECT_EQ(tracked.ng, full.ng);
  EXPECT_EQ(tracked.kv, full.kv);
  EXPECT_EQ(tracked.vertical_points, full.vertical_points);
  EXPECT_EQ(tracked.vertical_fit_rms_px, full.vertical_fit_rms_px);
  EXPECT_EQ(tracked.kh_roll_corrected, full.kh_roll_corrected);
  // Far away from the window: falls back to the full frame.
  const Frame far = Checker(100, 400, 30);
  const Detection fallback = detector.DetectTracked(far.view(), first);
  ASSERT_TRUE(fallback.found());
  EXPECT_FALSE(fallback.tracked);
  EXPECT_DOUBLE_EQ(fallback.uh_px, 99.5);
}

TEST(Detector, TrackingFromAPreviousDetectionOutsideTheFrameSearchesTheWholeFrame) {
  // A caller's own (or corrupt) previous detection: NaN, infinite, huge or outside the
  // frame. Each must give the full-frame answer, never a window computed from it (the
  // conversion to int would be undefined, and the window read outside the frame).
  Detector detector(DetectorParams{});
  const Frame frame = Checker(300, 220, 40);
  const Detection full = detector.Detect(frame.view());
  ASSERT_TRUE(full.found());
  const double nan = std::nan(""), inf = HUGE_VAL;
  constexpr int kMax = std::numeric_limits<int>::max(), kMin = std::numeric_limits<int>::min();
  const struct {
    double uh, vh;
    int su;  // su_px is a whole number of columns
  } bad[] = {{nan, 220, 40}, {300, nan, 40},   {inf, 220, 40},   {300, -inf, 40},   {3e9, 220, 40},
             {-1, 220, 40},  {640, 220, 40},   {300, 480, 40},   {-3e9, -3e9, 40},  {300, 220, -5},
             {300, 220, 0},  {300, 220, kMax}, {300, 220, kMin}, {1e300, 220, kMax}};
  for (const auto& b : bad) {
    Detection previous = full;
    previous.uh_px = b.uh;
    previous.vh_px = b.vh;
    previous.su_px = b.su;
    const Detection d = detector.DetectTracked(frame.view(), previous);
    ASSERT_TRUE(d.found()) << b.uh << " " << b.vh << " " << b.su;
    EXPECT_FALSE(d.tracked) << b.uh << " " << b.vh << " " << b.su;
    EXPECT_EQ(d.uh_px, full.uh_px);
    EXPECT_EQ(d.su_px, full.su_px);
  }
}

TEST(Detector, NoHeapAllocationPerFrame) {
  std::mt19937 rng(7);
  Frame noisy = Checker(320, 240, 50, 0.1);
  for (auto& byte : noisy.rgb)
    byte = static_cast<std::uint8_t>(
        std::clamp<int>(byte + static_cast<int>(rng() % 21) - 10, 0, 255));
  for (DetectorImpl impl : {DetectorImpl::kReference, DetectorImpl::kFast}) {
    Detector detector(DetectorParams{}, impl);
    Detection last = detector.Detect(noisy.view());
    ASSERT_TRUE(last.found());
    const long before = g_allocations.load();
    for (int i = 0; i < 20; ++i) {
      last = detector.DetectTracked(noisy.view(), last);
      last = detector.Detect(noisy.view());
      detector.Detect(Frame{}.view().Crop(0, 0, 320, 240));
    }
    // Frame{} itself allocates its buffer: count only what Detect does by subtracting.
    const long frames_built = 20;
    EXPECT_EQ(g_allocations.load() - before, frames_built) << "impl " << static_cast<int>(impl);
  }
}

}  // namespace
}  // namespace mdock::vision
