// The fast detector's portable and SIMD classification kernels against the scalar rule, bit
// for bit, and the fast detector at every SIMD level against the reference detector.
#include "mask_classify.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "mdock/vision/detector.hpp"

namespace mdock::vision {
namespace {

struct Kernel {
  const char* name;
  ClassifyRowFn fn;
};

// The portable level's kernel writes the red mask only (its green is tested pixel by pixel
// where a red pair needs it): here its red words, green from the definition; with the
// RGB/BGR pair table a detector gives it, and without (min_main alone).
void PortableRedAs(const std::uint8_t* row, int width, PixelFormat format, const ColourRule& rule,
                   std::uint64_t* red_row, std::uint64_t* green_row, bool pair_table) {
  const int words = (width + 63) / 64;
  std::vector<std::uint64_t> unused(static_cast<std::size_t>(words));
  ClassifyRowScalar(row, width, format, rule, unused.data(), green_row);
  // A detector makes its tables once; here once per rule (64 KiB each, slow under qemu).
  static std::map<std::vector<int>, std::pair<PortableRule, std::vector<std::uint8_t>>> tables;
  const std::vector<int> key = {rule.red_over_green_q5, rule.red_over_blue_q5,
                                rule.green_over_red_q5, rule.green_over_blue_q5,
                                rule.blue_q5,           rule.red_min,
                                rule.green_min,         rule.blue_min};
  auto it = tables.find(key);
  if (it == tables.end()) {
    const PortableRule table = MakePortableRule(rule);
    it = tables.emplace(key, std::make_pair(table, MakeRedPairOffsets(table))).first;
  }
  ClassifyRowRedPortable(row, width, format, it->second.first,
                         pair_table ? it->second.second.data() : nullptr, red_row);
}
void PortableRed(const std::uint8_t* row, int width, PixelFormat format, const ColourRule& rule,
                 std::uint64_t* red_row, std::uint64_t* green_row) {
  PortableRedAs(row, width, format, rule, red_row, green_row, true);
}
void PortableRedByMinMain(const std::uint8_t* row, int width, PixelFormat format,
                          const ColourRule& rule, std::uint64_t* red_row,
                          std::uint64_t* green_row) {
  PortableRedAs(row, width, format, rule, red_row, green_row, false);
}

// Every kernel this CPU can run but the definition (ClassifyRowScalar): the portable one
// and the SIMD ones.
std::vector<Kernel> SimdKernels() {
  std::vector<Kernel> k;
  k.push_back({"portable", &PortableRed});
  k.push_back({"portable (min_main)", &PortableRedByMinMain});
#if defined(MDOCK_NEON_KERNEL_DECLARED)
  if (DetectCpuSimdLevel() == SimdLevel::kNeon) k.push_back({"neon", &ClassifyRowNeon});
#endif
#if defined(MDOCK_X86_KERNELS_DECLARED)
  __builtin_cpu_init();
  k.push_back({"sse2", &ClassifyRowSse2});
  if (__builtin_cpu_supports("avx2")) k.push_back({"avx2", &ClassifyRowAvx2});
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl")) {
    k.push_back({"avx512", &ClassifyRowAvx512});
    if (__builtin_cpu_supports("avx512vbmi")) k.push_back({"avx512vbmi", &ClassifyRowAvx512Vbmi});
  }
#endif
  return k;
}

constexpr PixelFormat kFormats[] = {PixelFormat::kRgb888, PixelFormat::kBgr888,
                                    PixelFormat::kRgb565, PixelFormat::kYuyv};

std::vector<ColourRule> Rules() {
  std::vector<ColourRule> rules;
  for (double ratio : {1.0, 1.5, 4.0}) {
    for (int min_intensity : {0, 40, 255})
      rules.push_back(ColourRule::FromRatio(ratio, min_intensity));
  }
  // Ratios whose products are not multiples of 16, and other intensities.
  rules.push_back(ColourRule::FromRatio(33 / 32.0, 1));
  rules.push_back(ColourRule::FromRatio(77 / 32.0, 128));
  rules.push_back(ColourRule::FromRatio(127 / 32.0, 254));
  // A ratio per pair and a minimum per colour (the paints model), the extremes mixed.
  rules.push_back(ColourRule::FromRatios(37 / 32.0, 1.75, 35 / 32.0, 41 / 32.0, 20, 27));
  rules.push_back(ColourRule::FromRatios(1.0, 4.0, 4.0, 1.0, 0, 255));
  rules.push_back(ColourRule::FromRatios(4.0, 1.0, 1.0, 4.0, 255, 0));
  rules.push_back(ColourRule::FromRatios(127 / 32.0, 33 / 32.0, 77 / 32.0, 99 / 32.0, 41, 39));
  rules.push_back(ColourRule{});
  return rules;
}

std::string Describe(const char* kernel, PixelFormat f, const ColourRule& r, int width,
                     std::size_t offset) {
  return std::string(kernel) + " " + ToString(f) +
         " q5 rg/rb/gr/gb=" + std::to_string(r.red_over_green_q5) + "/" +
         std::to_string(r.red_over_blue_q5) + "/" + std::to_string(r.green_over_red_q5) + "/" +
         std::to_string(r.green_over_blue_q5) + " min r/g=" + std::to_string(r.red_min) + "/" +
         std::to_string(r.green_min) + " width=" + std::to_string(width) +
         " offset=" + std::to_string(offset);
}

constexpr std::uint64_t kSentinel = 0xA5A5A5A5A5A5A5A5ull;

// Runs `fn` and the scalar kernel on the row; true when they agree and `fn` wrote only
// the row's words.
::testing::AssertionResult SameAsScalar(ClassifyRowFn fn, const std::uint8_t* row, int width,
                                        PixelFormat format, const ColourRule& rule) {
  const int words = (width + 63) / 64;
  std::vector<std::uint64_t> want_r(words), want_g(words);
  std::vector<std::uint64_t> got_r(words + 2, kSentinel), got_g(words + 2, kSentinel);
  ClassifyRowScalar(row, width, format, rule, want_r.data(), want_g.data());
  fn(row, width, format, rule, got_r.data(), got_g.data());
  for (int w = 0; w < words; ++w) {
    if (got_r[w] != want_r[w] || got_g[w] != want_g[w]) {
      char buf[200];
      std::snprintf(
          buf, sizeof buf, "word %d: red %016llx want %016llx, green %016llx want %016llx", w,
          static_cast<unsigned long long>(got_r[w]), static_cast<unsigned long long>(want_r[w]),
          static_cast<unsigned long long>(got_g[w]), static_cast<unsigned long long>(want_g[w]));
      return ::testing::AssertionFailure() << buf;
    }
  }
  for (int w = words; w < words + 2; ++w) {
    if (got_r[w] != kSentinel || got_g[w] != kSentinel) {
      return ::testing::AssertionFailure() << "wrote past the row's words";
    }
  }
  return ::testing::AssertionSuccess();
}

// Channel values around the thresholds of `rule`: for one of its pairs (main channel c
// over channel m by ratio q), c near floor(q m / 32) (so 32 c lies within a few units of
// q m), near the main colour's minimum, and the extremes.
void FillNearThreshold(std::uint8_t* rgb, int pixels, const ColourRule& rule, std::mt19937& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto clamp = [](int x) { return static_cast<std::uint8_t>(std::clamp(x, 0, 255)); };
  struct Pair {
    int main, second, q, min;  // channels 0 R, 1 G, 2 B
  };
  const Pair pairs[] = {{0, 1, rule.red_over_green_q5, rule.red_min},
                        {0, 2, rule.red_over_blue_q5, rule.red_min},
                        {1, 0, rule.green_over_red_q5, rule.green_min},
                        {1, 2, rule.green_over_blue_q5, rule.green_min}};
  for (int i = 0; i < pixels; ++i) {
    const Pair& pair = pairs[uni(0, 3)];
    int c, m;
    switch (uni(0, 3)) {
      case 0:  // the ratio threshold
        m = uni(0, 255);
        c = pair.q * m / 32 + uni(-1, 2);
        break;
      case 1:  // the ratio threshold, from the dominant side
        c = uni(0, 255);
        m = 32 * c / pair.q + uni(-1, 1);
        break;
      case 2:  // the intensity threshold
        c = pair.min + uni(-1, 1);
        m = uni(0, std::max(0, c / 2));
        break;
      default:  // extremes
        c = uni(0, 1) ? 255 : uni(0, 2);
        m = uni(0, 1) ? c : uni(0, 255);
        break;
    }
    const std::uint8_t cc = clamp(c), mm = clamp(m);
    const std::uint8_t other = uni(0, 3) == 0 ? mm : static_cast<std::uint8_t>(uni(0, mm));
    std::uint8_t px[3];
    // Mostly the pair's own channels (RGB order; BGR reads them swapped), else any.
    const bool own = uni(0, 3) != 0;
    const int main = own ? pair.main : uni(0, 2);
    const int second = own ? pair.second : (main + uni(1, 2)) % 3;
    px[main] = cc;
    px[second] = mm;
    px[3 - main - second] = other;
    std::memcpy(rgb + 3 * i, px, 3);
  }
}

// A row of `width` pixels: random bytes, or (RGB formats) near-threshold pixels.
std::vector<std::uint8_t> MakeRow(PixelFormat format, int width, bool near_threshold,
                                  const ColourRule& rule, std::mt19937& rng) {
  std::vector<std::uint8_t> row(static_cast<std::size_t>(classify_detail::RowBytes(format, width)));
  const bool rgb = format == PixelFormat::kRgb888 || format == PixelFormat::kBgr888;
  if (near_threshold && rgb) {
    FillNearThreshold(row.data(), width, rule, rng);
  } else {
    std::uniform_int_distribution<int> byte(0, 255);
    for (std::uint8_t& b : row) b = static_cast<std::uint8_t>(byte(rng));
  }
  return row;
}

TEST(MaskClassify, ThisMachineHasKernels) {
  const std::vector<Kernel> kernels = SimdKernels();
#if defined(MDOCK_X86_KERNELS_DECLARED)
  EXPECT_FALSE(kernels.empty());
  EXPECT_GE(static_cast<int>(DetectCpuSimdLevel()), static_cast<int>(SimdLevel::kSse2));
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl")) {
    EXPECT_EQ(DetectCpuSimdLevel(), SimdLevel::kAvx512);
  } else if (__builtin_cpu_supports("avx2")) {
    EXPECT_EQ(DetectCpuSimdLevel(), SimdLevel::kAvx2);
  }
#endif
#if defined(MDOCK_NEON_KERNEL_DECLARED)
  EXPECT_EQ(DetectCpuSimdLevel(), SimdLevel::kNeon);  // Advanced SIMD: aarch64's baseline
  EXPECT_EQ(AvailableSimdLevels(), (std::vector<SimdLevel>{SimdLevel::kScalar, SimdLevel::kNeon}));
#endif
  for (const Kernel& k : kernels) std::printf("testing kernel %s\n", k.name);
}

