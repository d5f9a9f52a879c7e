// Filling convex polygons with exact area coverage (private to the camera renderer).
//
// Each pixel (u, v) is the square [u - 0.5, u + 0.5] x [v - 0.5, v + 0.5] (pixel-index
// coordinates, as the detector's). A pixel a polygon covers by a fraction c of its area
// becomes c colour + (1 - c) old: edges are anti-aliased without bias, so a border drawn
// between two colours lies exactly where the geometry puts it (cv::fillConvexPoly with
// LINE_AA strokes the outline with a one-pixel line instead, which bleeds outward).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace mdock::sim::detail {

struct Vertex2 {
  double u_px = 0.0;
  double v_px = 0.0;
};

// A colour ready to write: B, G, R in 0..255.
struct ColourBgr {
  float b = 0.0f, g = 0.0f, r = 0.0f;
};

class CoverageRaster {
 public:
  // Working memory for images up to this width (grows on demand otherwise).
  explicit CoverageRaster(int max_width_px = 0);

  // Fills the convex polygon (either orientation, any position: it is clipped to the
  // image here) into `bgr` (CV_8UC3). Degenerate polygons draw nothing.
  void FillConvex(const Vertex2* vertices, int count, const ColourBgr& colour, cv::Mat& bgr);

 private:
  struct Span {
    double x_top, x_bottom, dy;
  };
  void EnsureWidth(int width_px);

  std::vector<Vertex2> clip_a_, clip_b_;
  std::vector<float> cover_left_, cover_right_;  // per-column integrals of each chain
  std::vector<std::uint8_t> solid_row_;          // the colour repeated, for interior runs
  std::vector<Span> spans_;
};

}  // namespace mdock::sim::detail
