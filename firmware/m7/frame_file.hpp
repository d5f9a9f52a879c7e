// A frame file on the host (semihosting) streamed into the detector a row at a time, each
// row read straight into its band as a camera's DMA would write it.
#pragma once

#include <cstdint>

#include "mdock/vision/detection.hpp"
#include "mdock/vision/streaming_detector.hpp"

namespace mdock::firmware {

// The frame's detection; *ticks grows by the detector's own SysTick ticks (not the
// reads). A file that cannot be read, or is not one frame of the detector's size and
// format, ends the firmware with one line naming it (exit 2).
vision::Detection StreamFrameFile(const char* path, vision::StreamingDetector& detector,
                                  std::uint64_t* ticks);

}  // namespace mdock::firmware
