// Private: the plate's texture warped onto a frame, shared by the synthetic scenes
// (benchmark_scene.cpp, 8-bit sRGB) and the real-world scenes (real_world.cpp, linear light).
#pragma once

#include <opencv2/core.hpp>

#include "mdock/synth/benchmark_scene.hpp"

namespace mdock::synth::detail {

// The colour pattern of the plate at plate point (x, y): 0 plate (also outside the
// checker), 1 red, 2 green.
int PlatePatternAt(Decoy decoy, double x, double y);

// Texels per plate unit for a plate imaged by plate_to_image: a multiple of 10 so that every
// pattern edge (x, y in {-1, -0.5, 0, 0.5, 1}) and the plate's rim fall on texel boundaries,
// and at least about one texel per image pixel. The texture is n x n texels with
// n = round(2 kPlateHalfSize rho); texel i covers plate x in [-m + i / rho, -m + (i + 1) / rho].
int PlateTexelsPerUnit(const cv::Matx33d& plate_to_image);

// Draws the texture (any type of the frame's) onto the frame: point-sampled (INTER_NEAREST)
// by warpPerspective onto a supersampled canvas, then box-filtered down (INTER_AREA), so
// every edge pixel holds its exact coverage. Nothing when the plate misses the frame.
void WarpPlateTexture(cv::Mat& frame, const cv::Mat& texture, int rho,
                      const cv::Matx33d& plate_to_image);

}  // namespace mdock::synth::detail
