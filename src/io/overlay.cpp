#include "mdock/io/overlay.hpp"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace mdock::io {

cv::Mat DrawDetectionOverlay(const cv::Mat& bgr, const vision::Detection& d,
                             const std::vector<vision::PointPx>& chosen_group,
                             const std::vector<vision::PointPx>& border_points,
                             int check_offset_px) {
  cv::Mat out = bgr.clone();
  const float half = 0.5f * static_cast<float>(check_offset_px);
  // The chosen group as black dots at its squares' centres, inside a black circle (Fig. 3).
  for (const vision::PointPx& p : chosen_group) {
    cv::circle(out, cv::Point2f(p.u + half, p.v + half), 1, cv::Scalar(0, 0, 0), cv::FILLED);
  }
  for (const vision::PointPx& p : border_points) {
    cv::circle(out, cv::Point2f(p.u, p.v), 1, cv::Scalar(255, 255, 0), cv::FILLED);
  }
  char text[160];
  if (d.found()) {
    cv::circle(out, cv::Point2d(d.uh_px, d.vh_px), check_offset_px + 4, cv::Scalar(0, 0, 0), 2);
    double min_u = d.uh_px, max_u = d.uh_px;
    for (const vision::PointPx& p : border_points) {
      min_u = std::min<double>(min_u, p.u);
      max_u = std::max<double>(max_u, p.u);
    }
    // The fitted H_GS passes through Ih's neighbourhood with slope kh.
    double mean_u = 0, mean_v = 0;
    for (const vision::PointPx& p : border_points) {
      mean_u += p.u;
      mean_v += p.v;
    }
    mean_u /= static_cast<double>(border_points.size());
    mean_v /= static_cast<double>(border_points.size());
    const cv::Point2d a(min_u, mean_v + d.kh * (min_u - mean_u));
    const cv::Point2d b(max_u, mean_v + d.kh * (max_u - mean_u));
    cv::line(out, a, b, cv::Scalar(255, 0, 255), 1, cv::LINE_AA);
    std::snprintf(text, sizeof text, "uh=%.1f su=%.1f kh=%.4f NG=%d", d.uh_px, d.su_px, d.kh, d.ng);
  } else {
    std::snprintf(text, sizeof text, "not found (%s, NG=%d)", vision::ToString(d.status), d.ng);
  }
  cv::putText(out, text, cv::Point(8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(out, text, cv::Point(8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255),
              1, cv::LINE_AA);
  return out;
}

}  // namespace mdock::io
