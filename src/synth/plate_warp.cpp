#include "plate_warp.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace mdock::synth::detail {

int PlatePatternAt(Decoy decoy, double x, double y) {
  if (!(std::fabs(x) < 1 && std::fabs(y) < 1)) return 0;
  const bool left = x < 0, top = y < 0;
  switch (decoy) {
    case Decoy::kNone: return (left == top) ? 1 : 2;
    case Decoy::kSwappedChecker: return (left == top) ? 2 : 1;
    case Decoy::kHalvesLeftRight: return left ? 1 : 2;
    case Decoy::kHalvesTopBottom: return top ? 1 : 2;
    case Decoy::kStripesVertical:
      return (static_cast<int>(std::floor(2 * (x + 1))) % 2 == 0) ? 1 : 2;
    case Decoy::kStripesHorizontal:
      return (static_cast<int>(std::floor(2 * (y + 1))) % 2 == 0) ? 1 : 2;
  }
  return 0;
}

namespace {

std::array<cv::Point2d, 4> PlateCorners(const cv::Matx33d& plate_to_image) {
  std::array<cv::Point2d, 4> corners;
  for (int i = 0; i < 4; ++i) {
    const double x = (i == 1 || i == 2) ? kPlateHalfSize : -kPlateHalfSize;
    const double y = (i >= 2) ? kPlateHalfSize : -kPlateHalfSize;
    corners[i] = ProjectPlatePoint(plate_to_image, x, y);
  }
  return corners;
}

}  // namespace

int PlateTexelsPerUnit(const cv::Matx33d& plate_to_image) {
  const std::array<cv::Point2d, 4> corners = PlateCorners(plate_to_image);
  double max_edge = 0;
  for (int i = 0; i < 4; ++i)
    max_edge = std::max(max_edge, cv::norm(corners[i] - corners[(i + 1) % 4]));
  const double px_per_unit = max_edge / (2 * kPlateHalfSize);
  return std::clamp(10 * static_cast<int>(std::ceil(px_per_unit / 10.0)), 20, 400);
}

void WarpPlateTexture(cv::Mat& frame, const cv::Mat& texture, int rho,
                      const cv::Matx33d& plate_to_image) {
  // The region of the frame the plate covers.
  const std::array<cv::Point2d, 4> corners = PlateCorners(plate_to_image);
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
  for (const cv::Point2d& c : corners) {
    u_lo = std::min(u_lo, c.x);
    u_hi = std::max(u_hi, c.x);
    v_lo = std::min(v_lo, c.y);
    v_hi = std::max(v_hi, c.y);
  }
  const int u0 = std::max(0, static_cast<int>(std::floor(u_lo)) - 1);
  const int v0 = std::max(0, static_cast<int>(std::floor(v_lo)) - 1);
  const int u1 = std::min(frame.cols, static_cast<int>(std::ceil(u_hi)) + 2);
  const int v1 = std::min(frame.rows, static_cast<int>(std::ceil(v_hi)) + 2);
  if (u1 <= u0 || v1 <= v0) return;

  // plate -> texel index: i = rho (x + m) - 0.5.
  const double rm = rho * kPlateHalfSize - 0.5;
  const cv::Matx33d plate_to_texel(rho, 0, rm, 0, rho, rm, 0, 0, 1);

  // Supersampling factor: more for small plates, where each edge pixel matters most.
  const int roi_w = u1 - u0, roi_h = v1 - v0;
  const int s = std::clamp(static_cast<int>(1600 / std::max(roi_w, roi_h)), 4, 8);
  // Image pixel (u, v) covers sub-pixels s (u - u0) .. s (u - u0) + s - 1, whose mean
  // centre is s (u - u0) + (s - 1) / 2.
  const cv::Matx33d image_to_canvas(s, 0, -s * u0 + 0.5 * (s - 1), 0, s, -s * v0 + 0.5 * (s - 1), 0,
                                    0, 1);
  const cv::Matx33d texel_to_canvas = image_to_canvas * plate_to_image * plate_to_texel.inv();

  const cv::Rect roi(u0, v0, roi_w, roi_h);
  cv::Mat canvas;
  cv::resize(frame(roi), canvas, cv::Size(roi_w * s, roi_h * s), 0, 0, cv::INTER_NEAREST);
  cv::warpPerspective(texture, canvas, cv::Mat(texel_to_canvas), canvas.size(), cv::INTER_NEAREST,
                      cv::BORDER_TRANSPARENT);
  cv::Mat small;
  cv::resize(canvas, small, roi.size(), 0, 0, cv::INTER_AREA);
  small.copyTo(frame(roi));
}

}  // namespace mdock::synth::detail