// Random and near-threshold rows, every width 1..200 and 640, all formats and rules,
// at unaligned addresses.
TEST(MaskClassify, EveryKernelMatchesScalarOnRows) {
  std::mt19937 rng(12345);
  std::vector<int> widths;
  for (int w = 1; w <= 200; ++w) widths.push_back(w);
  widths.push_back(640);
  for (const Kernel& k : SimdKernels()) {
    for (PixelFormat format : kFormats) {
      for (const ColourRule& rule : Rules()) {
        for (int width : widths) {
          for (bool near : {false, true}) {
            const std::vector<std::uint8_t> row = MakeRow(format, width, near, rule, rng);
            const std::size_t offset = std::uniform_int_distribution<std::size_t>(0, 63)(rng);
            std::vector<std::uint8_t> buf(row.size() + 128);
            std::memcpy(buf.data() + offset, row.data(), row.size());
            ASSERT_TRUE(SameAsScalar(k.fn, buf.data() + offset, width, format, rule))
                << Describe(k.name, format, rule, width, offset) << (near ? " near" : " random");
          }
        }
      }
    }
  }
}

#if defined(__unix__)
// Bytes [0, n) readable and the page after them not: any read past the row faults.
class GuardedBytes {
 public:
  explicit GuardedBytes(std::size_t n) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t body = (n + page - 1) / page * page;
    size_ = body + page;
    void* p = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    base_ = static_cast<std::uint8_t*>(p);
    if (mprotect(base_ + body, page, PROT_NONE) != 0) return;
    data_ = base_ + body - n;
  }
  ~GuardedBytes() {
    if (base_ != nullptr) munmap(base_, size_);
  }
  GuardedBytes(const GuardedBytes&) = delete;
  GuardedBytes& operator=(const GuardedBytes&) = delete;
  std::uint8_t* data() const { return data_; }

 private:
  std::size_t size_ = 0;
  std::uint8_t* base_ = nullptr;
  std::uint8_t* data_ = nullptr;
};

