// Real-world frames of the benchmark, with exact ground truth: the plate, painted in real
// paints' colours (data/real_world/paints.csv), pasted into real photographs
// (data/real_world/backgrounds.csv: Debian packages' sample images and wallpapers), lit
// unevenly by an illuminant the camera's white balance misjudges, and seen through a small
// CMOS camera's vignetting, shot and read noise, sRGB encoding and JPEG. For issue #13:
// the synthetic corpus (benchmark_scene.hpp) has muted backgrounds and near-ideal printed
// colours, which the detector passes and real scenes do not.
//
// The camera model works in linear light: a photo's sRGB pixels are decoded to linear
// values (taken as the scene's radiance with the photo's own exposure and white balance),
// a paint's sRGB colour decoded likewise is its reflectance, which the light on the plate
// multiplies. The whole frame is then turned by the white-balance error, exposure and
// vignetting, noised (Poisson-like shot noise, variance proportional to the signal, plus
// Gaussian read noise), clipped at full scale and encoded to 8-bit sRGB.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/synth/benchmark_scene.hpp"

namespace mdock::synth {

struct Paint {
  std::string id;             // e.g. "ral-6005"
  bool red = true;            // false: green
  bool reference = false;     // the synthetic corpus's printed colour, not a real paint
  std::array<int, 3> srgb{};  // 8-bit sRGB R, G, B as published
  std::string name;
  std::string source;
};

struct BackgroundPhoto {
  std::string path;
  std::string package;  // the Debian package that installs it
  std::string scene;
  cv::Mat bgr;  // decoded, at most kMaxPhotoSidePx on its long side
};

// Photos are kept at most this large (a camera frame is at most 800 px wide here, and a
// crop is at least a third of the photo's short side).
inline constexpr int kMaxPhotoSidePx = 1600;

struct RealWorldLibrary {
  std::vector<Paint> reds, greens;
  std::vector<BackgroundPhoto> photos;
};

// Reads the paint table (CSV, '#' comments, a header line "id,family,kind,r,g,b,name,
// source"). False with a one-line *error naming the file, the line and the field.
bool LoadPaints(const std::string& csv_path, RealWorldLibrary* library, std::string* error);

// Reads the background list (CSV "path,package,scene") and decodes every photo. A photo
// whose directory is missing gives an error naming the directory and the package that
// installs it (tools/install-deps.sh); one that does not decode, its file.
bool LoadBackgrounds(const std::string& csv_path, RealWorldLibrary* library, std::string* error);

// One real-world frame. The geometry, frame size, decoy, blur, JPEG quality and seed are
// those of `scene` (SceneSpec); its gain, cast, noise, background and distractors are unused.
struct RealWorldSpec {
  SceneSpec scene;
  // Background: a crop of photo `photo` with the frame's aspect, crop_scale of the largest
  // such crop (0 < crop_scale <= 1), its top-left at crop_u, crop_v (fractions of the
  // free room), mirrored left-right when flip.
  int photo = 0;
  double crop_scale = 1, crop_u = 0, crop_v = 0;
  bool flip = false;
  // The plate's paints (indices into the library's reds and greens) and its white.
  int red = 0, green = 0;
  double plate_reflectance = 0.8;  // linear, grey
  // Paint variation (batch, gloss, angle): a factor per channel on each paint's reflectance.
  std::array<double, 3> red_jitter{1, 1, 1}, green_jitter{1, 1, 1};
  // Light on the plate relative to the light the photo was exposed for.
  double plate_light = 1;
  // Uneven light across the plate, in plate coordinates: a linear fall-off to
  // 1 - gradient_depth across the plate in direction gradient_angle_rad, and a soft shadow
  // edge (depth shadow_depth, width shadow_softness plate units) along the line at
  // signed distance shadow_offset from the plate centre, normal at shadow_angle_rad.
  double gradient_depth = 0, gradient_angle_rad = 0;
  double shadow_depth = 0, shadow_angle_rad = 0, shadow_offset = 0, shadow_softness = 0.2;
  // Illuminant and white balance: the scene lit at illuminant_k (correlated colour
  // temperature, K), the camera balancing for white_balance_k, with a green-magenta tint
  // error (a factor on G, 1 = none). The frame's R, G, B are multiplied by
  // rgb(illuminant_k) / rgb(white_balance_k) (normalised to G) and tint.
  double illuminant_k = 6504, white_balance_k = 6504, tint = 1;
  double exposure = 1;        // on the whole frame
  double vignette = 0;        // light lost at the frame corners (cos^4-like fall-off)
  double full_well_e = 4000;  // electrons at full scale: shot noise sigma = sqrt(e)
  double read_noise_e = 4;    // Gaussian read noise, electrons
};

// The relative linear sRGB (G = 1) of a black body at cct_k (Kang et al. 2002's CIE xy
// fit of the Planckian locus, 1667..25000 K), divided by that of 6504 K so that daylight is
// (1, 1, 1).
std::array<double, 3> IlluminantRgb(double cct_k);

// The corpus: real-photo positives (the benchmark in a pair of paints drawn from the
// library, reference_fraction of them the reference pair), negatives (photos alone, each
// photo in turn) and decoys (each Decoy kind in turn), all under the full camera model.
struct RealWorldOptions {
  int positives = 2000;
  int negatives = 330;
  int decoys = 100;
  // Positives and decoys: checker width log-uniform in [min_width_px, max_width_px]
  // (fronto-parallel), |roll| <= max_roll_deg, |yaw| <= max_yaw_deg, |pitch| <=
  // max_pitch_deg, the plate inside the frame, su >= min_su_px and border tilt <=
  // max_border_tilt_deg (redrawn otherwise).
  double min_width_px = 10;
  double max_width_px = 300;
  double max_roll_deg = 45;
  double max_yaw_deg = 50;
  double max_pitch_deg = 25;
  double min_su_px = 10;
  double max_border_tilt_deg = 45;
  double reference_fraction = 1.0 / 6.0;  // positives and decoys in the reference pair
  std::uint64_t seed = 2026;
};

// Positives first, then negatives, then decoys.
std::vector<RealWorldSpec> MakeRealWorldCorpus(const RealWorldOptions& options,
                                               const RealWorldLibrary& library);

SyntheticFrame RenderRealWorld(const RealWorldSpec& spec, const RealWorldLibrary& library);

// One line describing a spec, for logs of failing cases.
std::string Describe(const RealWorldSpec& spec, const RealWorldLibrary& library);

// 1 - darkest / brightest light over the checker (the gradient and the shadow together;
// sampled on a grid of plate points): 0 for even light.
double LightUnevenness(const RealWorldSpec& spec);

// The colour cast the white-balance error leaves: |ln((R/G) / (B/G))| of the frame's
// channel factors (0: none).
double WhiteBalanceCast(const RealWorldSpec& spec);

}  // namespace mdock::synth
