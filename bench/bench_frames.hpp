// The frame sets every benchmark of mdock_bench runs over, built once per process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/synth/benchmark_scene.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::bench {

inline constexpr int kFrameWidth = 640;
inline constexpr int kFrameHeight = 480;

// One synthetic 640x480 BGR frame with the benchmark (or without it) and its truth.
struct BenchFrame {
  cv::Mat bgr;  // CV_8UC3, continuous, 64-byte aligned (cv::Mat's allocator)
  synth::SceneSpec spec;
  synth::GroundTruth truth;
  vision::ImageView view;  // kBgr888 over bgr
  std::size_t bytes() const { return bgr.total() * bgr.elemSize(); }
};

// The benchmark frames: widths from about 20 to 300 px at varied poses and
// degradations, then frames without the benchmark (background, decoys).
const std::vector<BenchFrame>& BenchmarkFrames();

// The AprilTag frames: 640x480 grey, a tag36h11 whose black square spans the same
// widths and poses as the benchmark frames (same count, same frames without a target).
struct TagFrame {
  cv::Mat grey;  // CV_8UC1, continuous
  bool present = false;
  int tag_id = -1;
  double centre_u_px = 0, centre_v_px = 0;  // image of the tag centre
  double width_px = 0;                      // width of the black square
};
const std::vector<TagFrame>& TagFrames();

// Total bytes of a frame set.
std::size_t TotalBytes(const std::vector<BenchFrame>& frames);
std::size_t TotalBytes(const std::vector<TagFrame>& frames);

// Evicts [data, data + bytes) from every cache level (clflush; a large buffer sweep on
// CPUs without it), so the next read of the frame comes from DRAM, as a frame the camera
// has just written by DMA would.
void FlushFromCaches(const void* data, std::size_t bytes);

// "L3 32768 KiB (sysfs)" or similar, for the summary.
std::string LastLevelCacheDescription();

// One read of every byte, OR-reduced with the widest vectors this CPU has.
std::uint64_t OrReduceBytes(const std::uint8_t* data, std::size_t bytes);
const char* OrReduceIsa();

}  // namespace mdock::bench
