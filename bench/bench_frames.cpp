#include "bench_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#include <unistd.h>
#define MDOCK_BENCH_X86 1
#else
#include <unistd.h>
#endif

namespace mdock::bench {
namespace {

using synth::Decoy;
using synth::SceneSpec;

// Pose and degradations of each frame. The first nine hold the benchmark, widths about
// 20..300 px; the last three do not (background with distractors, two decoys).
struct FrameRecipe {
  bool with_benchmark;
  Decoy decoy;
  double width, cu, cv, roll, yaw, pitch;
  double gain, cast_r, cast_g, cast_b;
  double blur, noise;
  int jpeg, background, distractors;
};

const FrameRecipe kRecipes[] = {
    // bench  decoy               width  cu   cv   roll   yaw    pitch  gain cast r/g/b      blur
    // noise jpeg bg dis
    {true, Decoy::kNone, 20, 200, 150, 0.10, 0.20, 0.00, 1.00, 1.00, 1.00, 1.00, 0.0, 2.0, 0, 0, 0},
    {true, Decoy::kNone, 30, 450, 320, -0.20, -0.30, 0.20, 0.80, 1.00, 1.00, 1.00, 0.6, 3.0, 0, 1,
     1},
    {true, Decoy::kNone, 45, 300, 260, 0.25, 0.40, -0.20, 1.20, 1.10, 0.95, 1.00, 0.8, 4.0, 90, 2,
     2},
    {true, Decoy::kNone, 65, 380, 200, -0.10, 0.00, 0.30, 0.70, 1.00, 1.00, 1.00, 1.0, 5.0, 0, 3,
     2},
    {true, Decoy::kNone, 90, 250, 300, 0.30, -0.50, 0.10, 1.00, 0.95, 1.05, 1.00, 0.5, 2.0, 85, 0,
     3},
    {true, Decoy::kNone, 125, 400, 250, 0.00, 0.30, -0.30, 1.30, 1.00, 1.00, 1.00, 1.2, 6.0, 0, 1,
     1},
    {true, Decoy::kNone, 170, 320, 240, -0.30, 0.50, 0.20, 0.90, 1.05, 1.00, 0.90, 0.7, 3.0, 80, 2,
     2},
    {true, Decoy::kNone, 230, 330, 230, 0.15, -0.20, -0.10, 1.10, 1.00, 1.00, 1.00, 1.0, 4.0, 0, 3,
     1},
    {true, Decoy::kNone, 300, 320, 240, -0.05, 0.10, 0.15, 1.00, 1.00, 1.00, 1.00, 0.6, 2.0, 90, 0,
     0},
    {false, Decoy::kNone, 100, 320, 240, 0.00, 0.00, 0.00, 1.00, 1.00, 1.00, 1.00, 0.8, 3.0, 0, 1,
     3},
    {false, Decoy::kSwappedChecker, 120, 300, 220, 0.10, 0.20, 0.00, 1.00, 1.00, 1.00, 1.00, 0.6,
     3.0, 85, 2, 1},
    {false, Decoy::kHalvesLeftRight, 150, 340, 260, -0.10, 0.00, 0.20, 0.90, 1.00, 1.00, 1.00, 0.8,
     3.0, 0, 3, 1},
};

SceneSpec SpecOf(const FrameRecipe& r, std::uint64_t seed) {
  SceneSpec s;
  s.width_px = kFrameWidth;
  s.height_px = kFrameHeight;
  s.with_benchmark = r.with_benchmark;
  s.decoy = r.decoy;
  s.centre_u_px = r.cu;
  s.centre_v_px = r.cv;
  s.checker_width_px = r.width;
  s.roll_rad = r.roll;
  s.yaw_rad = r.yaw;
  s.pitch_rad = r.pitch;
  s.gain = r.gain;
  s.cast_r = r.cast_r;
  s.cast_g = r.cast_g;
  s.cast_b = r.cast_b;
  s.blur_sigma_px = r.blur;
  s.noise_sigma = r.noise;
  s.jpeg_quality = r.jpeg;
  s.background = r.background;
  s.num_distractors = r.distractors;
  s.seed = seed;
  return s;
}

cv::Mat Continuous(const cv::Mat& m) { return m.isContinuous() ? m : m.clone(); }

// Renders tag36h11 `id` over `grey` (in place) with the plate pose of `spec`.
void DrawTag(apriltag_family_t* family, int id, const SceneSpec& spec, cv::Mat& grey,
             TagFrame& out) {
  image_u8_t* code = apriltag_to_image(family, static_cast<uint32_t>(id));
  const int cells = code->width;  // 10 for 36h11: 8 black-ring cells + white
  const int black = static_cast<int>(family->width_at_border);  // 8
  const int own_margin = (cells - black) / 2;  // white cells the family draws itself
  const int extra = 1;                         // one more white cell, a printed margin
  const int canvas_cells = cells + 2 * extra;
  const int cell_px = 16;
  const int lo = static_cast<int>(std::lround(spec.gain * 25.0));
  const int hi = std::min(255, static_cast<int>(std::lround(spec.gain * 225.0)));
  cv::Mat texture(canvas_cells * cell_px, canvas_cells * cell_px, CV_8UC1, cv::Scalar(hi));
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const bool white = code->buf[y * code->stride + x] > 127;
      texture(cv::Rect((x + extra) * cell_px, (y + extra) * cell_px, cell_px, cell_px))
          .setTo(cv::Scalar(white ? hi : lo));
    }
  }
  // libapriltag does not export image_u8_destroy; the image is two calloc'd blocks.
  std::free(code->buf);
  std::free(code);

