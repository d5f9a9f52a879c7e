// Per-frame adaptation to the light: the frame's white balance, estimated from its
// near-grey pixels, folded into the colour rule's ratios.
#pragma once

#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

// Gains that make the frame's greys grey: R and B are multiplied by gain_r and gain_b
// (G by 1). 1 and 1: none (too few grey pixels, or adaptation off).
struct WhiteBalance {
  double gain_r = 1.0;
  double gain_b = 1.0;
  int samples = 0;  // the pixels the estimate rests on
};

// Grey world on a grid of every step_px-th pixel of every step_px-th row, over the pixels
// neither dark nor saturated (max channel in [24, 245]) and near grey (min >= 0.8 max): on
// the real-world corpus it takes the plate's median cast from 3.7 % to 2.8 % (a mean over
// all pixels made it 5.8 %: photos have colours of their own).
// Each gain is bounded to [1 / max_gain, max_gain]; fewer than 32 pixels: no correction.
// Deterministic integer sums, so every implementation that asks gets the same gains.
WhiteBalance EstimateWhiteBalance(const ImageView& image, int step_px, double max_gain);

// The rule on the corrected channels (r gain_r, g, b gain_b) as a rule on the raw ones:
// each ratio and red's minimum scaled by the gains, rounded to 1/32. A ratio never falls
// below min(its own, floor_ratio), so a wrong estimate cannot make a colour of a grey.
ColourRule AdaptColourRule(const ColourRule& rule, const WhiteBalance& wb, double floor_ratio);

// A pixel as the corrected channels see it (each rounded and clamped to [0, 255]).
Rgb ApplyWhiteBalance(const Rgb& c, const WhiteBalance& wb);

}  // namespace mdock::vision
