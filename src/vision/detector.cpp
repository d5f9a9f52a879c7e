#include "mdock/vision/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "detector_pipeline.hpp"
#include "mdock/util/fail.hpp"

namespace mdock::vision {

const char* ToString(DetectStatus status) {
  switch (status) {
    case DetectStatus::kFound: return "found";
    case DetectStatus::kInvalidImage: return "invalid_image";
    case DetectStatus::kNoCandidates: return "no_candidates";
    case DetectStatus::kGroupTooSmall: return "group_too_small";
    case DetectStatus::kTooFewBorderPoints: return "too_few_border_points";
    case DetectStatus::kPoorBorderFit: return "poor_border_fit";
    case DetectStatus::kNotAChecker: return "not_a_checker";
  }
  return "unknown";
}

const char* ToString(SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: return "scalar";
    case SimdLevel::kSse2: return "sse2";
    case SimdLevel::kAvx2: return "avx2";
    case SimdLevel::kAvx512: return "avx512";
    case SimdLevel::kNeon: return "neon";
  }
  return "unknown";
}

void Detector::Workspace::Grow(int width_px, int height_px) {
  if (width_px <= capacity_width && height_px <= capacity_height) return;
  capacity_width = std::max(capacity_width, width_px);
  capacity_height = std::max(capacity_height, height_px);
  // One spare word a row lets the shifted-mask reads run past the last pixel.
  words_per_row = (capacity_width + 63) / 64 + 1;
  red_bits.assign(static_cast<std::size_t>(words_per_row) * capacity_height, 0);
  green_bits.assign(static_cast<std::size_t>(words_per_row) * capacity_height, 0);
  border_points.reserve(static_cast<std::size_t>(capacity_width));
  vertical_points.reserve(static_cast<std::size_t>(capacity_height));  // one point a row
}

void JoinNearestGroup(Detector::Workspace& ws, Candidate& c) {
  int best = NearestGroup(ws.groups.data(), static_cast<int>(ws.groups.size()), c.u, c.v,
                          ws.params.group_radius_px);
  if (best < 0) {
    if (ws.groups.size() == ws.groups.capacity()) {
      ws.capacity_exceeded = true;
      return;
    }
    CandidateGroup grp;
    grp.min_u = grp.max_u = c.u;
    grp.min_v = grp.max_v = c.v;
    ws.groups.push_back(grp);
    best = static_cast<int>(ws.groups.size()) - 1;
  }
  c.group = best;
  CandidateGroup& grp = ws.groups[best];
  grp.sum_u += c.u;
  grp.sum_v += c.v;
  ++grp.count;
  grp.min_u = std::min(grp.min_u, c.u);
  grp.max_u = std::max(grp.max_u, c.u);
  grp.min_v = std::min(grp.min_v, c.v);
  grp.max_v = std::max(grp.max_v, c.v);
}

int ChooseGroup(const Detector::Workspace& ws) {
  int best = -1;
  for (int g = 0; g < static_cast<int>(ws.groups.size()); ++g) {
    if (best < 0 || ws.groups[g].count > ws.groups[best].count) best = g;
  }
  return best;
}

void FillCentreFromGroup(std::int64_t sum_u, std::int64_t sum_v, int count, int check_offset_px,
                         Detection& d) {
  const double half = 0.5 * check_offset_px;
  // The centre of each candidate square, (u + o/2, v + o/2), lies near Ih (NOTES.md):
  // averaging centres rather than corners removes a bias of o/2.
  d.uh_px = static_cast<double>(sum_u) / count + half;
  d.vh_px = static_cast<double>(sum_v) / count + half;
  // Each passing check is a "sub-team" of four pixel points (section 3.4), and NG counts
  // pixel points: that is what makes eq. 10 read sqrt(4 Duf / TN), the variance of a mean
  // of NG / 4 centres, and how Fig. 3 reaches NG = 120 with at most 64 squares.
  d.ng = 4 * count;
}

void FillFromGroup(Detector::Workspace& ws, int group_index, Detection& d) {
  const CandidateGroup& grp = ws.groups[group_index];
  FillCentreFromGroup(grp.sum_u, grp.sum_v, grp.count, ws.offset, d);
  ws.chosen_group.clear();
  for (const Candidate& c : ws.candidates) {
    if (c.group != group_index) continue;
    ws.chosen_group.push_back(PointPx{static_cast<float>(c.u), static_cast<float>(c.v)});
  }
}

int VerticalTraceSkipRows(const DetectorParams& p, double kh) {
  const int reach_px = p.border_search_rows + p.border_offset_px + 1;
  return p.border_offset_px + static_cast<int>(std::ceil(std::fabs(kh) * reach_px));
}