// Rows that end where readable memory ends: the kernels read no byte past the row.
TEST(MaskClassify, KernelsReadNothingPastTheRow) {
  std::mt19937 rng(777);
  const ColourRule rule = ColourRule::FromRatio(1.5, 40);
  for (const Kernel& k : SimdKernels()) {
    for (PixelFormat format : kFormats) {
      for (int width = 1; width <= 260; ++width) {
        const std::vector<std::uint8_t> row = MakeRow(format, width, false, rule, rng);
        GuardedBytes guarded(row.size());
        ASSERT_NE(guarded.data(), nullptr);
        std::memcpy(guarded.data(), row.data(), row.size());
        ASSERT_TRUE(SameAsScalar(k.fn, guarded.data(), width, format, rule))
            << Describe(k.name, format, rule, width, 0);
      }
    }
  }
}
#endif

// Every RGB888 / BGR888 colour, for each ratio.
TEST(MaskClassify, EveryKernelMatchesScalarOnAllRgbColours) {
  const int width = 640;
  const int rows = (1 << 24) / width + 1;
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(rows) * width * 3, 0);
  for (std::uint32_t c = 0; c < (1u << 24); ++c) {
    frame[3 * c + 0] = static_cast<std::uint8_t>(c >> 16);
    frame[3 * c + 1] = static_cast<std::uint8_t>(c >> 8);
    frame[3 * c + 2] = static_cast<std::uint8_t>(c);
  }
  for (const ColourRule& rule : {ColourRule::FromRatio(1.0, 40), ColourRule::FromRatio(1.5, 40),
                                 ColourRule::FromRatio(4.0, 40), ColourRule{77, 0}}) {
    for (PixelFormat format : {PixelFormat::kRgb888, PixelFormat::kBgr888}) {
      std::vector<std::uint64_t> want(static_cast<std::size_t>(rows) * 10 * 2);
      for (int v = 0; v < rows; ++v) {
        ClassifyRowScalar(&frame[static_cast<std::size_t>(v) * width * 3], width, format, rule,
                          &want[20 * v], &want[20 * v + 10]);
      }
      for (const Kernel& k : SimdKernels()) {
        std::uint64_t red[10], green[10];
        for (int v = 0; v < rows; ++v) {
          k.fn(&frame[static_cast<std::size_t>(v) * width * 3], width, format, rule, red, green);
          ASSERT_EQ(0, std::memcmp(red, &want[20 * v], sizeof red))
              << Describe(k.name, format, rule, width, 0) << " row " << v;
          ASSERT_EQ(0, std::memcmp(green, &want[20 * v + 10], sizeof green))
              << Describe(k.name, format, rule, width, 0) << " row " << v;
        }
      }
    }
  }
}

