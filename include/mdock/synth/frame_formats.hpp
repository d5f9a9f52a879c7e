// Re-encodes an OpenCV BGR frame in the pixel formats a small CMOS camera delivers (those
// of mdock::vision::PixelFormat), tightly packed, for tests and benchmarks.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace mdock::synth {

// R, G, B bytes.
std::vector<std::uint8_t> ToRgb888(const cv::Mat& bgr);

// Little-endian RRRRRGGG GGGBBBBB, each channel rounded to its bits.
std::vector<std::uint8_t> ToRgb565(const cv::Mat& bgr);

// Y0 U Y1 V per pixel pair, BT.601 limited range (the inverse of the decoder's integer
// approximation), U and V from the pair's mean colour. The width must be even.
std::vector<std::uint8_t> ToYuyv(const cv::Mat& bgr);

}  // namespace mdock::synth
