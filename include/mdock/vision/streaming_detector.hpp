// The benchmark detector fed one row at a time, as a camera's DMA delivers a frame, for a
// child whose computer has no room for a frame buffer (a Cortex-M7 with a few hundred KiB
// of SRAM). It keeps a band of the last 4 b + 2 rows (b = border_offset_px) of pixels,
// the last check_offset_px + 1 rows as red and green bits, and what the border traces need
// of the rest: the runs of rows (and columns) where the lateral (vertical) border test
// passes, each with the R - G values its sub-pixel refinement reads. RGB565 classifies by
// one look-up of a 16 KiB table a pixel (in flash for the default colour rule). At the frame's end
// it groups, traces and fits exactly as Detector does, on those runs instead of pixels.
//
// It runs section 3.1's axis-aligned check at check_offset_px alone: parameters with
// rotated_check, a small or large check offset, white_balance or second_look are refused
// (StreamingParams() clears them).
// Same answer as Detector with those parameters, bit for bit, whenever capacity_exceeded
// is false (the tests compare them frame by frame); no extra latency: a frame's result is ready
// when its last row is in. Working memory is allocated once, by the constructor; nothing after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mdock/vision/detection.hpp"
#include "mdock/vision/detector_params.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

// The parameters with what the streaming detector does not run turned off: the rotated
// check, the search at the small offset and the white balance (whose frame it has not seen
// when its rows come in).
inline DetectorParams StreamingParams(DetectorParams p) {
  p.rotated_check = false;
  p.small_check_offset_px = 0;
  p.large_check_offset_px = 0;
  p.white_balance = false;
  p.check_blocks = false;
  p.subpixel_ends = false;
  p.second_look = false;
  return p;
}

// Fixed capacities of what a frame may hold; beyond them a run is dropped and the
// detection says capacity_exceeded (and may then differ from Detector's).
struct StreamingLimits {
  // Border runs kept in a frame; 0: width + height. A clean benchmark gives one
  // per column of H_GS and one per row of the vertical border; red/green clutter more.
  int max_runs = 0;
  // R - G samples kept with them; 0: max_runs x (4 border_offset_px + 2), the most a run keeps.
  int max_samples = 0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("max_runs", max_runs, util::In(0, 32767));
    a.Field("max_samples", max_samples, util::In(0, 32767));
  }
  std::vector<std::string> Validate() const { return util::ValidateFields(*this); }
};

// The limits resolved for a frame size.
struct StreamingCapacities {
  int runs = 0, samples = 0;
};

// Where the working memory goes, in bytes (what the firmware's RAM budget counts).
struct StreamingMemory {
  // Pixel rows and red/green bit rows; the pixel rows' storage holds the line fits'
  // border points at the frame's end (it is the larger of the two).
  std::size_t band = 0;
  std::size_t runs = 0;    // run records, their 9-bit samples and the per-column/row indices
  std::size_t groups = 0;  // candidate groups (max_groups)
  std::size_t total() const { return band + runs + groups; }
};

class StreamingDetector {
 public:
  // Every problem with the parameters, the frame size and format, and the limits; empty
  // when the detector can be made.
  static std::vector<std::string> Validate(const DetectorParams& params, int width_px,
                                           int height_px, PixelFormat format,
                                           const StreamingLimits& limits);
  static StreamingCapacities Capacities(const DetectorParams& params, int width_px, int height_px,
                                        const StreamingLimits& limits);
  // What the constructor would allocate for these (valid) arguments.
  static StreamingMemory MemoryFor(const DetectorParams& params, int width_px, int height_px,
                                   PixelFormat format, const StreamingLimits& limits);

  // Fails (util::FailInvalidArgument) listing every problem Validate() finds.
  StreamingDetector(const DetectorParams& params, int width_px, int height_px, PixelFormat format,
                    const StreamingLimits& limits = {});
  ~StreamingDetector();
  StreamingDetector(StreamingDetector&&) noexcept;
  StreamingDetector& operator=(StreamingDetector&&) noexcept;

  // Starts a frame; its rows then come in order, top first.
  void BeginFrame();
  // One row: width_px pixels of the format, packed (width * BytesPerPixel bytes), copied
  // into the band. Rows beyond the frame's height are ignored (EndFrame reports
  // kInvalidImage).
  void PushRow(const std::uint8_t* row);
  // Without the copy: where the next row goes (a camera's DMA, or a file read, writes it
  // there), then CommitRow() to take it.
  std::uint8_t* RowBuffer();
  void CommitRow();
  // The frame's detection (time_us 0: the caller times what it feeds). kInvalidImage when
  // the frame did not get exactly height_px rows.
  Detection EndFrame();

  // Convenience: a whole frame in memory, row by row (tests, the host's comparisons).
  Detection Detect(const ImageView& image);

  int width_px() const;
  int height_px() const;
  PixelFormat format() const;
  StreamingMemory memory() const;
  // The most runs any frame held so far (to size max_runs on a target).
  int peak_runs() const;
  int peak_samples() const;  // R - G samples kept with them

  struct State;  // private (src/vision/streaming_detector.cpp)

 private:
  std::unique_ptr<State> s_;
};

}  // namespace mdock::vision
