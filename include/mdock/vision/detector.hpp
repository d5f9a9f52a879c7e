// The benchmark detector of section 3.1: finds Ih, kh and su of the red/green benchmark.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "mdock/vision/detection.hpp"
#include "mdock/vision/detector_params.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::vision {

enum class DetectorImpl : std::uint8_t {
  kReference,  // reads like section 3.1: classifies pixels one by one
  kFast,       // classifies each frame once into bit masks with SIMD
};

// The instruction set the fast detector dispatched to at run time.
// kScalar is the portable kernel (any core); the others are x86-64's, or aarch64's NEON.
enum class SimdLevel : std::uint8_t { kScalar, kSse2, kAvx2, kAvx512, kNeon };
const char* ToString(SimdLevel level);
// The best level this CPU supports (and this build was compiled for).
SimdLevel DetectCpuSimdLevel();
// Every level this CPU and build can run, the portable one first and the best last.
std::vector<SimdLevel> AvailableSimdLevels();

struct PointPx {
  float u, v;
};

// Owns its working memory: after the first frame of a given size, Detect() allocates
// nothing. Not thread-safe; use one detector per thread.
class Detector {
 public:
  // Throws std::invalid_argument listing every invalid parameter.
  explicit Detector(const DetectorParams& params, DetectorImpl impl = DetectorImpl::kFast);
  // Forces a SIMD level (one of AvailableSimdLevels()), for tests and benchmarks.
  Detector(const DetectorParams& params, DetectorImpl impl, SimdLevel simd);
  ~Detector();
  Detector(Detector&&) noexcept;
  Detector& operator=(Detector&&) noexcept;

  // Searches the whole frame. Not found is a normal result (see Detection::status).
  Detection Detect(const ImageView& image);

  // Searches a window around the previous detection first and falls back to the whole
  // frame; identical to Detect() when the benchmark lies inside the window, but for
  // num_candidates and num_groups, which count the window's search when `tracked` is set.
  // A frame with candidates outside the window: the benchmark inside is kept (tracking
  // follows the benchmark it had, where Detect() may choose another group).
  Detection DetectTracked(const ImageView& image, const Detection& previous);

  // Grows the working memory for frames up to this size, so that even the first such
  // frame allocates nothing.
  void Reserve(int width_px, int height_px);

  // Diagnostics of the last call (for overlays), valid until the next call: the corner
  // pixels of the chosen group, the lateral border points, left then right, and the
  // vertical border points, above then below Ih (empty unless found).
  const std::vector<PointPx>& chosen_group() const;
  const std::vector<PointPx>& border_points() const;
  const std::vector<PointPx>& vertical_border_points() const;

  const DetectorParams& params() const;
  DetectorImpl impl() const;
  SimdLevel simd_level() const;

  struct Workspace;  // private working memory (src/vision/detector_pipeline.hpp)

 private:
  std::unique_ptr<Workspace> ws_;
};

}  // namespace mdock::vision