// Every RGB565 value, for every rule.
TEST(MaskClassify, EveryKernelMatchesScalarOnAllRgb565Values) {
  const int width = 512;
  std::vector<std::uint8_t> frame(2 * 65536);
  for (int x = 0; x < 65536; ++x) {
    frame[2 * x] = static_cast<std::uint8_t>(x & 0xFF);
    frame[2 * x + 1] = static_cast<std::uint8_t>(x >> 8);
  }
  for (const ColourRule& rule : Rules()) {
    for (const Kernel& k : SimdKernels()) {
      for (int v = 0; v < 65536 / width; ++v) {
        ASSERT_TRUE(SameAsScalar(k.fn, &frame[static_cast<std::size_t>(v) * width * 2], width,
                                 PixelFormat::kRgb565, rule))
            << Describe(k.name, PixelFormat::kRgb565, rule, width, 0) << " row " << v;
      }
    }
  }
}

// Every YUYV (Y, U, V) triple, for each ratio: row (U, V) holds pairs (Y, 255 - Y).
TEST(MaskClassify, EveryKernelMatchesScalarOnAllYuvValues) {
  const int width = 512;
  std::vector<std::uint8_t> row(4 * 256);
  std::vector<std::uint64_t> want(16), got(16);
  for (const ColourRule& rule : {ColourRule::FromRatio(1.0, 0), ColourRule::FromRatio(1.5, 40),
                                 ColourRule::FromRatio(4.0, 255)}) {
    for (int uv = 0; uv < 65536; ++uv) {
      for (int y = 0; y < 256; ++y) {
        row[4 * y + 0] = static_cast<std::uint8_t>(y);
        row[4 * y + 1] = static_cast<std::uint8_t>(uv & 0xFF);
        row[4 * y + 2] = static_cast<std::uint8_t>(255 - y);
        row[4 * y + 3] = static_cast<std::uint8_t>(uv >> 8);
      }
      ClassifyRowScalar(row.data(), width, PixelFormat::kYuyv, rule, want.data(), want.data() + 8);
      for (const Kernel& k : SimdKernels()) {
        k.fn(row.data(), width, PixelFormat::kYuyv, rule, got.data(), got.data() + 8);
        ASSERT_EQ(want, got) << Describe(k.name, PixelFormat::kYuyv, rule, width, 0) << " uv "
                             << uv;
      }
    }
  }
}

