#include "mdock/vision/streaming_detector.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "detector_pipeline.hpp"
#include "mdock/util/fail.hpp"
#include "mdock/util/fixed_vector.hpp"

namespace mdock::vision {

namespace {

// A run of consecutive rows (H_GS, one column) or columns (the vertical border, one row)
// where the border test passes.
struct Run {
  std::int16_t start, end;  // inclusive
  std::int16_t next;        // the column's next run (H runs; newest first), -1 at the end
  std::uint16_t packed;     // bit 15: dir +1 (green before red along the search), else -1;
                            // bits 0-14: where its samples start in the pool
  int dir() const { return (packed & 0x8000u) ? +1 : -1; }
  int offset() const { return packed & 0x7FFF; }
};
// The R - G samples a run keeps: along its column (row), [start - b - 1, end + b + 1]
// inside the frame, what RefineBorderRow reads for any centre the trace may pick.
inline int SamplesFirst(const Run& r, int b) { return std::max(0, r.start - b - 1); }
inline int SamplesLast(const Run& r, int b, int size) { return std::min(size - 1, r.end + b + 1); }

// The runs' R - G samples, 9 bits each (R - G is within [-255, 255]): a byte and a bit,
// not an int16, which at QVGA is 4.9 KB of the detector's RAM.
class SamplePool {
 public:
  static std::size_t BytesFor(std::size_t capacity) {
    return capacity + (capacity + 31) / 32 * sizeof(std::uint32_t);
  }
  void Reserve(std::size_t capacity) {
    low_ = std::make_unique<std::uint8_t[]>(capacity);
    high_ = std::make_unique<std::uint32_t[]>((capacity + 31) / 32);
    capacity_ = capacity;
    size_ = 0;
  }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  void clear() { size_ = 0; }
  // The caller keeps within capacity() (AddRun checks a run's samples at once).
  void push_back(int value) {
    const auto x = static_cast<unsigned>(value + 255);
    low_[size_] = static_cast<std::uint8_t>(x);
    std::uint32_t& word = high_[size_ / 32];
    const std::uint32_t bit = std::uint32_t{1} << (size_ % 32);
    word = (x & 0x100u) != 0u ? (word | bit) : (word & ~bit);
    ++size_;
  }
  int operator[](std::size_t i) const {
    const unsigned high = (high_[i / 32] >> (i % 32)) & 1u;
    return static_cast<int>(low_[i] | (high << 8)) - 255;
  }