  // Texture pixel t (centre at t, OpenCV convention) -> plate coordinate, where the black
  // square spans the checker's [-1, 1]: edge coordinate t + 0.5, minus the white margin.
  const double px_per_unit = 0.5 * black * cell_px;
  const double origin = (extra + own_margin) * cell_px;
  const cv::Matx33d tex_to_plate(1 / px_per_unit, 0, (0.5 - origin) / px_per_unit - 1.0, 0,
                                 1 / px_per_unit, (0.5 - origin) / px_per_unit - 1.0, 0, 0, 1);
  // The benchmark's own placement: the tag's black square where the checker would be.
  const cv::Matx33d plate_to_image = synth::PlateToImage(spec);
  // Supersampled by k: big pixel U covers image u in [(U)/k - 0.5, (U + 1)/k - 0.5).
  const int k = 4;
  const cv::Matx33d image_to_big(k, 0, 0.5 * k - 0.5, 0, k, 0.5 * k - 0.5, 0, 0, 1);
  const cv::Matx33d m = image_to_big * plate_to_image * tex_to_plate;
  const cv::Size big(grey.cols * k, grey.rows * k);
  cv::Mat tag_big, mask_big, tag_small, mask_small;
  cv::warpPerspective(texture, tag_big, cv::Mat(m), big, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(0));
  cv::warpPerspective(cv::Mat(texture.size(), CV_8UC1, cv::Scalar(255)), mask_big, cv::Mat(m), big,
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::resize(tag_big, tag_small, grey.size(), 0, 0, cv::INTER_AREA);
  cv::resize(mask_big, mask_small, grey.size(), 0, 0, cv::INTER_AREA);
  for (int v = 0; v < grey.rows; ++v) {
    std::uint8_t* g = grey.ptr<std::uint8_t>(v);
    const std::uint8_t* t = tag_small.ptr<std::uint8_t>(v);
    const std::uint8_t* a = mask_small.ptr<std::uint8_t>(v);
    for (int u = 0; u < grey.cols; ++u) {
      if (a[u] == 0) continue;
      // tag_small is premultiplied by the mask (zero outside the texture).
      const int blended = (g[u] * (255 - a[u]) + 255 * t[u] + 127) / 255;
      g[u] = static_cast<std::uint8_t>(std::min(255, blended));
    }
  }
  const cv::Point2d c = synth::ProjectPlatePoint(plate_to_image, 0, 0);
  out.present = true;
  out.tag_id = id;
  out.centre_u_px = c.x;
  out.centre_v_px = c.y;
  out.width_px = spec.checker_width_px;
}

std::vector<BenchFrame> BuildBenchmarkFrames() {
  std::vector<BenchFrame> frames;
  std::uint64_t seed = 101;
  for (const FrameRecipe& r : kRecipes) {
    synth::SyntheticFrame f = synth::RenderScene(SpecOf(r, seed++));
    BenchFrame b;
    b.bgr = Continuous(f.bgr);
    if (b.bgr.type() != CV_8UC3 || b.bgr.cols != kFrameWidth || b.bgr.rows != kFrameHeight) {
      throw std::runtime_error("RenderScene did not give a 640x480 CV_8UC3 frame");
    }
    b.spec = f.spec;
    b.truth = f.truth;
    b.view =
        vision::ImageView::Packed(b.bgr.data, b.bgr.cols, b.bgr.rows, vision::PixelFormat::kBgr888);
    frames.push_back(std::move(b));
  }
  return frames;
}

std::vector<TagFrame> BuildTagFrames() {
  std::vector<TagFrame> frames;
  apriltag_family_t* family = tag36h11_create();
  std::uint64_t seed = 101;
  int id = 0;
  for (const FrameRecipe& r : kRecipes) {
    SceneSpec spec = SpecOf(r, seed++);
    // The same scene without the target and without degradations, which come after the
    // tag is drawn: the background alone, in grey.
    SceneSpec bg = spec;
    bg.with_benchmark = false;
    bg.decoy = Decoy::kNone;
    bg.blur_sigma_px = 0;
    bg.noise_sigma = 0;
    bg.jpeg_quality = 0;
    synth::SyntheticFrame f = synth::RenderScene(bg);
    TagFrame t;
    cv::cvtColor(f.bgr, t.grey, cv::COLOR_BGR2GRAY);
    t.grey = Continuous(t.grey);
    if (r.with_benchmark) DrawTag(family, id, spec, t.grey, t);
    id += 7;  // distinct ids, spread over the family
    if (spec.blur_sigma_px > 0) {
      cv::GaussianBlur(t.grey, t.grey, cv::Size(0, 0), spec.blur_sigma_px);
    }
    if (spec.noise_sigma > 0) {
      cv::Mat noise(t.grey.size(), CV_16SC1);
      cv::RNG rng(spec.seed * 7919u + 13u);
      rng.fill(noise, cv::RNG::NORMAL, 0, spec.noise_sigma);
      cv::Mat sum;
      t.grey.convertTo(sum, CV_16SC1);
      sum += noise;
      sum.convertTo(t.grey, CV_8UC1);
    }
    frames.push_back(std::move(t));
  }
  tag36h11_destroy(family);
  return frames;
}

}  // namespace