// Rules outside the documented range still give the scalar answer.
TEST(MaskClassify, OutOfRangeRulesMatchScalar) {
  std::mt19937 rng(99);
  for (const ColourRule& rule : {ColourRule{20, 40}, ColourRule{200, 40}, ColourRule{0, 0},
                                 ColourRule{48, -5}, ColourRule{48, 256}, ColourRule{48, 1000}}) {
    for (const Kernel& k : SimdKernels()) {
      for (PixelFormat format : kFormats) {
        for (int width : {1, 63, 64, 65, 200, 640}) {
          const std::vector<std::uint8_t> row = MakeRow(format, width, false, rule, rng);
          ASSERT_TRUE(SameAsScalar(k.fn, row.data(), width, format, rule))
              << Describe(k.name, format, rule, width, 0);
        }
      }
    }
  }
}

// ---- the fast detector at every level against the reference ----

// RGB888 of a frame: grey background with noise and a crisp 2x2 red/green checker.
std::vector<std::uint8_t> CheckerFrame(int width, int height, int cu, int cv, int block,
                                       double slope, int noise, std::mt19937& rng) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  std::uniform_int_distribution<int> n(-noise, noise), any(0, 255), speck(0, 199);
  const int red[3] = {200, 35, 40}, green[3] = {40, 170, 60}, grey[3] = {120, 120, 120};
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int* c = grey;
      if (u >= cu - block && u < cu + block && v >= cv - block && v < cv + block) {
        const bool top = v < cv - 0.5 + slope * (u - (cu - 0.5));
        c = (top == (u < cu)) ? red : green;
      }
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(v) * width + u) * 3];
      const bool random_speck = speck(rng) == 0;
      for (int ch = 0; ch < 3; ++ch) {
        p[ch] =
            static_cast<std::uint8_t>(random_speck ? any(rng) : std::clamp(c[ch] + n(rng), 0, 255));
      }
    }
  }
  return rgb;
}

