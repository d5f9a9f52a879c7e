// Drawing what the detector found on the frame, as Fig. 3 of the paper shows it.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "mdock/vision/detection.hpp"
#include "mdock/vision/detector.hpp"

namespace mdock::io {

// Draws the chosen candidate group (centres of its squares), the lateral border points,
// the fitted H_GS line, Ih and the feature values onto a copy of bgr.
cv::Mat DrawDetectionOverlay(const cv::Mat& bgr, const vision::Detection& d,
                             const std::vector<vision::PointPx>& chosen_group,
                             const std::vector<vision::PointPx>& border_points,
                             int check_offset_px);

}  // namespace mdock::io
