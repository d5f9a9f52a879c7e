// What a user would write with OpenCV to find the red/green crossing: HSV thresholds,
// morphology, contours, the two largest red and green blobs, and the point where they meet.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace mdock::bench {

struct HsvCrossing {
  bool found = false;
  cv::Point2d point;  // pixel-index coordinates (pixel (u, v) centred at (u, v))
  int red_blobs = 0, green_blobs = 0;
};

// Keeps its buffers between calls, as a careful user would.
class OpenCvHsvBaseline {
 public:
  HsvCrossing Find(const cv::Mat& bgr);

 private:
  cv::Mat hsv_, red_lo_, red_hi_, red_, green_, kernel_;
  std::vector<std::vector<cv::Point>> red_contours_, green_contours_;
};

}  // namespace mdock::bench