// The frame in `format` (YUYV from a BT.601 limited-range encode; exactness of the
// round trip does not matter, both detectors decode the same bytes).
std::vector<std::uint8_t> Encode(const std::vector<std::uint8_t>& rgb, int width, int height,
                                 PixelFormat format) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<std::uint8_t> out(n * static_cast<std::size_t>(BytesPerPixel(format)));
  for (std::size_t i = 0; i < n; ++i) {
    const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    switch (format) {
      case PixelFormat::kRgb888: std::memcpy(&out[3 * i], &rgb[3 * i], 3); break;
      case PixelFormat::kBgr888:
        out[3 * i] = static_cast<std::uint8_t>(b);
        out[3 * i + 1] = static_cast<std::uint8_t>(g);
        out[3 * i + 2] = static_cast<std::uint8_t>(r);
        break;
      case PixelFormat::kRgb565: {
        const int x = ((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3);
        out[2 * i] = static_cast<std::uint8_t>(x & 0xFF);
        out[2 * i + 1] = static_cast<std::uint8_t>(x >> 8);
        break;
      }
      case PixelFormat::kYuyv: {
        auto clamp = [](int x) { return static_cast<std::uint8_t>(std::clamp(x, 0, 255)); };
        out[2 * i] = clamp(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
        if (i % 2 == 0) {
          const int r2 = rgb[3 * i + 3], g2 = rgb[3 * i + 4], b2 = rgb[3 * i + 5];
          const int ra = (r + r2) / 2, ga = (g + g2) / 2, ba = (b + b2) / 2;
          out[2 * i + 1] = clamp(((-38 * ra - 74 * ga + 112 * ba + 128) >> 8) + 128);
          out[2 * i + 3] = clamp(((112 * ra - 94 * ga - 18 * ba + 128) >> 8) + 128);
        }
        break;
      }
    }
  }
  return out;
}

void ExpectSame(const Detection& a, const Detection& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.uh_px, b.uh_px) << what;
  EXPECT_EQ(a.vh_px, b.vh_px) << what;
  EXPECT_EQ(a.kh, b.kh) << what;
  EXPECT_EQ(a.su_px, b.su_px) << what;
  EXPECT_EQ(a.ng, b.ng) << what;
  EXPECT_EQ(a.num_candidates, b.num_candidates) << what;
  EXPECT_EQ(a.num_groups, b.num_groups) << what;
  EXPECT_EQ(a.border_left, b.border_left) << what;
  EXPECT_EQ(a.border_right, b.border_right) << what;
  EXPECT_EQ(a.fit_rms_px, b.fit_rms_px) << what;
  EXPECT_EQ(a.kv, b.kv) << what;
  EXPECT_EQ(a.vertical_points, b.vertical_points) << what;
  EXPECT_EQ(a.vertical_fit_rms_px, b.vertical_fit_rms_px) << what;
  EXPECT_EQ(a.kh_roll_corrected, b.kh_roll_corrected) << what;
  EXPECT_EQ(a.capacity_exceeded, b.capacity_exceeded) << what;
}

bool SamePoints(const std::vector<PointPx>& a, const std::vector<PointPx>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].u != b[i].u || a[i].v != b[i].v) return false;
  }
  return true;
}

TEST(MaskClassify, FastDetectorAtEveryLevelEqualsReference) {
  struct Scene {
    int width, height, cu, cv, block;
    double slope;
    int noise;
  };
  const Scene scenes[] = {
      {640, 480, 301, 201, 40, 0.0, 0},  {640, 480, 320, 240, 60, 0.1, 25},
      {640, 480, 64, 100, 30, -0.2, 40}, {318, 203, 150, 90, 35, 0.05, 30},
      {130, 66, 66, 33, 20, 0.0, 20},    {640, 480, 600, 440, 30, 0.3, 35},
  };
  std::mt19937 rng(2024);
  int found = 0;
  for (const Scene& s : scenes) {
    const std::vector<std::uint8_t> rgb =
        CheckerFrame(s.width, s.height, s.cu, s.cv, s.block, s.slope, s.noise, rng);
    for (PixelFormat format : kFormats) {
      const std::vector<std::uint8_t> bytes = Encode(rgb, s.width, s.height, format);
      const ImageView view = ImageView::Packed(bytes.data(), s.width, s.height, format);
      DetectorParams paper, loose, paints;
      paper.colours = "paper";
      loose.colours = "paper";
      loose.dominance_ratio = 1.2;
      loose.min_intensity = 0;
      for (const DetectorParams& params : {paper, loose, paints}) {
        Detector reference(params, DetectorImpl::kReference);
        const Detection want = reference.Detect(view);
        found += want.found() ? 1 : 0;
        for (const SimdLevel level : AvailableSimdLevels()) {
          Detector fast(params, DetectorImpl::kFast, level);
          ASSERT_EQ(fast.simd_level(), level);
          const std::string what = std::string(ToString(level)) + " " + ToString(format) + " " +
                                   std::to_string(s.width) + "x" + std::to_string(s.height) +
                                   " at " + std::to_string(s.cu) + "," + std::to_string(s.cv) +
                                   " colours " + params.colours + " ratio " +
                                   std::to_string(params.dominance_ratio);
          ExpectSame(fast.Detect(view), want, what);
          EXPECT_TRUE(SamePoints(fast.chosen_group(), reference.chosen_group())) << what;
          EXPECT_TRUE(SamePoints(fast.border_points(), reference.border_points())) << what;
          EXPECT_TRUE(SamePoints(fast.vertical_border_points(), reference.vertical_border_points()))
              << what;
        }
      }
    }
  }
  EXPECT_GT(found, 20);  // the scenes are mostly found, so the comparison covers the pipeline
}

}  // namespace
}  // namespace mdock::vision