void FindCandidatesReference(Detector::Workspace& ws, const ImageView& image) {
  const int o = ws.offset;
  const PixelQuery pixels{{&image, 0, 0}, ws.rule};
  auto main_component = [&](int u, int v) { return pixels.ComponentAt(u, v); };
  // Section 3.1: from the upper left, a red pixel (u, v) passes when (u + o, v),
  // (u + o, v + o) and (u, v + o) are green, red and green.
  for (int v = 0; ws.pass == CheckPass::kAxisAligned && v + o < image.height_px; ++v) {
    for (int u = 0; u + o < image.width_px; ++u) {
      if (main_component(u, v) != MainComponent::kRed) continue;
      if (main_component(u + o, v) != MainComponent::kGreen) continue;
      if (main_component(u + o, v + o) != MainComponent::kRed) continue;
      if (main_component(u, v + o) != MainComponent::kGreen) continue;
      ws.AddCandidate(u, v);
    }
  }
  if (ws.pass != CheckPass::kRotated || !RotatedCheckRuns(ws.params, o)) return;
  // The same four points turned by 45 deg about the square's centre (u, v): a border tilted
  // by +45 deg puts the red blocks above and below it, one tilted by -45 deg the green.
  const int a = RotatedArm(o), h = o / 2;
  for (const MainComponent vertical : {MainComponent::kRed, MainComponent::kGreen}) {
    const MainComponent lateral =
        vertical == MainComponent::kRed ? MainComponent::kGreen : MainComponent::kRed;
    for (int v = a; v + a < image.height_px; ++v) {
      for (int u = a; u + a < image.width_px; ++u) {
        if (main_component(u, v - a) != vertical) continue;
        if (main_component(u + a, v) != lateral) continue;
        if (main_component(u, v + a) != vertical) continue;
        if (main_component(u - a, v) != lateral) continue;
        ws.AddCandidate(u - h, v - h);
      }
    }
  }
}

