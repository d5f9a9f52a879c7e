// Fitting a colour model (ColourRule) to the red and green of a user's own benchmark: from
// pixels sampled inside its red and green blocks and on the plate around them.
#pragma once

#include <string>
#include <vector>

#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/image_view.hpp"
#include "mdock/vision/white_balance.hpp"

namespace mdock::vision {

// Pixels of benchmarks as imaged: inside the red blocks, inside the green blocks, and on
// the plate (white or grey card or paint) next to them, which must stay unclassified.
struct ColourSamples {
  std::vector<Rgb> red, green, plate;
};

struct ColourFitOptions {
  // Fraction of each block's samples the fitted rule classifies as its colour, at least
  // (where the plate allows it).
  double coverage = 0.995;
  // Fraction of plate samples that may pass each ratio, at most: the plate's own colour
  // under the light bounds every ratio from below.
  double plate_pass = 0.01;
  // No ratio below this, whatever the samples: near 1 the test no longer tells a colour
  // from grey under a slight cast.
  double min_ratio = 1.1;
  // No minimum intensity below this: darker pixels are mostly noise.
  int min_intensity_floor = 12;

  std::vector<std::string> Validate() const;
};

struct ColourFit {
  ColourRule rule;
  // Of the samples, the fraction the fitted rule classifies as red (red block), green
  // (green block) and as either (plate).
  double red_coverage = 0, green_coverage = 0, plate_classified = 0;
  // Each ratio: "margin" (midway between the plate's bound and the blocks' dim end),
  // "plate" (the plate's bound: the blocks reach below it) or "floor" (min_ratio); each
  // names what limits the model.
  std::string red_over_green_by, red_over_blue_by, green_over_red_by, green_over_blue_by;
};

// Each ratio midway (geometrically) between the plate's bound (all but plate_pass of the
// plate's samples below it) and the blocks' dim end (the ratio all but (1 - coverage) / 3
// of a block's samples exceed), never below the plate's bound or min_ratio, then lowered
// while the rule classifies less than `coverage` of a block; each minimum intensity half
// the blocks' dim end. Every ratio a multiple of 1/32 in [min_ratio, 4]. Needs at least one sample
// of each block and of the plate; throws std::invalid_argument otherwise or on bad options.
ColourFit FitColourRule(const ColourSamples& samples, const ColourFitOptions& options = {});

// Where the benchmark's plate lies in an image: plate coordinates (x right, y down, the
// checker [-1, 1]^2 centred on Ih, H_GS the segment y = 0; red blocks x y > 0) to pixels,
// as a homography (row-major; point = H (x, y, 1), divided by its third coordinate).
struct PlateToImage {
  double h[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  PointPx operator()(double x, double y) const;
};

// The plate as a found detection sees it: H_GS through Ih with slope kh spanning su, the
// vertical border with slope kv (du/dv), the checker's height taken equal to its width
// (a benchmark's blocks need not be square: the samples keep clear of the blocks' edges).
PlateToImage PlateFromDetection(double uh_px, double vh_px, double su_px, double kh, double kv);

// Appends the pixels inside each block (plate |x|, |y| in [0.3, 0.7]) and on the plate to
// the left and right of the checker (|x| in [1.1, 1.25], |y| <= 0.5) to `out`, on a grid
// of about one sample a pixel; points outside the image are skipped. Decodes any format;
// each pixel as the white balance `wb` corrects it (the detector's rule is fitted on
// corrected channels when it adapts to the light).
void SampleBenchmarkColours(const ImageView& image, const PlateToImage& plate,
                            const WhiteBalance& wb, ColourSamples* out);

// The fraction of `pixels` that `rule` classifies as `colour`.
double FractionClassified(const std::vector<Rgb>& pixels, const ColourRule& rule,
                          MainComponent colour);

}  // namespace mdock::vision
