// Synthetic camera frames of the red/green benchmark with exact ground truth, for tests,
// benchmarks and examples. OpenCV; not part of the core.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace mdock::synth {

// Patterns that are not the benchmark but share its colours.
enum class Decoy : std::uint8_t {
  kNone,
  kSwappedChecker,     // green top-left, red top-right, ...
  kHalvesLeftRight,    // red left half, green right half
  kHalvesTopBottom,    // red top half, green bottom half
  kStripesVertical,    // alternating red/green vertical stripes
  kStripesHorizontal,  // alternating red/green horizontal stripes
};
inline constexpr int kNumDecoyKinds = 5;  // the kinds after kNone

const char* ToString(Decoy decoy);

// Background styles (SceneSpec::background, taken modulo kNumBackgrounds).
enum class Background : std::uint8_t {
  kFloor,    // textured floor: planks or tiles with grain
  kWall,     // wall with a light gradient, a baseboard and a few fixtures
  kClutter,  // random clutter of muted shapes
  kRoom,     // floor below a horizon, wall above, with a soft shadow
};
inline constexpr int kNumBackgrounds = 4;

const char* ToString(Background background);

// Plate coordinates: x to the right, y down, the checker spanning [-1, 1] x [-1, 1] with its
// centre (Ih) at the origin; H_GS is the segment y = 0, -1 <= x <= 1. The plate (white or
// light grey) extends to +-kPlateHalfSize.
inline constexpr double kPlateHalfSize = 1.4;

struct SceneSpec {
  int width_px = 640;
  int height_px = 480;
  bool with_benchmark = true;  // false: background (and distractors) only
  Decoy decoy = Decoy::kNone;  // drawn instead of the benchmark when not kNone (and
                               // with_benchmark is true)
  // The benchmark plate: a square 2x2 checker (red TL, green TR, green BL, red BR), placed
  // by a homography built from these: centre of the checker (Ih) in the image, its width
  // in pixels, in-plane roll, and out-of-plane yaw and pitch (perspective).
  //
  // A virtual pinhole camera (focal length focal_px, principal point at the image centre)
  // looks at the plate. The plate centre lies on the ray through (centre_u_px, centre_v_px)
  // at the depth where a plate parallel to the image plane has a checker checker_width_px
  // wide.
  // The plate is then turned by R = Rz(roll) Rx(pitch) Ry(yaw) about its centre: yaw about
  // its vertical axis (the station turning), pitch about its horizontal axis (the camera
  // tilting), roll about the optical axis.
  double centre_u_px = 320;
  double centre_v_px = 240;
  double checker_width_px = 120;  // the checker's width in the image when fronto-parallel
  double roll_rad = 0;
  double yaw_rad = 0;
  double pitch_rad = 0;
  double focal_px = 0;  // 0: the image width (a field of view of about 53 degrees)
  // Photometry and degradations.
  double gain = 1.0;                                // light gain on all channels
  double cast_r = 1.0, cast_g = 1.0, cast_b = 1.0;  // per-channel colour cast
  double blur_sigma_px = 0.0;
  double noise_sigma = 0.0;  // additive Gaussian, in 8-bit units
  int jpeg_quality = 0;      // 0: none; else re-encode through JPEG at this quality
  int background = 0;        // background style index (see Background)
  int num_distractors = 0;   // red and green objects in the background, not the benchmark
  std::uint64_t seed = 1;    // everything random in the frame derives from this
};

struct GroundTruth {
  bool present = false;  // the benchmark is in the frame (not a decoy or background only)
  // Ih and H_GS in pixel-index coordinates (pixel (u, v) centred at (u, v)).
  double uh_px = 0, vh_px = 0;
  double kh = 0;               // slope dv/du of the imaged H_GS at Ih
  double kv = 0;               // slope du/dv of the imaged vertical border (x = 0) at Ih
  double su_px = 0;            // horizontal extent of the imaged H_GS
  cv::Matx33d plate_to_image;  // homography from plate coordinates to the image
  // The shortest of the four imaged half-borders from Ih (to the left and right ends of
  // H_GS, to the top and bottom ends of the vertical border), in pixels: about the size
  // of the smallest block as the candidate check sees it.
  double min_half_border_px = 0;
  // The whole plate (not only the checker) lies inside the frame, this far from its edges.
  double plate_margin_px = 0;  // negative when the plate is cut by the frame
  // How far the imaged borders turn from the image axes at Ih: the larger of the angle of
  // H_GS from the horizontal and of the vertical border from the vertical. The four-pixel
  // check with axis-aligned offsets o passes at most about o^2 (cos t - sin t)^2 pixels at
  // tilt t (32 of 64 at 15 degrees, 15 at 25 degrees, none at 45).
  double max_border_tilt_rad = 0;
};

struct SyntheticFrame {
  cv::Mat bgr;  // CV_8UC3
  GroundTruth truth;
  SceneSpec spec;
};

// The plate-to-image homography of a spec (see SceneSpec), pixel-index coordinates.
cv::Matx33d PlateToImage(const SceneSpec& spec);

// The image of plate point (x, y) under homography h.
cv::Point2d ProjectPlatePoint(const cv::Matx33d& h, double x, double y);

// Ground truth from the spec's homography alone (no rendering).
GroundTruth ComputeGroundTruth(const SceneSpec& spec);

SyntheticFrame RenderScene(const SceneSpec& spec);

// One line describing a spec, for logs of failing cases.
std::string Describe(const SceneSpec& spec);

// A reproducible corpus of specs: fair positives (benchmark wide enough and fully in
// view, under the full range of degradations), frames without the benchmark, and decoys.
//
// Fair positive: checker width (in the image, fronto-parallel; log-uniform) in
// [min_width_px, max_width_px], |roll| <= max_roll_deg, |yaw| <= max_yaw_deg,
// |pitch| <= max_pitch_deg (uniform), the whole plate inside the frame at least 4 px from
// its edges, every imaged half-border at least min_half_border_px long (blocks larger than
// the 8 px check offset) and, when set, border tilt <= max_border_tilt_deg; poses that
// break these are redrawn. Then gain 0.6..1.3, cast 0.85..1.15 per channel, blur sigma
// 0..1 px, noise sigma 0..6, JPEG quality 60..95 (none for about a third), 0..6
// distractors, every background style. Negatives: no plate, 2..8 distractors. Decoys: a
// fair positive's pose and degradations with each Decoy kind in turn on the plate.
struct CorpusOptions {
  int positives = 300;
  int negatives = 40;
  int decoys = 60;
  double min_width_px = 24;
  double max_width_px = 300;
  double max_roll_deg = 25;
  double max_yaw_deg = 50;
  double max_pitch_deg = 25;
  double min_half_border_px = 9;
  // Optional limit on GroundTruth::max_border_tilt_rad (roll, and yaw with pitch, turn
  // the imaged borders); 90 leaves it off.
  double max_border_tilt_deg = 90;
  bool vary_frame_size = true;  // mostly 640x480, some 320x240 and 800x600
  std::uint64_t seed = 2024;
};
// Positives first, then negatives, then decoys.
std::vector<SceneSpec> MakeCorpus(const CorpusOptions& options);

// A fair positive drawn from the options' ranges with the given generator state; used by
// MakeCorpus, exposed for benchmarks that want more frames of the same kind.
SceneSpec MakeFairPositive(const CorpusOptions& options, std::uint64_t seed);

}  // namespace mdock::synth