 private:
  std::unique_ptr<std::uint8_t[]> low_;
  std::unique_ptr<std::uint32_t[]> high_;
  std::size_t capacity_ = 0, size_ = 0;
};

// A candidate group without the bounds that only tracking reads: sums fit 32 bits because
// Validate() bounds width * max_candidates.
struct StreamGroup {
  std::int32_t sum_u = 0, sum_v = 0, count = 0;
};

using Word = std::uint32_t;
constexpr int kWordBits = 32;

// Bit u of a row of words.
inline bool TestBit(const Word* row, int u) { return (row[u / kWordBits] >> (u % kWordBits)) & 1u; }

// Word k of a bit row shifted so that bit i of the result is bit (32 k + i + shift) of the
// row (0 past the row's words); shift >= 0.
inline Word ShiftedWord(const Word* row, int words, int k, int shift) {
  const int w = k + shift / kWordBits, s = shift % kWordBits;
  const Word lo = w < words ? row[w] : 0u;
  if (s == 0) return lo;
  const Word hi = w + 1 < words ? row[w + 1] : 0u;
  return (lo >> s) | (hi << (kWordBits - s));
}
// Bit i of the result is bit (32 k + i - shift) of the row (0 before the row); shift >= 0.
inline Word ShiftedWordBack(const Word* row, int k, int shift) {
  const int w = k - shift / kWordBits, s = shift % kWordBits;
  const Word hi = w >= 0 ? row[w] : 0u;
  if (s == 0) return hi;
  const Word lo = w - 1 >= 0 ? row[w - 1] : 0u;
  return (hi << s) | (lo >> (kWordBits - s));
}

// A whole bit row shifted: bit u of out is bit u + shift (Forward) or u - shift (Back) of
// row, zero where that lies outside it; the tests need no mask for the frame's edges.
void ShiftRowForward(const Word* row, int words, int shift, Word* out) {
  const int s = shift % kWordBits;
  if (shift >= kWordBits || s == 0) {
    for (int k = 0; k < words; ++k) out[k] = ShiftedWord(row, words, k, shift);
    return;
  }
  for (int k = 0; k + 1 < words; ++k) out[k] = (row[k] >> s) | (row[k + 1] << (kWordBits - s));
  out[words - 1] = row[words - 1] >> s;
}
void ShiftRowBack(const Word* row, int words, int shift, Word* out) {
  const int s = shift % kWordBits;
  if (shift >= kWordBits || s == 0) {
    for (int k = 0; k < words; ++k) out[k] = ShiftedWordBack(row, k, shift);
    return;
  }
  out[0] = row[0] << s;
  for (int k = 1; k < words; ++k) out[k] = (row[k] << s) | (row[k - 1] >> (kWordBits - s));
}

inline int CountTrailingZeros(Word x) { return __builtin_ctz(x); }

}  // namespace

struct StreamingDetector::State {
  // Everything a frame fills has its capacity fixed here (util::FixedVector): nothing per
  // frame can allocate.
  Detector::Workspace ws;                 // params and rules only
  util::FixedVector<StreamGroup> groups;  // params.max_groups
  // The border points live in the band's storage: the fits run at the frame's end, when
  // no row is kept any more (a camera's next frame goes in after EndFrame returns).
  util::FixedVector<PointPx> border_points, vertical_points;
  int width = 0, height = 0;
  PixelFormat format = PixelFormat::kRgb565;
  StreamingLimits limits;
  int words = 0;       // per bit row
  int class_rows = 0;  // red/green bit rows kept
  int band_rows = 0;   // pixel rows kept (the band)
  std::size_t row_bytes = 0;
  std::vector<Word> red, green;  // class_rows x words
  // Whether a kept bit row has any red (bit 0) or green (bit 1): most rows have no
  // benchmark, and their tests are skipped.
  std::vector<std::uint8_t> colours;   // class_rows
  bool open_runs[2] = {false, false};  // any H run open (prev_pass not all zero)
  std::unique_ptr<std::byte[]> band;   // band_rows x row_bytes: row v in slot v % band_rows
  // RGB565's classes, 2 bits a pixel value: the default rule's in flash, another rule's
  // built at start-up.
  const std::uint32_t* rgb565_classes = nullptr;
  std::unique_ptr<std::uint32_t[]> own_rgb565_classes;
  std::vector<Word> prev_pass[2];     // the last pass row's H tests (dir -1, +1)
  std::vector<std::int16_t> open[2];  // start row of each column's open H run
  util::FixedVector<Run> runs;        // H and V runs, in arrival order
  SamplePool samples;
  std::vector<std::int16_t> column_head;         // newest H run of each column, -1: none
  std::vector<std::int16_t> row_first, row_end;  // V runs of row v: [first, end)
  int max_runs = 0;
  std::size_t sample_capacity = 0;
  std::vector<Word> scratch[2];
  std::vector<Word> shifted[4];  // a row's bits shifted (the tests' neighbours)
  int next_row = 0;
  int num_candidates = 0;
  int peak_runs = 0, peak_samples = 0;
  bool capacity_exceeded = false;

