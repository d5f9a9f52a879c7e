// Wrapping an OpenCV image as a core ImageView (no copy).
#pragma once

#include <opencv2/core.hpp>

#include "mdock/vision/image_view.hpp"

namespace mdock::io {

// A view of an 8-bit, 3-channel BGR cv::Mat (OpenCV's default); the Mat must outlive it.
// Returns an empty view (Check() fails) for any other type.
inline vision::ImageView ViewOfBgrMat(const cv::Mat& bgr) {
  vision::ImageView view;
  if (bgr.empty() || bgr.type() != CV_8UC3) return view;
  view.data = bgr.data;
  view.width_px = bgr.cols;
  view.height_px = bgr.rows;
  view.stride_bytes = static_cast<std::ptrdiff_t>(bgr.step[0]);
  view.format = vision::PixelFormat::kBgr888;
  return view;
}

// Any view's pixels decoded into a BGR cv::Mat (vision::DecodePixel, the detector's own
// reading of each format), for overlays of raw frames.
inline cv::Mat BgrMatOfView(const vision::ImageView& view) {
  cv::Mat bgr(view.height_px, view.width_px, CV_8UC3);
  for (int v = 0; v < view.height_px; ++v) {
    auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < view.width_px; ++u) {
      const vision::Rgb c = vision::DecodePixel(view, u, v);
      row[u] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  return bgr;
}

}  // namespace mdock::io