const std::vector<BenchFrame>& BenchmarkFrames() {
  static const std::vector<BenchFrame> frames = BuildBenchmarkFrames();
  return frames;
}

const std::vector<TagFrame>& TagFrames() {
  static const std::vector<TagFrame> frames = BuildTagFrames();
  return frames;
}

std::size_t TotalBytes(const std::vector<BenchFrame>& frames) {
  std::size_t n = 0;
  for (const BenchFrame& f : frames) n += f.bytes();
  return n;
}

std::size_t TotalBytes(const std::vector<TagFrame>& frames) {
  std::size_t n = 0;
  for (const TagFrame& f : frames) n += f.grey.total();
  return n;
}

void FlushFromCaches(const void* data, std::size_t bytes) {
#if defined(MDOCK_BENCH_X86)
  const auto* p = static_cast<const char*>(data);
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(p) & ~std::uintptr_t{63};
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(p) + bytes;
  for (std::uintptr_t a = first; a < end; a += 64) _mm_clflush(reinterpret_cast<const void*>(a));
  _mm_mfence();
#else
  // No portable line flush: sweep a buffer well beyond any last-level cache.
  static std::vector<std::uint8_t> sweep(std::size_t{256} << 20, 1);
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < sweep.size(); i += 64) {
    sweep[i] = static_cast<std::uint8_t>(sweep[i] + 1);
    acc += sweep[i];
  }
  static volatile std::uint64_t sink;
  sink = acc;
  (void)data;
  (void)bytes;
#endif
}

std::string LastLevelCacheDescription() {
  // sysfs first (absent in some VMs), then what glibc reports (from CPUID; in a VM it may
  // be the whole package's L3 rather than this core's share).
  for (int index = 4; index >= 0; --index) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(index);
    std::ifstream level(dir + "/level"), size(dir + "/size"), type(dir + "/type");
    std::string l, s, t;
    if (level >> l && size >> s && type >> t && t != "Instruction") {
      return "L" + l + " " + s + " (sysfs)";
    }
  }
#if defined(_SC_LEVEL3_CACHE_SIZE)
  const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
  if (l3 > 0) return "L3 " + std::to_string(l3 >> 10) + " KiB (CPUID via sysconf; no sysfs)";
#endif
#if defined(_SC_LEVEL2_CACHE_SIZE)
  const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
  if (l2 > 0) return "L2 " + std::to_string(l2 >> 10) + " KiB (CPUID via sysconf; no sysfs)";
#endif
  return "unknown";
}