namespace {

// The candidate search at ws.offset (the masks classified already on the fast path), in
// frame coordinates, grouped; the chosen group's index (-1: no candidates). The
// axis-aligned check first; the rotated one only when no group of that reaches
// min_group (4 points a candidate), its candidates then joining the list and the groups.
// Where the paper's check finds the benchmark, a turned one would add candidates to the
// same group; skipping it is most of a frame's candidate search (README.md, Performance).
int SearchAndGroup(Detector::Workspace& ws, const ImageView& image, int origin_u, int origin_v,
                   int min_group) {
  ws.candidates.clear();
  ws.groups.clear();
  ws.capacity_exceeded = false;
  // The rotated check's candidates come after the axis-aligned ones, so joining them to the
  // groups already made is grouping the whole list in raster order.
  const auto search = [&](CheckPass pass) {
    ws.pass = pass;
    const std::size_t first_new = ws.candidates.size();
    if (ws.impl == DetectorImpl::kReference) {
      FindCandidatesReference(ws, image);
    } else if (ws.red_first) {
      FindCandidatesRedFirst(ws, image);
    } else {
      FindCandidatesFromMasks(ws, image.width_px, image.height_px);
    }
    for (std::size_t i = first_new; i < ws.candidates.size(); ++i) {
      ws.candidates[i].u += origin_u;
      ws.candidates[i].v += origin_v;
      JoinNearestGroup(ws, ws.candidates[i]);
    }
    return ws.candidates.empty() ? -1 : ChooseGroup(ws);
  };
  const int chosen = search(CheckPass::kAxisAligned);
  if (!RotatedCheckRuns(ws.params, ws.offset) ||
      (chosen >= 0 && 4 * ws.groups[chosen].count >= min_group)) {
    return chosen;
  }
  return search(CheckPass::kRotated);
}

// The pixel at plate point (x, y) (the checker [-1, 1]^2) as a found detection places it:
// H_GS through Ih with slope kh over su, the vertical border with slope kv (du/dv).
struct PlatePixel {
  int u, v;
  PlatePixel(const Detection& d, double kv, double x, double y)
      : u(RoundToInt(d.uh_px + 0.5 * d.su_px * (x + kv * y))),
        v(RoundToInt(d.vh_px + 0.5 * d.su_px * (d.kh * x + y))) {}
  bool Inside(int u0, int v0, int u1, int v1) const {
    return u >= u0 && v >= v0 && u < u1 && v < v1;
  }
};

// The plate's colour about the checker: the median, channel by channel, of the points
// (+-1.2, y) and (x, +-1.2), x and y in {-0.6, -0.3, 0, 0.3, 0.6}, that lie in view (the
// plate reaches 1.4; a median, so that a few points off it, in blur or past a cut edge of
// the plate, do not move it). False when fewer than 8 are in view.
template <class ClassQuery>
bool PlateColour(const ClassQuery& q, const Detection& d, double kv, int u0, int v0, int u1, int v1,
                 double plate[3]) {
  constexpr double kAlong[5] = {-0.6, -0.3, 0.0, 0.3, 0.6};
  constexpr int kMinPoints = 8;
  int channel[3][20];
  int n = 0;
  for (const double side : {-1.2, 1.2}) {
    for (const double t : kAlong) {
      for (const bool beside : {true, false}) {
        const PlatePixel px = beside ? PlatePixel(d, kv, side, t) : PlatePixel(d, kv, t, side);
        if (!px.Inside(u0, v0, u1, v1)) continue;
        const Rgb c = q.At(px.u, px.v);
        channel[0][n] = c.r;
        channel[1][n] = c.g;
        channel[2][n] = c.b;
        ++n;
      }
    }
  }
  if (n < kMinPoints) return false;
  for (int k = 0; k < 3; ++k) {
    std::nth_element(channel[k], channel[k] + n / 2, channel[k] + n);
    plate[k] = std::max(1, channel[k][n / 2]);  // a black plate: no division by zero
  }
  return true;
}

// The block's mean colour (r, g, b sums over `count` points), as the plate's white balance
// sees it, has `main` (0 red, 1 green) exceeding both other channels by min_plate_contrast.
inline bool StandsOutFromPlate(const double sum[3], const double plate[3], int main,
                               double min_plate_contrast) {
  const double r = sum[0] / plate[0], g = sum[1] / plate[1], b = sum[2] / plate[2];
  const double c = main == 0 ? r : g, other = main == 0 ? g : r;
  return c >= min_plate_contrast * other && c >= min_plate_contrast * b;
}

// Each block, at the plate points (+-a, +-b) for a, b in {0.25, 0.45, 0.65} of the found
// geometry (H_GS through Ih with slope kh over su, the vertical border with slope kv),
// holds no pixel of the other colour, and the two blocks of each colour look like one
// paint: the mean chromaticities (r or g over r + g + b) of their points of that colour
// differ by at most max_block_chroma_difference. Points outside [u0, u1) x [v0, v1) are
// not looked at, nor a pair one of whose blocks has fewer than 4 points of its colour.
// Beyond the paper's search (the large offset, the second look) a block with 6 or more
// points in view must have 4 of its colour; `against_plate` (the second look): every
// block 4 of its colour, and each standing out from the plate (StandsOutFromPlate).
template <class ClassQuery>
bool BlocksAreACheckerWith(const ClassQuery& q, const DetectorParams& p, const Detection& d,
                           double kv, bool against_plate, bool ends_beyond_trace, int u0, int v0,
                           int u1, int v1) {
  constexpr double kAt[3] = {0.25, 0.45, 0.65};
  // Per block, 0 upper left, 1 upper right, 2 lower left, 3 lower right: sums of r, g, b
  // of its points of its colour, and how many.
  double sum[4][3] = {};
  double sum_in_view[4][3] = {};  // of all its points in view, whatever their colour
  int count[4] = {};
  int in_view[4] = {};
  for (int k = 0; k < 9; ++k) {
    for (const int sx : {-1, 1}) {
      for (const int sy : {-1, 1}) {
        const PlatePixel px(d, kv, sx * kAt[k % 3], sy * kAt[k / 3]);
        if (!px.Inside(u0, v0, u1, v1)) continue;
        const bool red_block = (sx < 0) == (sy < 0);  // upper left and lower right
        const int index = (sx > 0 ? 1 : 0) + (sy > 0 ? 2 : 0);
        ++in_view[index];
        if (red_block ? q.Green(px.u, px.v) : q.Red(px.u, px.v)) return false;
        // Only the block's own colour: a point of plate (the geometry's edge, blur) is not
        // its paint (all its points in view only for the test of an su beyond the trace).
        const bool own = red_block ? q.Red(px.u, px.v) : q.Green(px.u, px.v);
        if (!own && !ends_beyond_trace) continue;
        const Rgb c = q.At(px.u, px.v);
        sum_in_view[index][0] += c.r;
        sum_in_view[index][1] += c.g;
        sum_in_view[index][2] += c.b;
        if (!own) continue;
        ++count[index];
        double* block = sum[index];
        block[0] += c.r;
        block[1] += c.g;
        block[2] += c.b;
      }
    }
  }
  // One paint a colour; the chromaticity leaves the light's level out, as a shadow across
  // the plate changes it.
  // Compared on 4 points a block or more: a dark paint's chromaticity is noisy pixel by
  // pixel (phthalo green's two blocks in shade, 2 and 3 points, differed by 0.16).
  constexpr int kMinPoints = 4;
  // Beyond the paper's search (at the large offset, or in the second look) a block in view
  // must be of its colour: three blocks and a gap of plate or wall are no checker. (Not at
  // the paper's offset: the calibration's close views at 20-25 deg, found before, have a
  // lower block with no point of its colour where the geometry puts them.)
  const bool all_blocks = against_plate || d.check_offset_px > p.check_offset_px;
  // At the paper's offset such a block passes (an occluder in front of a lower block), but
  // not, where su reaches beyond the trace's ends, one of the plate's own colour: the
  // trace stops where a paint fading in uneven light no longer classifies, while that
  // paint still stands out from its plate; a gap of plate does not.
  double plate[3];
  int plate_known = 0;  // 0 not measured, 1 measured, -1 not in view
  for (int block = 0; block < 4; ++block) {
    if (in_view[block] < 6 || count[block] >= kMinPoints) continue;
    if (all_blocks) return false;
    if (!ends_beyond_trace) continue;
    if (plate_known == 0) plate_known = PlateColour(q, d, kv, u0, v0, u1, v1, plate) ? 1 : -1;
    const int main = block == 0 || block == 3 ? 0 : 1;
    // No plate in view to judge by: refused too (su then falls back to the trace's ends).
    if (plate_known < 0 ||
        !StandsOutFromPlate(sum_in_view[block], plate, main, p.min_plate_contrast)) {
      return false;
    }
  }
  const auto unlike = [&](int a, int b, int channel) {
    const double ta = sum[a][0] + sum[a][1] + sum[a][2];
    const double tb = sum[b][0] + sum[b][1] + sum[b][2];
    if (count[a] < kMinPoints || count[b] < kMinPoints || !(ta > 0 && tb > 0)) return false;
    return std::fabs(sum[a][channel] / ta - sum[b][channel] / tb) > p.max_block_chroma_difference;
  };
  if (unlike(0, 3, 0) || unlike(1, 2, 1)) return false;
  if (!against_plate) return true;
  // The second look: every block seen, on 4 points of its colour or more, and standing out
  // from a plate in view.
  if (plate_known == 0) plate_known = PlateColour(q, d, kv, u0, v0, u1, v1, plate) ? 1 : -1;
  if (plate_known < 0) return false;
  // A plate is white or light grey paint; a dark one is clutter in shadow, whose colours
  // are noise.
  if (std::max({plate[0], plate[1], plate[2]}) < p.min_plate_intensity) return false;
  for (int block = 0; block < 4; ++block) {
    const int main = block == 0 || block == 3 ? 0 : 1;
    if (count[block] < kMinPoints ||
        !StandsOutFromPlate(sum[block], plate, main, p.min_plate_contrast)) {
      return false;
    }
  }
  return true;
}

// Where the contrast across H_GS ends, beyond the outermost border point `end_u` (dir -1
// left, +1 right). c(u) = sign (R-G above - R-G below) at two pixels off the fitted line,
// border_offset_px + 1 from it, along the vertical border's direction when that was
// measured (kv, du/dv) and along H_GS's normal else (which is the vertical border's
// direction under a roll): so that both leave a block's end at the same u. The end is
// first placed where c falls to half its mean over the three outermost columns, then
// measured as the sum of the normalised c over kEndWindowColumns columns either side of
// that: a step's position from its area, into which noise enters linearly, where the
// first step across half is pulled inwards by it (measured on the real-world corpus:
// median |su| error 1.09 % -> 0.89 % with both). NaN when the contrast does not end inside
// the view, or the window leaves it.
// The end is looked for within kTraceEndColumns beyond the trace's end, or, with
// kBeyondTrace, as far as the contrast goes while its level stays above
// kMinBeyondTraceLevel of the trace's (below that it is noise: no end is seen). Where the
// first finds none, the second's end lies further out than kTraceEndColumns (the columns
// up to there are the same arithmetic).
constexpr int kTraceEndColumns = 4;
constexpr double kMinBeyondTraceLevel = 0.25;
template <bool kBeyondTrace, class ClassQuery>
double SubpixelEnd(const ClassQuery& q, const DetectorParams& p, const LineFit& line, double kv,
                   bool kv_measured, int end_u, int dir, int u0, int v0, int u1, int v1) {
  constexpr int kEndWindowColumns = 3;
  const double norm = std::sqrt(1.0 + line.slope * line.slope);
  const double off = p.border_offset_px + 1;
  // Along (-kv, -1) upwards, scaled to `off` from the line; not where the two borders are
  // near parallel (no checker looks so).
  const double skew = std::fabs(1.0 - line.slope * kv);
  const bool along_kv = kv_measured && skew > 0.3;
  const double off_v = along_kv ? off * norm / skew : off / norm;
  const double off_u = along_kv ? -kv * off_v : off * line.slope / norm;
  const int sign = dir < 0 ? 1 : -1;  // left of Ih red is above H_GS, right of it below
  bool ok = true;
  auto contrast = [&](int u) {
    const double v = line.mean_across + line.slope * (u - line.mean_along);
    const int ua = RoundToInt(u + off_u), va = RoundToInt(v - off_v);  // above
    const int ub = RoundToInt(u - off_u), vb = RoundToInt(v + off_v);  // below
    if (std::min(ua, ub) < u0 || std::max(ua, ub) >= u1 || va < v0 || vb >= v1) {
      ok = false;
      return 0.0;
    }
    return static_cast<double>(sign * (q.RedMinusGreen(ua, va) - q.RedMinusGreen(ub, vb)));
  };
  const double inside = (contrast(end_u) + contrast(end_u - dir) + contrast(end_u - 2 * dir)) / 3;
  if (!ok || !(inside > 0)) return std::nan("");
  // From two columns inside the end outwards: the first step across half the level. Beyond
  // a few columns the trace stopped short (a paint that no longer classifies, fading in
  // uneven light, while its contrast goes on): the level is then re-measured 4 to 6
  // columns inside each column, so that the end is a step from the paint's own level there.
  double level = inside;
  double prev = contrast(end_u - 2 * dir);
  for (int k = -1; ok && (kBeyondTrace || k <= kTraceEndColumns); ++k) {
    const int u = end_u + k * dir;
    if (kBeyondTrace && k > kTraceEndColumns)
      level = (contrast(u - 4 * dir) + contrast(u - 5 * dir) + contrast(u - 6 * dir)) / 3;
    const double half = 0.5 * level;
    const double c = contrast(u);
    if (!ok) break;
    if (kBeyondTrace && !(level > kMinBeyondTraceLevel * inside)) break;
    if (prev >= half && c < half) {
      const double crossing = (u - dir) + dir * (prev - half) / (prev - c);
      // Columns first .. first + dir (2 kEndWindowColumns - 1), inside to outside; each
      // pixel covers [u - 1/2, u + 1/2], so a sharp end at x sums to |x - first| + 1/2.
      const int first = dir > 0 ? static_cast<int>(std::floor(crossing)) - (kEndWindowColumns - 1)
                                : static_cast<int>(std::ceil(crossing)) + (kEndWindowColumns - 1);
      double covered = 0;
      for (int j = 0; j < 2 * kEndWindowColumns; ++j) covered += contrast(first + dir * j);
      if (!ok) return std::nan("");
      return first + dir * (covered / level - 0.5);
    }
    prev = c;
  }
  return std::nan("");
}

// su between the sub-pixel ends of H_GS (DetectorParams::subpixel_ends), when both are
// seen: `near` with each end within kTraceEndColumns of the trace's, `beyond` (where a near
// end is missing) with that end sought as far as the contrast goes. NaN: not seen. `fit`
// is the border's, as FitBorder made it.
struct SuByEnds {
  double near_px = std::nan("");
  double beyond_px = std::nan("");
};
template <class ClassQuery>
SuByEnds MeasureSuByEnds(const DetectorParams& p, const ClassQuery& q, const BorderFit& fit,
                         bool beyond_trace, int origin_u, int origin_v, const ImageView& view,
                         const Detection& d) {
  SuByEnds su;
  const int u1 = origin_u + view.width_px, v1 = origin_v + view.height_px;
  const auto near = [&](int end_u, int dir) {
    return SubpixelEnd<false>(q, p, fit.line, d.kv, d.kv_measured, end_u, dir, origin_u, origin_v,
                              u1, v1);
  };
  const auto far = [&](int end_u, int dir) {
    return SubpixelEnd<true>(q, p, fit.line, d.kv, d.kv_measured, end_u, dir, origin_u, origin_v,
                             u1, v1);
  };
  const auto length = [](double left, double right) {
    return std::isfinite(left) && std::isfinite(right) && right > left ? right - left
                                                                       : std::nan("");
  };
  const double left = near(fit.min_u, -1), right = near(fit.max_u, +1);
  su.near_px = length(left, right);
  if (beyond_trace && !(std::isfinite(left) && std::isfinite(right))) {
    su.beyond_px = length(std::isfinite(left) ? left : far(fit.min_u, -1),
                          std::isfinite(right) ? right : far(fit.max_u, +1));
  }
  return su;
}

// ... with the vertical border's slope as measured, or, unmeasured, either as a roll would
// turn it (perpendicular to H_GS) or as perspective leaves it (upright): a checker fits one.
template <class ClassQuery>
bool BlocksAreAChecker(const ClassQuery& q, const DetectorParams& p, const Detection& d,
                       bool against_plate, bool ends_beyond_trace, int u0, int v0, int u1, int v1) {
  const auto with = [&](double kv) {
    return BlocksAreACheckerWith(q, p, d, kv, against_plate, ends_beyond_trace, u0, v0, u1, v1);
  };
  if (d.kv_measured) return with(d.kv);
  return with(-d.kh) || with(0.0);
}

// Beside the checker, at plate points (+-1.2, b) for b in {-0.5, -0.25, 0.25, 0.5}, at
// most two of the eight pixels are red or green: the benchmark sits on a plate. (A red and
// a green patch on a wall of one of the colours can make a checker's crossing.)
template <class ClassQuery>
bool PlateAroundTheChecker(const ClassQuery& q, const Detection& d, int u0, int v0, int u1,
                           int v1) {
  const double kv = d.kv_measured ? d.kv : -d.kh;
  int coloured = 0;
  for (const int sx : {-1, 1}) {
    for (const double y : {-0.5, -0.25, 0.25, 0.5}) {
      const PlatePixel px(d, kv, 1.2 * sx, y);
      if (!px.Inside(u0, v0, u1, v1)) continue;
      coloured += q.Red(px.u, px.v) || q.Green(px.u, px.v);
    }
  }
  return coloured <= 2;
}

// A found detection whose blocks are not a checker's (DetectorParams::check_blocks; the
// second look's always, against the plate).
template <class ClassQuery>
void CheckBlocks(const DetectorParams& p, const ClassQuery& q, bool second_look,
                 bool ends_beyond_trace, int origin_u, int origin_v, const ImageView& view,
                 Detection& d) {
  if (!d.found() || !(p.check_blocks || second_look)) return;
  const int u1 = origin_u + view.width_px, v1 = origin_v + view.height_px;
  if (!BlocksAreAChecker(q, p, d, second_look, ends_beyond_trace, origin_u, origin_v, u1, v1) ||
      (p.check_plate && !PlateAroundTheChecker(q, d, origin_u, origin_v, u1, v1))) {
    d.status = DetectStatus::kNotAChecker;
  }
}

// su from H_GS's ends, then the block check. An su whose ends reach beyond the trace's
// stands only where the blocks it puts the points in pass; else, and without the block
// check, su and the check are as the trace's ends give them (within kTraceEndColumns).
template <class ClassQuery>
void MeasureSuAndCheckBlocks(const DetectorParams& p, const ClassQuery& q, const BorderFit& fit,
                             bool second_look, int origin_u, int origin_v, const ImageView& view,
                             Detection& d) {
  if (d.found() && p.subpixel_ends) {
    const bool checked = p.check_blocks || second_look;
    const SuByEnds su = MeasureSuByEnds(p, q, fit, checked, origin_u, origin_v, view, d);
    if (std::isfinite(su.beyond_px)) {
      Detection beyond = d;
      beyond.su_px = su.beyond_px;
      beyond.su_subpixel = true;
      CheckBlocks(p, q, second_look, true, origin_u, origin_v, view, beyond);
      if (beyond.found()) {
        d = beyond;
        return;
      }
    }
    if (std::isfinite(su.near_px)) {
      d.su_px = su.near_px;
      d.su_subpixel = true;
    }
  }
  CheckBlocks(p, q, second_look, false, origin_u, origin_v, view, d);
}

// The whole pipeline on one view whose pixel (0, 0) is (origin_u, origin_v) of the frame.
// Everything after the candidate search works in frame coordinates, so that a window and
// the full frame do the same arithmetic and agree bit for bit.
Detection DetectInView(Detector::Workspace& ws, const ImageView& image, int origin_u, int origin_v,
                       bool second_look) {
  Detection d;
  d.second_look = second_look;
  ws.chosen = -1;
  ws.chosen_group.clear();
  ws.border_points.clear();
  ws.vertical_points.clear();
  const DetectorParams& p = ws.params;
  // The second look keeps the first's red mask (its red is the same) and tests green at
  // the pixels the checks ask about, as the portable level always does: no second pass over
  // the frame's pixels (its searches over the mask remain: some 33 us on a VGA frame with
  // much red and no benchmark).
  ws.red_first = ws.simd == SimdLevel::kScalar || second_look;
  if (ws.impl == DetectorImpl::kFast && !second_look) ClassifyIntoMasks(ws, image);
  ws.offset = p.check_offset_px;
  ws.chosen = SearchAndGroup(ws, image, origin_u, origin_v, p.min_group_size);
  int min_group = p.min_group_size;
  // Too blurred or skewed for the check offset: the large one; too far (or too pale): the
  // smaller ones, largest first; all on the same classification. A search's outcome stands
  // unless a later one's largest group reaches that one's TN.
  // (The large offset only where the first search had candidates: a checker whose blurred
  // borders leave few squares at check_offset_px leaves some.)
  const bool first_had_candidates = !ws.candidates.empty();
  for (int next = p.NextCheckOffsetPx(p.check_offset_px);
       next > 0 && (ws.chosen < 0 || 4 * ws.groups[ws.chosen].count < min_group);
       next = p.NextCheckOffsetPx(next)) {
    if (next > p.check_offset_px && !first_had_candidates) continue;
    // The outcome so far kept aside (swapped: both reserved, nothing allocated).
    ws.first_candidates.swap(ws.candidates);
    ws.first_groups.swap(ws.groups);
    const int first_chosen = ws.chosen;
    const bool first_exceeded = ws.capacity_exceeded;
    const int first_offset = ws.offset;
    ws.offset = next;
    const int next_min_group = p.MinGroupSizeAt(next);
    ws.chosen = SearchAndGroup(ws, image, origin_u, origin_v, next_min_group);
    if (ws.chosen >= 0 && 4 * ws.groups[ws.chosen].count >= next_min_group) {
      min_group = next_min_group;
    } else {
      ws.candidates.swap(ws.first_candidates);
      ws.groups.swap(ws.first_groups);
      ws.chosen = first_chosen;
      ws.capacity_exceeded = first_exceeded;
      ws.offset = first_offset;
    }
  }
  d.num_candidates = static_cast<int>(ws.candidates.size());
  d.check_offset_px = ws.offset;
  if (ws.chosen < 0) {
    d.status = DetectStatus::kNoCandidates;
    d.capacity_exceeded = ws.capacity_exceeded;
    return d;
  }
  d.num_groups = static_cast<int>(ws.groups.size());
  FillFromGroup(ws, ws.chosen, d);
  if (d.ng < min_group) {
    d.status = DetectStatus::kGroupTooSmall;
  } else if (ws.impl == DetectorImpl::kReference || ws.red_first) {
    // The portable level (and a second look) has no green mask: its traces classify the
    // pixels they read.
    const PixelQuery query{{&image, origin_u, origin_v}, ws.rule};
    const BorderFit fit = TraceAndFit(ws.params, query, Transposed<PixelQuery>{query},
                                      ws.border_points, ws.vertical_points, origin_u, origin_v,
                                      origin_u + image.width_px, origin_v + image.height_px, d);
    MeasureSuAndCheckBlocks(p, query, fit, second_look, origin_u, origin_v, image, d);
  } else {
    const MaskQuery query{
        {&image, origin_u, origin_v}, ws.red_bits.data(), ws.green_bits.data(), ws.words_per_row};
    const BorderFit fit = TraceAndFit(ws.params, query, Transposed<MaskQuery>{query},
                                      ws.border_points, ws.vertical_points, origin_u, origin_v,
                                      origin_u + image.width_px, origin_v + image.height_px, d);
    MeasureSuAndCheckBlocks(p, query, fit, second_look, origin_u, origin_v, image, d);
  }
  d.capacity_exceeded = ws.capacity_exceeded;
  return d;
}

// The least a ratio falls to when adapted to a frame's white balance.
constexpr double kAdaptedRatioFloor = 1.1;

// The first look, and when it finds nothing the second (DetectorParams::second_look): the
// second's result when it finds the benchmark, else the first's (whose status says why
// the paints' wedge missed it; the diagnostics are then the second's).
Detection DetectInViewLooks(Detector::Workspace& ws, const ImageView& frame, const ImageView& image,
                            int origin_u, int origin_v) {
  Detection first = DetectInView(ws, image, origin_u, origin_v, false);
  const DetectorParams& p = ws.params;
  if (first.found() || !p.second_look) return first;
  const ColourRule first_rule = ws.rule;
  // The first look's rule (red as its masks hold it) with the second look's green, adapted
  // to the frame's light as the first look's (white_balance), or with
  // second_look_white_balance to the frame's greys, floored at 1 rather than 1.1: the plate
  // test, not a floor, keeps it from clutter.
  const bool balance = p.second_look_white_balance;
  const WhiteBalance wb =
      balance && !p.white_balance
          ? EstimateWhiteBalance(frame, p.white_balance_step_px, p.white_balance_max_gain)
          : ws.white_balance;
  const ColourRule green =
      AdaptColourRule(ws.base_second_rule, wb, balance ? 1.0 : kAdaptedRatioFloor);
  ws.rule.green_over_red_q5 = green.green_over_red_q5;
  ws.rule.green_over_blue_q5 = green.green_over_blue_q5;
  ws.rule.green_min = green.green_min;
  Detection second = DetectInView(ws, image, origin_u, origin_v, true);
  ws.rule = first_rule;
  return second.found() ? second : first;
}

// This frame's colour rule: the parameters' adapted to the white balance of the whole
// frame (a window's search classifies as the frame's would).
void PrepareFrameRule(Detector::Workspace& ws, const ImageView& frame) {
  const DetectorParams& p = ws.params;
  ws.white_balance = p.white_balance ? EstimateWhiteBalance(frame, p.white_balance_step_px,
                                                            p.white_balance_max_gain)
                                     : WhiteBalance{};
  const ColourRule rule = AdaptColourRule(ws.base_rule, ws.white_balance, kAdaptedRatioFloor);
  if (rule == ws.rule) return;
  ws.rule = rule;
  // Only the portable level reads the tables (4 x 256 bisections: a few microseconds).
  if (ws.impl == DetectorImpl::kFast && ws.simd == SimdLevel::kScalar) {
    ws.portable_rule = rule == ws.base_rule ? ws.base_portable_rule : MakePortableRule(rule);
  }
}

void SetWhiteBalance(const Detector::Workspace& ws, Detection& d) {
  d.white_balance_r = ws.white_balance.gain_r;
  d.white_balance_b = ws.white_balance.gain_b;
}

double MicrosecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Detector::Detector(const DetectorParams& params, DetectorImpl impl)
    : Detector(params, impl, DetectCpuSimdLevel()) {}

Detector::Detector(const DetectorParams& params, DetectorImpl impl, SimdLevel simd)
    : ws_(std::make_unique<Workspace>()) {
  const std::vector<std::string> errors = params.Validate();
  if (!errors.empty()) {
    std::string message = "invalid detector parameters: ";
    for (std::size_t i = 0; i < errors.size(); ++i) message += (i ? "; " : "") + errors[i];
    util::FailInvalidArgument(message);
  }
  const std::vector<SimdLevel> levels = AvailableSimdLevels();
  if (std::find(levels.begin(), levels.end(), simd) == levels.end()) {
    util::FailInvalidArgument(std::string("SIMD level ") + ToString(simd) +
                              " is not supported by this CPU or build");
  }
  ws_->params = params;
  ws_->base_rule = params.colour_rule();
  ws_->base_portable_rule = MakePortableRule(ws_->base_rule);
  ws_->rule = ws_->base_rule;
  ws_->base_second_rule = params.second_look_rule();
  ws_->portable_rule = ws_->base_portable_rule;
  ws_->impl = impl;
  ws_->simd = impl == DetectorImpl::kFast ? simd : SimdLevel::kScalar;
  if (impl == DetectorImpl::kFast && simd == SimdLevel::kScalar) {
    ws_->red_pair_offsets = MakeRedPairOffsets(ws_->base_portable_rule);
  }
  ws_->candidates.reserve(static_cast<std::size_t>(params.max_candidates));
  ws_->groups.reserve(static_cast<std::size_t>(params.max_groups));
  if (params.small_check_offset_px > 0 || params.large_check_offset_px > params.check_offset_px) {
    ws_->first_candidates.reserve(static_cast<std::size_t>(params.max_candidates));
    ws_->first_groups.reserve(static_cast<std::size_t>(params.max_groups));
  }
  ws_->chosen_group.reserve(static_cast<std::size_t>(params.max_candidates));
  Reserve(640, 480);
}

Detector::~Detector() = default;
Detector::Detector(Detector&&) noexcept = default;
Detector& Detector::operator=(Detector&&) noexcept = default;

void Detector::Reserve(int width_px, int height_px) { ws_->Grow(width_px, height_px); }

Detection Detector::Detect(const ImageView& image) {
  const auto start = std::chrono::steady_clock::now();
  if (image.Check() != ImageViewError::kOk) {
    Detection d;
    d.status = DetectStatus::kInvalidImage;
    return d;
  }
  ws_->Grow(image.width_px, image.height_px);
  PrepareFrameRule(*ws_, image);
  Detection d = DetectInViewLooks(*ws_, image, image, 0, 0);
  SetWhiteBalance(*ws_, d);
  d.time_us = MicrosecondsSince(start);
  return d;
}

Detection Detector::DetectTracked(const ImageView& image, const Detection& previous) {
  const auto start = std::chrono::steady_clock::now();
  if (!previous.found() || image.Check() != ImageViewError::kOk) return Detect(image);
  // A previous detection that places the benchmark outside this frame, or is not finite
  // (a caller's own, or a corrupt one), says nothing about where to look: the whole frame.
  // Checked before any conversion to int, which would be undefined beyond int's range.
  const double uh = previous.uh_px, vh = previous.vh_px, su = previous.su_px;
  if (!(uh >= 0.0 && uh < image.width_px && vh >= 0.0 && vh < image.height_px && su > 0.0 &&
        su < 1e6)) {
    return Detect(image);
  }
  const DetectorParams& p = ws_->params;
  const double largest = std::max(image.width_px, image.height_px);
  const int half = static_cast<int>(std::min(
      largest,
      std::max<double>(p.tracking_min_half_size_px, std::ceil(p.tracking_window_scale * su))));
  const int u_px = static_cast<int>(uh), v_px = static_cast<int>(vh);  // >= 0: floor
  int u0 = std::max(0, u_px - half);
  int u1 = std::min(image.width_px, u_px + half + 1);
  const int v0 = std::max(0, v_px - half);
  const int v1 = std::min(image.height_px, v_px + half + 1);
  if (image.format == PixelFormat::kYuyv) {
    u0 &= ~1;
    u1 = std::min(image.width_px, (u1 + 1) & ~1);
  }
  if (u1 - u0 < 2 * p.check_offset_px || v1 - v0 < 2 * p.check_offset_px) return Detect(image);

  ws_->Grow(image.width_px, image.height_px);
  PrepareFrameRule(*ws_, image);
  const ImageView window = image.Crop(u0, v0, u1 - u0, v1 - v0);
  Detection d = DetectInViewLooks(*ws_, image, window, u0, v0);
  SetWhiteBalance(*ws_, d);
  bool inside = d.found();
  if (inside) {
    // Whatever decided the result must lie clear of the window's cut edges, or a pixel
    // outside could have changed it: the chosen group (with its grouping radius and the
    // check offset) and both ends of the border trace (with the gap it may bridge).
    const CandidateGroup& grp = ws_->groups[ws_->chosen];
    const int offset_px = std::max(p.check_offset_px, d.check_offset_px);
    const int group_margin = p.group_radius_px + offset_px + 1;
    // (the sub-pixel ends look up to 4 columns past the outermost points).
    const int trace_margin = p.border_max_gap_px + 2 + (p.subpixel_ends ? 5 : 0);
    const int row_margin = p.border_offset_px + p.border_search_rows + 1;
    const int w = window.width_px, h = window.height_px;
    // Frame coordinates below are taken relative to the window.
    const bool cut_left = u0 > 0, cut_right = u1 < image.width_px;
    const bool cut_top = v0 > 0, cut_bottom = v1 < image.height_px;
    if (cut_left && grp.min_u - u0 < group_margin) inside = false;
    if (cut_top && grp.min_v - v0 < group_margin) inside = false;
    if (cut_right && grp.max_u - u0 + offset_px > w - 1 - group_margin) inside = false;
    if (cut_bottom && grp.max_v - v0 + offset_px > h - 1 - group_margin) inside = false;
    // Points within margin_u / margin_v of a cut edge: the trace there may have been
    // stopped, or its search and refinement cut, by the window.
    const auto near_cut = [&](const std::vector<PointPx>& points, int margin_u, int margin_v) {
      for (const PointPx& pt : points) {
        if (cut_left && pt.u < static_cast<float>(u0 + margin_u)) return true;
        if (cut_right && pt.u > static_cast<float>(u0 + w - 1 - margin_u)) return true;
        if (cut_top && pt.v < static_cast<float>(v0 + margin_v)) return true;
        if (cut_bottom && pt.v > static_cast<float>(v0 + h - 1 - margin_v)) return true;
      }
      return false;
    };
    // H_GS is traced along u and searched along v, the vertical border the other way.
    if (near_cut(ws_->border_points, trace_margin, row_margin)) inside = false;
    if (near_cut(ws_->vertical_points, row_margin, trace_margin)) inside = false;
    // The block (and plate) check looks up to reach px from Ih: clear of the cut edges too.
    if (p.check_blocks || d.second_look) {
      const double slope = std::max(std::fabs(d.kh), d.kv_measured ? std::fabs(d.kv) : 0.0);
      // The plate's points lie at 1.2 beside and above the checker, 0.6 along it.
      const double reach =
          d.second_look ? 0.5 * d.su_px * (1.2 + 1.2 * slope) + 2.0
                        : 0.5 * d.su_px * ((p.check_plate ? 1.2 : 0.65) + 0.65 * slope) + 2.0;
      if ((cut_left && d.uh_px - reach < u0) || (cut_right && d.uh_px + reach > u1 - 1) ||
          (cut_top && d.vh_px - reach < v0) || (cut_bottom && d.vh_px + reach > v1 - 1)) {
        inside = false;
      }
    }
  }
  if (!inside) {
    Detection full = Detect(image);
    full.time_us = MicrosecondsSince(start);
    return full;
  }
  d.tracked = true;
  d.time_us = MicrosecondsSince(start);
  return d;
}

const std::vector<PointPx>& Detector::chosen_group() const { return ws_->chosen_group; }
const std::vector<PointPx>& Detector::border_points() const { return ws_->border_points; }
const std::vector<PointPx>& Detector::vertical_border_points() const {
  return ws_->vertical_points;
}
const DetectorParams& Detector::params() const { return ws_->params; }
DetectorImpl Detector::impl() const { return ws_->impl; }
SimdLevel Detector::simd_level() const { return ws_->simd; }

}  // namespace mdock::vision
