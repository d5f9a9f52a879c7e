#include "mdock/synth/frame_formats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mdock::synth {

namespace {

void CheckBgr(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.empty()) {
    throw std::invalid_argument("expected a non-empty CV_8UC3 BGR frame");
  }
}

std::uint8_t Clamp8(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
}

}  // namespace

std::vector<std::uint8_t> ToRgb888(const cv::Mat& bgr) {
  CheckBgr(bgr);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bgr.cols) * bgr.rows * 3);
  std::uint8_t* d = out.data();
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      *d++ = row[u][2];
      *d++ = row[u][1];
      *d++ = row[u][0];
    }
  }
  return out;
}

std::vector<std::uint8_t> ToRgb565(const cv::Mat& bgr) {
  CheckBgr(bgr);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bgr.cols) * bgr.rows * 2);
  std::uint8_t* d = out.data();
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      const int r5 = (row[u][2] * 31 + 127) / 255;
      const int g6 = (row[u][1] * 63 + 127) / 255;
      const int b5 = (row[u][0] * 31 + 127) / 255;
      const int x = (r5 << 11) | (g6 << 5) | b5;
      *d++ = static_cast<std::uint8_t>(x & 0xff);
      *d++ = static_cast<std::uint8_t>(x >> 8);
    }
  }
  return out;
}

std::vector<std::uint8_t> ToYuyv(const cv::Mat& bgr) {
  CheckBgr(bgr);
  if (bgr.cols % 2 != 0) throw std::invalid_argument("YUYV needs an even width");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bgr.cols) * bgr.rows * 2);
  std::uint8_t* d = out.data();
  auto luma = [](double r, double g, double b) {
    return 16.0 + (65.738 * r + 129.057 * g + 25.064 * b) / 256.0;
  };
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < bgr.cols; u += 2) {
      const double r0 = row[u][2], g0 = row[u][1], b0 = row[u][0];
      const double r1 = row[u + 1][2], g1 = row[u + 1][1], b1 = row[u + 1][0];
      const double r = 0.5 * (r0 + r1), g = 0.5 * (g0 + g1), b = 0.5 * (b0 + b1);
      *d++ = Clamp8(luma(r0, g0, b0));
      *d++ = Clamp8(128.0 + (-37.945 * r - 74.494 * g + 112.439 * b) / 256.0);
      *d++ = Clamp8(luma(r1, g1, b1));
      *d++ = Clamp8(128.0 + (112.439 * r - 94.154 * g - 18.285 * b) / 256.0);
    }
  }
  return out;
}

}  // namespace mdock::synth