namespace {

std::uint64_t OrReduceScalar(const std::uint8_t* data, std::size_t bytes) {
  std::uint64_t a0 = 0, a1 = 0, a2 = 0, a3 = 0;
  std::size_t i = 0;
  for (; i + 32 <= bytes; i += 32) {
    std::uint64_t w[4];
    std::memcpy(w, data + i, sizeof w);
    a0 |= w[0];
    a1 |= w[1];
    a2 |= w[2];
    a3 |= w[3];
  }
  for (; i < bytes; ++i) a0 |= data[i];
  return a0 | a1 | a2 | a3;
}

#if defined(MDOCK_BENCH_X86)
std::uint64_t OrReduceSse2(const std::uint8_t* data, std::size_t bytes) {
  __m128i a0 = _mm_setzero_si128(), a1 = a0, a2 = a0, a3 = a0;
  std::size_t i = 0;
  for (; i + 64 <= bytes; i += 64) {
    a0 = _mm_or_si128(a0, _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i)));
    a1 = _mm_or_si128(a1, _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i + 16)));
    a2 = _mm_or_si128(a2, _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i + 32)));
    a3 = _mm_or_si128(a3, _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i + 48)));
  }
  const __m128i a = _mm_or_si128(_mm_or_si128(a0, a1), _mm_or_si128(a2, a3));
  std::uint64_t w[2];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(w), a);
  return w[0] | w[1] | OrReduceScalar(data + i, bytes - i);
}

__attribute__((target("avx2"))) std::uint64_t OrReduceAvx2(const std::uint8_t* data,
                                                           std::size_t bytes) {
  __m256i a0 = _mm256_setzero_si256(), a1 = a0, a2 = a0, a3 = a0;
  std::size_t i = 0;
  for (; i + 128 <= bytes; i += 128) {
    a0 = _mm256_or_si256(a0, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + i)));
    a1 = _mm256_or_si256(a1, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + i + 32)));
    a2 = _mm256_or_si256(a2, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + i + 64)));
    a3 = _mm256_or_si256(a3, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + i + 96)));
  }
  const __m256i a = _mm256_or_si256(_mm256_or_si256(a0, a1), _mm256_or_si256(a2, a3));
  std::uint64_t w[4];
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(w), a);
  return w[0] | w[1] | w[2] | w[3] | OrReduceScalar(data + i, bytes - i);
}

__attribute__((target("avx512f"))) std::uint64_t OrReduceAvx512(const std::uint8_t* data,
                                                                std::size_t bytes) {
  __m512i a0 = _mm512_setzero_si512(), a1 = a0, a2 = a0, a3 = a0;
  std::size_t i = 0;
  for (; i + 256 <= bytes; i += 256) {
    a0 = _mm512_or_si512(a0, _mm512_loadu_si512(data + i));
    a1 = _mm512_or_si512(a1, _mm512_loadu_si512(data + i + 64));
    a2 = _mm512_or_si512(a2, _mm512_loadu_si512(data + i + 128));
    a3 = _mm512_or_si512(a3, _mm512_loadu_si512(data + i + 192));
  }
  const __m512i a = _mm512_or_si512(_mm512_or_si512(a0, a1), _mm512_or_si512(a2, a3));
  std::uint64_t w[8];
  _mm512_storeu_si512(w, a);
  std::uint64_t r = 0;
  for (std::uint64_t x : w) r |= x;
  return r | OrReduceScalar(data + i, bytes - i);
}
#endif

enum class ReduceIsa { kScalar, kSse2, kAvx2, kAvx512 };

ReduceIsa BestReduceIsa() {
#if defined(MDOCK_BENCH_X86)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return ReduceIsa::kAvx512;
  if (__builtin_cpu_supports("avx2")) return ReduceIsa::kAvx2;
  return ReduceIsa::kSse2;
#else
  return ReduceIsa::kScalar;
#endif
}

}  // namespace

std::uint64_t OrReduceBytes(const std::uint8_t* data, std::size_t bytes) {
  static const ReduceIsa isa = BestReduceIsa();
  switch (isa) {
#if defined(MDOCK_BENCH_X86)
    case ReduceIsa::kAvx512: return OrReduceAvx512(data, bytes);
    case ReduceIsa::kAvx2: return OrReduceAvx2(data, bytes);
    case ReduceIsa::kSse2: return OrReduceSse2(data, bytes);
#endif
    default: return OrReduceScalar(data, bytes);
  }
}

const char* OrReduceIsa() {
  switch (BestReduceIsa()) {
    case ReduceIsa::kAvx512: return "avx512";
    case ReduceIsa::kAvx2: return "avx2";
    case ReduceIsa::kSse2: return "sse2";
    default: return "scalar";
  }
}

}  // namespace mdock::bench
