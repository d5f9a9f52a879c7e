// Synthetic camera frames of the red/green benchmark with exact ground truth, for tests,
// benchmarks and examples. OpenCV; not part of the core.
#pragma once

#include <cstdint>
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

const char* ToString(Decoy decoy);

struct SceneSpec {
  int width_px = 640;
  int height_px = 480;
  bool with_benchmark = true;  // false: background (and distractors) only
  Decoy decoy = Decoy::kNone;  // drawn instead of the benchmark when not kNone
  // The benchmark plate: a square 2x2 checker (red TL, green TR, green BL, red BR), placed
  // by a homography built from these: centre of the checker (Ih) in the image, its width
  // in pixels, in-plane roll, and out-of-plane yaw and pitch (perspective).
  double centre_u_px = 320;
  double centre_v_px = 240;
  double width_px = 120;
  double roll_rad = 0;
  double yaw_rad = 0;
  double pitch_rad = 0;
  // Photometry and degradations.
  double gain = 1.0;                // light gain on all channels
  double cast_r = 1.0, cast_g = 1.0, cast_b = 1.0;  // per-channel colour cast
  double blur_sigma_px = 0.0;
  double noise_sigma = 0.0;         // additive Gaussian, in 8-bit units
  int jpeg_quality = 0;             // 0: none; else re-encode through JPEG at this quality
  int background = 0;               // background style index (textured floor, wall, clutter...)
  int num_distractors = 0;          // red and green objects in the background, not the benchmark
  std::uint64_t seed = 1;           // everything random in the frame derives from this
};

struct GroundTruth {
  bool present = false;  // the benchmark is in the frame (not a decoy or background only)
  // Ih and H_GS in pixel-index coordinates (pixel (u, v) centred at (u, v)).
  double uh_px = 0, vh_px = 0;
  double kh = 0;         // slope dv/du of the imaged H_GS at Ih
  double su_px = 0;      // horizontal extent of the imaged H_GS
  cv::Matx33d plate_to_image;  // homography from plate coordinates to the image
};

struct SyntheticFrame {
  cv::Mat bgr;  // CV_8UC3
  GroundTruth truth;
  SceneSpec spec;
};

SyntheticFrame RenderScene(const SceneSpec& spec);

// A reproducible corpus of specs: fair positives (benchmark wide enough and fully in
// view, under the full range of degradations), frames without the benchmark, and decoys.
struct CorpusOptions {
  int positives = 300;
  int negatives = 40;
  int decoys = 60;
  double min_width_px = 24;
  double max_width_px = 300;
  std::uint64_t seed = 2024;
};
std::vector<SceneSpec> MakeCorpus(const CorpusOptions& options);

}  // namespace mdock::synth