  void ClassifyRow(const std::uint8_t* row, Word* red_row, Word* green_row);
  int RedMinusGreen(const std::uint8_t* row, int u) const;
  void FindCandidates(int v);
  void JoinGroup(int u, int v);
  void TrackColumnRuns(int v);
  void FindRowRuns(int v);
  void CloseColumnRun(int dir, int u, int start, int end);
  bool AddRun(int start, int end, int dir, const std::int16_t* values, int count);
  int Colours(int v) const { return colours[v % class_rows]; }
  Word* RedRow(int v) { return red.data() + static_cast<std::size_t>(v % class_rows) * words; }
  Word* GreenRow(int v) { return green.data() + static_cast<std::size_t>(v % class_rows) * words; }
  std::uint8_t* BandRow(int v) {
    return reinterpret_cast<std::uint8_t*>(band.get()) +
           static_cast<std::size_t>(v % band_rows) * row_bytes;
  }
};

namespace {

// The border traces' view of the kept runs: H_GS column by column (HRunQuery), the
// vertical border row by row already transposed (VRunQuery: along = v, across = u), as
// TraceBorder expects of Transposed<PixelQuery>.
struct HRunQuery {
  const StreamingDetector::State* s;
  int RedMinusGreen(int u, int v) const {
    const int b = s->ws.params.border_offset_px;
    for (int i = s->column_head[u]; i >= 0; i = s->runs[i].next) {
      const Run& r = s->runs[i];
      const int first = SamplesFirst(r, b);
      if (v >= first && v <= SamplesLast(r, b, s->height))
        return s->samples[r.offset() + v - first];
    }
    return 0;  // not reached: a chosen run's samples cover every row its refinement reads
  }
  static PointPx ToPoint(float u, float v) { return PointPx{u, v}; }
};

struct VRunQuery {
  const StreamingDetector::State* s;
  int RedMinusGreen(int v, int u) const {
    const int b = s->ws.params.border_offset_px;
    for (int i = s->row_first[v]; i < s->row_end[v]; ++i) {
      const Run& r = s->runs[i];
      const int first = SamplesFirst(r, b);
      if (u >= first && u <= SamplesLast(r, b, s->width)) return s->samples[r.offset() + u - first];
    }
    return 0;
  }
  static PointPx ToPoint(float v, float u) { return PointPx{u, v}; }
};

// NearestRunCentre on kept runs: a run clipped to [lo, hi] is exactly the run of passing
// rows the pixel scan would find there (runs of one test never touch). The runs come
// newest first, so `<=` keeps the pixel scan's choice on ties: the first, lowest centre.
template <class NextRun>
bool NearestInRuns(const StreamingDetector::State& s, int first, NextRun next, int lo, int hi,
                   int dir, double v_pred, double* centre) {
  double best_dist = std::numeric_limits<double>::infinity();
  for (int i = first; i >= 0; i = next(i)) {
    const Run& r = s.runs[i];
    if (r.dir() != dir) continue;
    const int a = std::max<int>(r.start, lo), b = std::min<int>(r.end, hi);
    if (a > b) continue;
    const double run_centre = 0.5 * (a + b);
    const double dist = std::fabs(run_centre - v_pred);
    if (dist <= best_dist) {
      best_dist = dist;
      *centre = run_centre;
    }
  }
  return best_dist < std::numeric_limits<double>::infinity();
}

bool NearestRunCentre(const HRunQuery& q, int u, int v_lo, int v_hi, int dir, int /*b*/,
                      double v_pred, double* centre) {
  const StreamingDetector::State& s = *q.s;
  return NearestInRuns(
      s, s.column_head[u], [&s](int i) { return static_cast<int>(s.runs[i].next); }, v_lo, v_hi,
      dir, v_pred, centre);
}

bool NearestRunCentre(const VRunQuery& q, int v, int u_lo, int u_hi, int dir, int /*b*/,
                      double u_pred, double* centre) {
  const int first = q.s->row_first[v];
  const int last = q.s->row_end[v] - 1;  // the row's runs, newest first
  return NearestInRuns(
      *q.s, last >= first ? last : -1, [first](int i) { return i > first ? i - 1 : -1; }, u_lo,
      u_hi, dir, u_pred, centre);
}

// Red and green bits of one row, as ClassifyPixel says (the two exclude each other).
template <PixelFormat kFormat>
void ClassifyRowAs(const std::uint8_t* row, int width, const ColourRule& rule, Word* red_row,
                   Word* green_row) {
  for (int k = 0; k * kWordBits < width; ++k) {
    Word red_word = 0, green_word = 0;
    const int n = std::min(kWordBits, width - k * kWordBits);
    for (int i = 0; i < n; ++i) {
      const Rgb c = DecodeRowPixel<kFormat>(row, k * kWordBits + i);
      red_word |= static_cast<Word>(IsRed(c.r, c.g, c.b, rule)) << i;
      green_word |= static_cast<Word>(IsGreen(c.r, c.g, c.b, rule)) << i;
    }
    red_row[k] = red_word;
    green_row[k] = green_word;
  }
}

constexpr bool kLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

// RGB565 by one look-up a pixel: the 2 bits of its 16-bit value's class.
// Bits 0-1 of the class word rotated right by 2 (x mod 16): the class of value x. The
// rotation's count is taken mod 32 (a core's rotate by register does that itself).
inline std::uint32_t ClassOf(const std::uint32_t* classes, unsigned x) {
  const std::uint32_t w = classes[x >> 4];
  const unsigned s = (x << 1) & 31u;
  return (w >> s) | (w << ((32u - s) & 31u));
}

// 32 pixels of RGB565 into a red and a green word, pixel i at bit i.
inline void ClassifyWordRgb565(const std::uint16_t* p, const std::uint32_t* classes, Word* red,
                               Word* green) {
  Word red_word = 0, green_word = 0;
#if defined(__thumb2__)
  // Thumb-2 (Cortex-M3/M4/M7): rotate by register takes its count mod 32 itself, and each
  // class bit is shifted in from the top through the carry (lsrs, rrx): nine instructions
  // a pixel with the load and the look-up. The same bits as the loop below (make embedded
  // compares the firmware's detections with the host's).
#pragma GCC unroll 16  // 16: fewer loop steps; 32 runs out of registers
  for (int i = 0; i < kWordBits; ++i) {
    const std::uint32_t x = p[i];
    const std::uint32_t w = classes[x >> 4];
    std::uint32_t c, t;
    asm("ror %[c], %[w], %[s]\n\t"
        "lsrs %[t], %[c], #1\n\t"
        "rrx %[r], %[r]\n\t"
        "lsrs %[t], %[c], #2\n\t"
        "rrx %[g], %[g]"
        : [c] "=&r"(c), [t] "=&r"(t), [r] "+r"(red_word), [g] "+r"(green_word)
        : [w] "r"(w), [s] "r"(x << 1)
        : "cc");
  }
#else
  for (int i = 0; i < kWordBits; ++i) {
    const std::uint32_t c = ClassOf(classes, p[i]);
    red_word |= (c & 1u) << i;
    green_word |= ((c >> 1) & 1u) << i;
  }
#endif
  *red = red_word;
  *green = green_word;
}

void ClassifyRowRgb565(const std::uint8_t* row, int width, const std::uint32_t* classes,
                       Word* red_row, Word* green_row) {
  const int full_words = kLittleEndian ? width / kWordBits : 0;
  const auto* pixels = reinterpret_cast<const std::uint16_t*>(row);  // 2-byte aligned rows
  for (int k = 0; k < full_words; ++k) {
    ClassifyWordRgb565(pixels + k * kWordBits, classes, &red_row[k], &green_row[k]);
  }
  if (full_words * kWordBits < width) {
    Word red_word = 0, green_word = 0;
    const std::uint8_t* p = row + 2 * full_words * kWordBits;
    for (int i = 0; i < width - full_words * kWordBits; ++i, p += 2) {
      const std::uint32_t c = ClassOf(classes, p[0] | (p[1] << 8));
      red_word |= static_cast<Word>(c & 1u) << i;
      green_word |= static_cast<Word>((c >> 1) & 1u) << i;
    }
    red_row[full_words] = red_word;
    green_row[full_words] = green_word;
  }
}

// The class of every RGB565 value under a rule, 2 bits each (1 red, 2 green): 16 KiB.
struct Rgb565Classes {
  std::uint32_t words[65536 / 16];
};
constexpr void FillRgb565Classes(const ColourRule& rule, std::uint32_t* words) {
  for (int w = 0; w < 65536 / 16; ++w) words[w] = 0;
  for (int x = 0; x < 65536; ++x) {
    const std::uint8_t pixel[2] = {static_cast<std::uint8_t>(x & 0xFF),
                                   static_cast<std::uint8_t>(x >> 8)};
    const Rgb rgb = DecodeRowPixel<PixelFormat::kRgb565>(pixel, 0);
    const MainComponent c = ClassifyPixel(rgb.r, rgb.g, rgb.b, rule);
    const std::uint32_t bits =
        c == MainComponent::kRed ? 1u : (c == MainComponent::kGreen ? 2u : 0u);
    words[x >> 4] |= bits << ((x & 15) * 2);
  }
}
constexpr Rgb565Classes MakeRgb565Classes(const ColourRule& rule) {
  Rgb565Classes t{};
  FillRgb565Classes(rule, t.words);
  return t;
}
// The default rule's (DetectorParams{}, whose colour model is ColourRule{}), computed by the
// compiler: flash, not RAM, on a board.
constexpr ColourRule kDefaultRule{};
constexpr Rgb565Classes kDefaultRgb565Classes = MakeRgb565Classes(kDefaultRule);

// The bit rows kept: the candidate check reaches check_offset_px rows back, the lateral
// border test 2 b.
int ClassRows(const DetectorParams& p) {
  return std::max(p.check_offset_px, 2 * p.border_offset_px) + 1;
}
// The pixel rows kept: the H runs' samples reach 2 b + 1 rows before a run (at most 2 b
// long) and b + 1 after it.
int BandRows(const DetectorParams& p) { return 4 * p.border_offset_px + 2; }
int WordsPerRow(int width_px) { return (width_px + kWordBits - 1) / kWordBits; }
// The band's storage: its pixel rows while a frame comes in, then the border points.
std::size_t BandBytes(const DetectorParams& p, int width_px, int height_px, PixelFormat format) {
  const std::size_t rows = static_cast<std::size_t>(BandRows(p)) *
                           static_cast<std::size_t>(width_px) * BytesPerPixel(format);
  const std::size_t points = static_cast<std::size_t>(width_px + height_px) * sizeof(PointPx);
  return std::max(rows, points);
}

bool IsDefaultRule(const ColourRule& rule) { return rule == kDefaultRule; }

}  // namespace

void StreamingDetector::State::ClassifyRow(const std::uint8_t* row, Word* red_row,
                                           Word* green_row) {
  const ColourRule& t = ws.rule;
  switch (format) {  // each writes every word of the two rows
    case PixelFormat::kRgb888:
      return ClassifyRowAs<PixelFormat::kRgb888>(row, width, t, red_row, green_row);
    case PixelFormat::kBgr888:
      return ClassifyRowAs<PixelFormat::kBgr888>(row, width, t, red_row, green_row);
    case PixelFormat::kRgb565:
      return ClassifyRowRgb565(row, width, rgb565_classes, red_row, green_row);
    case PixelFormat::kYuyv:
      return ClassifyRowAs<PixelFormat::kYuyv>(row, width, t, red_row, green_row);
  }
}

// R - G of one pixel of a kept row: only where a run keeps its samples.
int StreamingDetector::State::RedMinusGreen(const std::uint8_t* row, int u) const {
  const Rgb c = DecodeRowPixel(row, u, format);
  return c.r - c.g;
}

// Section 3.1's check with row v as the upper pair, row v + o (just classified) as the
// lower: red (u, v), green (u + o, v), red (u + o, v + o), green (u, v + o), in raster
// order straight into the groups.
void StreamingDetector::State::FindCandidates(int v) {
  const int o = ws.params.check_offset_px;
  if ((Colours(v) & Colours(v + o)) != 3) return;  // red and green in both rows, or none pass
  const Word* red_top = RedRow(v);
  const Word* green_top = GreenRow(v);
  const Word* red_bottom = RedRow(v + o);
  const Word* green_bottom = GreenRow(v + o);
  Word* green_right = shifted[0].data();  // bit u: pixel u + o
  Word* red_right = shifted[1].data();
  ShiftRowForward(green_top, words, o, green_right);
  ShiftRowForward(red_bottom, words, o, red_right);
  for (int k = 0; k < words; ++k) {
    Word pass = red_top[k] & green_right[k] & red_right[k] & green_bottom[k];
    while (pass != 0u) {
      const int u = k * kWordBits + CountTrailingZeros(pass);
      pass &= pass - 1u;
      if (num_candidates >= ws.params.max_candidates) {
        capacity_exceeded = true;
        continue;
      }
      ++num_candidates;
      JoinGroup(u, v);
    }
  }
}

// As JoinNearestGroup: the nearest group within the radius, else a new one.
void StreamingDetector::State::JoinGroup(int u, int v) {
  int best =
      NearestGroup(groups.data(), static_cast<int>(groups.size()), u, v, ws.params.group_radius_px);
  if (best < 0) {
    if (static_cast<int>(groups.size()) >= ws.params.max_groups) {
      capacity_exceeded = true;
      return;
    }
    groups.push_back(StreamGroup{});
    best = static_cast<int>(groups.size()) - 1;  // room checked above
  }
  StreamGroup& g = groups[best];
  g.sum_u += u;
  g.sum_v += v;
  ++g.count;
}

bool StreamingDetector::State::AddRun(int start, int end, int dir, const std::int16_t* values,
                                      int count) {
  if (static_cast<int>(runs.size()) >= max_runs || samples.size() + count > sample_capacity) {
    capacity_exceeded = true;
    return false;
  }
  const auto offset = static_cast<std::uint16_t>(samples.size());
  for (int i = 0; i < count; ++i) samples.push_back(values[i]);
  runs.push_back(Run{static_cast<std::int16_t>(start), static_cast<std::int16_t>(end), -1,
                     static_cast<std::uint16_t>(offset | (dir > 0 ? 0x8000u : 0u))});
  return true;
}

// A run of rows [start, end] of column u ended: keep it with its samples (all still in
// the band) at the head of the column's list.
void StreamingDetector::State::CloseColumnRun(int dir, int u, int start, int end) {
  const int b = ws.params.border_offset_px;
  const int first = std::max(0, start - b - 1);
  const int last = std::min(height - 1, end + b + 1);
  std::int16_t column[4 * 32 + 2];  // a run is at most 2 b rows long, b <= 32
  for (int v = first; v <= last; ++v) {
    column[v - first] = static_cast<std::int16_t>(RedMinusGreen(BandRow(v), u));
  }
  if (!AddRun(start, end, dir, column, last - first + 1)) return;
  runs.back().next = column_head[u];
  column_head[u] = static_cast<std::int16_t>(runs.size() - 1);
}

// The lateral border test at pass row v (rows v - b and v + b are in): a column passes
// for dir -1 when (u, v - b) is red and (u, v + b) green, for +1 the other way round.
void StreamingDetector::State::TrackColumnRuns(int v) {
  const int b = ws.params.border_offset_px;
  const int top = Colours(v - b), bottom = Colours(v + b);
  const bool may_pass[2] = {(top & 1) && (bottom & 2), (top & 2) && (bottom & 1)};
  const Word* red_top = RedRow(v - b);
  const Word* green_top = GreenRow(v - b);
  const Word* red_bottom = RedRow(v + b);
  const Word* green_bottom = GreenRow(v + b);
  for (int side = 0; side < 2; ++side) {
    if (!may_pass[side] && !open_runs[side]) continue;  // nothing starts, nothing ends
    const int dir = side == 0 ? -1 : +1;
    Word* prev = prev_pass[side].data();
    Word any = 0;
    for (int k = 0; k < words; ++k) {
      const Word pass = !may_pass[side] ? 0u
                        : side == 0     ? red_top[k] & green_bottom[k]
                                        : green_top[k] & red_bottom[k];
      any |= pass;
      Word ended = prev[k] & ~pass, started = pass & ~prev[k];
      while (ended != 0u) {
        const int u = k * kWordBits + CountTrailingZeros(ended);
        ended &= ended - 1u;
        CloseColumnRun(dir, u, open[side][u], v - 1);
      }
      while (started != 0u) {
        const int u = k * kWordBits + CountTrailingZeros(started);
        started &= started - 1u;
        open[side][u] = static_cast<std::int16_t>(v);
      }
      prev[k] = pass;
    }
    open_runs[side] = any != 0u;
  }
}

// The vertical border's test along row v: a column u in [b, width - b) passes for dir -1
// (above Ih) when (u - b, v) is red and (u + b, v) green, for +1 the other way round.
void StreamingDetector::State::FindRowRuns(int v) {
  const int b = ws.params.border_offset_px;
  const Word* red_row = RedRow(v);
  const Word* green_row = GreenRow(v);
  const std::uint8_t* pixels = BandRow(v);
  row_first[v] = static_cast<std::int16_t>(runs.size());
  row_end[v] = row_first[v];
  if (Colours(v) != 3) return;           // a row without both colours has no vertical border
  Word* red_before = shifted[0].data();  // bit u: pixel u - b
  Word* green_before = shifted[1].data();
  Word* red_after = shifted[2].data();  // bit u: pixel u + b
  Word* green_after = shifted[3].data();
  ShiftRowBack(red_row, words, b, red_before);
  ShiftRowBack(green_row, words, b, green_before);
  ShiftRowForward(red_row, words, b, red_after);
  ShiftRowForward(green_row, words, b, green_after);
  for (int k = 0; k < words; ++k) {
    scratch[0][k] = red_before[k] & green_after[k];
    scratch[1][k] = green_before[k] & red_after[k];
  }
  for (int side = 0; side < 2; ++side) {
    const int dir = side == 0 ? -1 : +1;
    Word* pass = scratch[side].data();
    for (int k = 0; k < words; ++k) {
      while (pass[k] != 0u) {
        const int start = k * kWordBits + CountTrailingZeros(pass[k]);
        int end = start;
        while (end + 1 < width && TestBit(pass, end + 1)) ++end;
        for (int u = start; u <= end; ++u) pass[u / kWordBits] &= ~(Word{1} << (u % kWordBits));
        const int first = std::max(0, start - b - 1);
        const int last = std::min(width - 1, end + b + 1);
        std::int16_t values[4 * 32 + 2];  // a run is at most 2 b long, b <= 32
        for (int x = first; x <= last; ++x) {
          values[x - first] = static_cast<std::int16_t>(RedMinusGreen(pixels, x));
        }
        AddRun(start, end, dir, values, last - first + 1);
      }
    }
  }
  row_end[v] = static_cast<std::int16_t>(runs.size());
}

std::vector<std::string> StreamingDetector::Validate(const DetectorParams& params, int width_px,
                                                     int height_px, PixelFormat format,
                                                     const StreamingLimits& limits) {
  std::vector<std::string> e = params.Validate();
  // The rows it keeps hold the axis-aligned check at check_offset_px alone.
  if (params.rotated_check) {
    e.push_back(
        "rotated_check: the streaming detector has the axis-aligned check only "
        "(set it false)");
  }
  if (params.subpixel_ends) {
    e.push_back(
        "subpixel_ends: the streaming detector keeps no pixels beyond the border's "
        "ends (set it false)");
  }
  if (params.check_blocks) {
    e.push_back(
        "check_blocks: the streaming detector keeps no pixels of the blocks to look at "
        "(set it false)");
  }
  if (params.second_look) {
    e.push_back(
        "second_look: the streaming detector keeps no frame to look at a second time "
        "(set it false)");
  }
  if (params.white_balance) {
    e.push_back(
        "white_balance: the streaming detector classifies each row as it comes in, "
        "before the frame's white balance is known (set it false)");
  }
  if (params.large_check_offset_px > params.check_offset_px) {
    e.push_back(
        "large_check_offset_px: the streaming detector searches at check_offset_px "
        "only (set it 0)");
  }
  if (params.small_check_offset_px != 0) {
    e.push_back(
        "small_check_offset_px: the streaming detector searches at check_offset_px "
        "only (set it 0)");
  }
  for (const std::string& p : limits.Validate()) e.push_back("limits." + p);
  if (!(width_px >= 1 && width_px <= 8192 && height_px >= 1 && height_px <= 8192)) {
    e.push_back("frame size: width and height must be within [1, 8192] px (int16 coordinates)");
  }
  if (format == PixelFormat::kYuyv && width_px % 2 != 0) {
    e.push_back("frame size: a YUYV frame's width must be even");
  }
  if (e.empty() && static_cast<long long>(std::max(width_px, height_px)) * params.max_candidates >=
                       (1LL << 31)) {
    e.push_back("max_candidates: its coordinate sums (frame side x max_candidates) exceed 32 bits");
  }
  if (e.empty() && Capacities(params, width_px, height_px, limits).samples > 32767) {
    e.push_back("limits: the runs' R - G samples (max_samples) must stay within 32767");
  }
  return e;
}

StreamingCapacities StreamingDetector::Capacities(const DetectorParams& params, int width_px,
                                                  int height_px, const StreamingLimits& limits) {
  StreamingCapacities c;
  // A clean benchmark across the whole frame gives a run per column and per row.
  c.runs = limits.max_runs > 0 ? limits.max_runs : width_px + height_px;
  // A run is at most 2 b long (a sharp border's are) and keeps 2 b + 2 samples more.
  c.samples =
      limits.max_samples > 0 ? limits.max_samples : c.runs * (4 * params.border_offset_px + 2);
  return c;
}

StreamingMemory StreamingDetector::MemoryFor(const DetectorParams& params, int width_px,
                                             int height_px, PixelFormat format,
                                             const StreamingLimits& limits) {
  const std::size_t words = static_cast<std::size_t>(WordsPerRow(width_px));
  const std::size_t class_rows = static_cast<std::size_t>(ClassRows(params));
  const StreamingCapacities cap = Capacities(params, width_px, height_px, limits);
  StreamingMemory m;
  m.band = 2 * class_rows * words * sizeof(Word) + BandBytes(params, width_px, height_px, format) +
           8 * words * sizeof(Word) + class_rows;
  // Another colour rule than the default keeps its RGB565 classes in RAM.
  if (format == PixelFormat::kRgb565 && !IsDefaultRule(params.colour_rule())) {
    m.band += sizeof(Rgb565Classes);
  }
  m.runs = cap.runs * sizeof(Run) + SamplePool::BytesFor(static_cast<std::size_t>(cap.samples)) +
           (3 * static_cast<std::size_t>(width_px) + 2 * height_px) * sizeof(std::int16_t);
  m.groups = params.max_groups * sizeof(StreamGroup);
  return m;
}

StreamingDetector::StreamingDetector(const DetectorParams& params, int width_px, int height_px,
                                     PixelFormat format, const StreamingLimits& limits)
    : s_(std::make_unique<State>()) {
  const std::vector<std::string> problems = Validate(params, width_px, height_px, format, limits);
  if (!problems.empty()) {
    std::string message = "streaming detector: ";
    for (std::size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
    util::FailInvalidArgument(message);
  }
  State& s = *s_;
  s.ws.params = params;
  s.ws.rule = params.colour_rule();
  s.ws.impl = DetectorImpl::kReference;
  s.width = width_px;
  s.height = height_px;
  s.format = format;
  s.limits = limits;
  s.words = WordsPerRow(width_px);
  s.class_rows = ClassRows(params);
  s.band_rows = BandRows(params);
  s.red.assign(static_cast<std::size_t>(s.class_rows) * s.words, 0u);
  s.colours.assign(static_cast<std::size_t>(s.class_rows), 0);
  s.green.assign(static_cast<std::size_t>(s.class_rows) * s.words, 0u);
  s.row_bytes = static_cast<std::size_t>(width_px) * BytesPerPixel(format);
  s.band = std::make_unique<std::byte[]>(BandBytes(params, width_px, height_px, format));
  if (IsDefaultRule(s.ws.rule)) {
    s.rgb565_classes = kDefaultRgb565Classes.words;
  } else if (format == PixelFormat::kRgb565) {
    s.own_rgb565_classes = std::make_unique<std::uint32_t[]>(65536 / 16);
    FillRgb565Classes(s.ws.rule, s.own_rgb565_classes.get());
    s.rgb565_classes = s.own_rgb565_classes.get();
  }
  for (int side = 0; side < 2; ++side) {
    s.prev_pass[side].assign(s.words, 0u);
    s.open[side].assign(width_px, 0);
    s.scratch[side].assign(s.words, 0u);
  }
  for (auto& w : s.shifted) w.assign(s.words, 0u);
  const StreamingCapacities cap = Capacities(params, width_px, height_px, limits);
  s.max_runs = cap.runs;
  s.sample_capacity = static_cast<std::size_t>(cap.samples);
  s.runs.Reserve(static_cast<std::size_t>(cap.runs));
  s.samples.Reserve(s.sample_capacity);
  s.column_head.assign(width_px, -1);
  s.row_first.assign(height_px, 0);
  s.row_end.assign(height_px, 0);
  s.groups.Reserve(static_cast<std::size_t>(params.max_groups));
  // One point a column, one a row; new[]'s storage is aligned for any scalar type.
  auto* points = reinterpret_cast<PointPx*>(s.band.get());
  s.border_points.Use(points, static_cast<std::size_t>(width_px));
  s.vertical_points.Use(points + width_px, static_cast<std::size_t>(height_px));
  BeginFrame();
}

StreamingDetector::~StreamingDetector() = default;
StreamingDetector::StreamingDetector(StreamingDetector&&) noexcept = default;
StreamingDetector& StreamingDetector::operator=(StreamingDetector&&) noexcept = default;

void StreamingDetector::BeginFrame() {
  State& s = *s_;
  s.next_row = 0;
  s.num_candidates = 0;
  s.capacity_exceeded = false;
  s.groups.clear();
  s.runs.clear();
  s.samples.clear();
  std::fill(s.column_head.begin(), s.column_head.end(), -1);
  std::fill(s.row_first.begin(), s.row_first.end(), 0);
  std::fill(s.row_end.begin(), s.row_end.end(), 0);
  for (auto& p : s.prev_pass) std::fill(p.begin(), p.end(), 0u);
  s.open_runs[0] = s.open_runs[1] = false;
}

std::uint8_t* StreamingDetector::RowBuffer() { return s_->BandRow(s_->next_row); }

void StreamingDetector::CommitRow() {
  State& s = *s_;
  if (s.next_row >= s.height) {
    ++s.next_row;  // counted, so that EndFrame reports the frame as invalid
    return;
  }
  const int r = s.next_row++;
  Word* red_row = s.RedRow(r);
  Word* green_row = s.GreenRow(r);
  s.ClassifyRow(s.BandRow(r), red_row, green_row);
  Word any_red = 0, any_green = 0;
  for (int k = 0; k < s.words; ++k) any_red |= red_row[k], any_green |= green_row[k];
  s.colours[r % s.class_rows] =
      static_cast<std::uint8_t>((any_red != 0u ? 1 : 0) | (any_green != 0u ? 2 : 0));
  const int o = s.ws.params.check_offset_px, b = s.ws.params.border_offset_px;
  if (r - o >= 0) s.FindCandidates(r - o);
  if (r - 2 * b >= 0) s.TrackColumnRuns(r - b);
  s.FindRowRuns(r);
}

void StreamingDetector::PushRow(const std::uint8_t* row) {
  if (s_->next_row < s_->height) std::memcpy(RowBuffer(), row, s_->row_bytes);
  CommitRow();
}

Detection StreamingDetector::EndFrame() {
  State& s = *s_;
  Detection d;
  if (s.next_row != s.height) {
    d.status = DetectStatus::kInvalidImage;
    BeginFrame();
    return d;
  }
  // Runs still open end at the last row the test is defined for.
  const int b = s.ws.params.border_offset_px;
  const int last_pass_row = s.height - 1 - b;
  if (last_pass_row >= b) {
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < s.words; ++k) {
        Word open = s.prev_pass[side][k];
        while (open != 0u) {
          const int u = k * kWordBits + CountTrailingZeros(open);
          open &= open - 1u;
          s.CloseColumnRun(side == 0 ? -1 : +1, u, s.open[side][u], last_pass_row);
        }
      }
    }
  }
  s.peak_runs = std::max(s.peak_runs, static_cast<int>(s.runs.size()));
  s.peak_samples = std::max(s.peak_samples, static_cast<int>(s.samples.size()));
  d.num_candidates = s.num_candidates;
  d.check_offset_px = s.ws.params.check_offset_px;  // its one search's, found or not
  if (s.num_candidates == 0) {
    d.status = DetectStatus::kNoCandidates;
  } else {
    d.num_groups = static_cast<int>(s.groups.size());
    int chosen = 0;  // the largest, the first on ties (ChooseGroup)
    for (int g = 1; g < d.num_groups; ++g) {
      if (s.groups[g].count > s.groups[chosen].count) chosen = g;
    }
    const StreamGroup& g = s.groups[chosen];
    FillCentreFromGroup(g.sum_u, g.sum_v, g.count, s.ws.params.check_offset_px, d);
    if (d.ng < s.ws.params.min_group_size) {
      d.status = DetectStatus::kGroupTooSmall;
    } else {
      TraceAndFit(s.ws.params, HRunQuery{&s}, VRunQuery{&s}, s.border_points, s.vertical_points, 0,
                  0, s.width, s.height, d);
    }
  }
  d.capacity_exceeded = s.capacity_exceeded;
  return d;
}

Detection StreamingDetector::Detect(const ImageView& image) {
  if (image.Check() != ImageViewError::kOk || image.width_px != s_->width ||
      image.height_px != s_->height || image.format != s_->format) {
    Detection d;
    d.status = DetectStatus::kInvalidImage;
    return d;
  }
  BeginFrame();
  for (int v = 0; v < image.height_px; ++v) PushRow(image.Row(v));
  return EndFrame();
}

int StreamingDetector::width_px() const { return s_->width; }
int StreamingDetector::height_px() const { return s_->height; }
PixelFormat StreamingDetector::format() const { return s_->format; }
StreamingMemory StreamingDetector::memory() const {
  return MemoryFor(s_->ws.params, s_->width, s_->height, s_->format, s_->limits);
}
int StreamingDetector::peak_runs() const { return s_->peak_runs; }
int StreamingDetector::peak_samples() const { return s_->peak_samples; }

}  // namespace mdock::vision
