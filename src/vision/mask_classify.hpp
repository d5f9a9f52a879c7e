// Private: classifying a frame into red and green bit masks, per instruction set.
#pragma once

#include <cstdint>

#include "mdock/vision/colour_rule.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

// Writes bit (u & 63) of word u >> 6 of red_row / green_row for u in [0, width);
// bits at and past width are zero. Every kernel gives exactly ClassifyPixel's answer.
using ClassifyRowFn = void (*)(const std::uint8_t* row, int width_px, PixelFormat format,
                               const ColourRule& rule, std::uint64_t* red_row,
                               std::uint64_t* green_row);

void ClassifyRowScalar(const std::uint8_t* row, int width_px, PixelFormat format,
                       const ColourRule& rule, std::uint64_t* red_row, std::uint64_t* green_row);

}  // namespace mdock::vision
