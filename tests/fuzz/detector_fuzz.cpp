// Fuzz target: the detector on any frame. The first bytes choose the pixel format, the size
// (1-128 px a side), the row padding, a bottom-up (negative) stride and a previous detection
// for tracking (any doubles: NaN, infinities, 2^31 and beyond); the rest are the pixels,
// repeated to fill the frame. Checked beyond "no crash, no sanitizer report":
//  - the reference detector and the fast one at every SIMD level this CPU has agree on
//    every field (time_us aside);
//  - the streaming detector, fed the same rows, agrees whenever its capacities hold;
//  - tracking around any previous detection gives the full search's answer (at the best
//    SIMD level: the window's arithmetic is the same at every level).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_input.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/streaming_detector.hpp"

namespace {

using namespace mdock::vision;
using mdock::fuzz::Check;
using mdock::fuzz::FuzzInput;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every field a caller reads, but the wall time and whether the window held it.
// Every field of the benchmark found: what a tracked detection must share with the full
// search (its candidate and group counts are the window's search, not the frame's).
bool SameBenchmark(const Detection& a, const Detection& b) {
  return a.status == b.status && SameBits(a.uh_px, b.uh_px) && SameBits(a.vh_px, b.vh_px) &&
         SameBits(a.kh, b.kh) && a.su_px == b.su_px && a.ng == b.ng &&
         a.border_left == b.border_left && a.border_right == b.border_right &&
         SameBits(a.fit_rms_px, b.fit_rms_px) && SameBits(a.kv, b.kv) &&
         a.kv_measured == b.kv_measured && a.vertical_points == b.vertical_points &&
         SameBits(a.vertical_fit_rms_px, b.vertical_fit_rms_px) &&
         SameBits(a.kh_roll_corrected, b.kh_roll_corrected) &&
         a.capacity_exceeded == b.capacity_exceeded;
}

// ... and the search's own counts as well.
bool SameResult(const Detection& a, const Detection& b) {
  return SameBenchmark(a, b) && a.num_candidates == b.num_candidates &&
         a.num_groups == b.num_groups;
}

struct Detectors {
  Detector reference{DetectorParams{}, DetectorImpl::kReference};
  // What the streaming detector runs: the axis-aligned check at one offset.
  Detector streaming_reference{StreamingParams({}), DetectorImpl::kReference};
  std::vector<std::unique_ptr<Detector>> fast;
  Detectors() {
    for (SimdLevel level : AvailableSimdLevels()) {
      fast.push_back(std::make_unique<Detector>(DetectorParams{}, DetectorImpl::kFast, level));
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Detectors detectors;  // made once: a detector reuses its memory frame to frame
  FuzzInput in(data, size);
  const auto format = static_cast<PixelFormat>(in.Byte() % 4);
  const int width = 1 + in.Byte() % 128;
  const int height = 1 + in.Byte() % 128;
  const std::uint8_t layout = in.Byte();
  const int padding = layout % 16;
  const bool bottom_up = (layout & 0x80) != 0;
  Detection previous;
  previous.status = (in.Byte() & 1) != 0 ? DetectStatus::kFound : DetectStatus::kNoCandidates;
  previous.uh_px = in.Number(256);
  previous.vh_px = in.Number(256);
  previous.kh = in.Number(2);
  previous.su_px = static_cast<int>(in.U32());
  previous.kh_roll_corrected = in.Number(2);

  const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(width) * BytesPerPixel(format);
  const std::ptrdiff_t stride = row_bytes + padding;
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(stride * height));
  // The pixels, then copies of them until the frame is full (by doubling: few copies).
  const std::size_t n = std::min(in.rest_size(), frame.size());
  if (n > 0) {
    std::memcpy(frame.data(), in.rest(), n);
    for (std::size_t filled = n; filled < frame.size(); filled *= 2) {
      std::memcpy(frame.data() + filled, frame.data(), std::min(filled, frame.size() - filled));
    }
  }
  ImageView view = ImageView::Packed(frame.data(), width, height, format);
  view.stride_bytes = stride;
  if (bottom_up) {  // the last row first in memory (a BMP's rows): the view must refuse it
    view.data = frame.data() + (height - 1) * stride;
    view.stride_bytes = -stride;
  }

  const Detection expected = detectors.reference.Detect(view);
  for (const auto& fast : detectors.fast) {
    Check(SameResult(fast->Detect(view), expected), "fast detector differs from the reference");
  }
  // The window's arithmetic is the same at every level: the best one's.
  // Accepted in the window, it counts only the window's candidates and groups, and where
  // the frame holds candidates the window did not see, it keeps the benchmark it follows
  // (the full search may choose another group); fallen back to the full frame, it is that
  // search's result whole.
  // A window whose check found no group large enough searches again at the small offset
  // on its own: its counts are then of another search than the frame's.
  const Detection tracked = detectors.fast.back()->DetectTracked(view, previous);
  if (!tracked.tracked) {
    Check(SameResult(tracked, expected), "tracked detection differs from the full search");
  } else if (tracked.check_offset_px != expected.check_offset_px) {
    Check(tracked.found(), "a tracked detection was accepted without being found");
  } else if (tracked.num_candidates == expected.num_candidates) {
    Check(SameBenchmark(tracked, expected), "tracked detection differs from the full search");
  } else {
    Check(tracked.found() && tracked.num_candidates < expected.num_candidates,
          "a tracked detection saw candidates the full search did not");
  }
  if (view.Check() == ImageViewError::kOk &&
      StreamingDetector::Validate(StreamingParams({}), width, height, format, {}).empty()) {
    StreamingDetector streaming(StreamingParams({}), width, height, format);
    streaming.BeginFrame();
    for (int v = 0; v < height; ++v) streaming.PushRow(view.Row(v));
    const Detection streamed = streaming.EndFrame();
    const Detection frame = detectors.streaming_reference.Detect(view);
    if (!streamed.capacity_exceeded && !frame.capacity_exceeded) {
      Check(SameResult(streamed, frame), "streaming detector differs from the full frame");
    }
  } else {
    Check(expected.status == DetectStatus::kInvalidImage || view.Check() == ImageViewError::kOk,
          "an invalid view was not refused");
  }
  return 0;
}
