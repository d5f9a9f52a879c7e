// Private: the steps of section 3.1 that the reference and the fast detector share, so
// that the two differ only in how they classify pixels and find candidate pixels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mask_classify.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/white_balance.hpp"

namespace mdock::vision {

struct Candidate {
  std::int32_t u, v;        // corner pixel of a passing four-pixel square
  std::int32_t group = -1;  // set by JoinNearestGroup; -1 when dropped for capacity
};

// The candidate search's two checks: the paper's axis-aligned four points, or those
// turned by 45 deg (DetectorParams::rotated_check), which DetectInView runs only where
// the axis-aligned check's largest group falls short.
enum class CheckPass { kAxisAligned, kRotated };

struct CandidateGroup {
  std::int64_t sum_u = 0, sum_v = 0;
  std::int32_t count = 0;
  std::int32_t min_u = 0, max_u = 0, min_v = 0, max_v = 0;
};

struct Detector::Workspace {
  DetectorParams params;
  ColourRule base_rule;                        // the parameters' colour model
  PortableRule base_portable_rule;             // as the portable kernel's tables
  ColourRule rule;                             // this frame's: base_rule adapted to the light
  PortableRule portable_rule;                  // the frame's rule as the portable kernel's table
  ColourRule base_second_rule;                 // the second look's (its green wider)
  WhiteBalance white_balance;                  // this frame's
  std::vector<std::uint8_t> red_pair_offsets;  // the portable kernel's RGB/BGR table (64 KiB)
  DetectorImpl impl = DetectorImpl::kFast;
  SimdLevel simd = SimdLevel::kScalar;

  // Fast path: one bit per pixel, words_per_row 64-bit words a row, for red and green.
  std::vector<std::uint64_t> red_bits, green_bits;
  int words_per_row = 0;
  int capacity_width = 0, capacity_height = 0;

  // Candidates from the red mask, green tested pixel by pixel (FindCandidatesRedFirst):
  // the portable level's way, and every level's in the second look.
  bool red_first = false;
  int offset = 0;  // the check offset of the search that ran
  // Which of the checks a candidate search runs (the rotated one appends to the list).
  CheckPass pass = CheckPass::kAxisAligned;
  std::vector<Candidate> candidates;   // capacity params.max_candidates
  std::vector<CandidateGroup> groups;  // capacity params.max_groups
  // The first search's, while the search at the small offset runs (the same capacities).
  std::vector<Candidate> first_candidates;
  std::vector<CandidateGroup> first_groups;
  int chosen = -1;  // index of the chosen group, -1 if none
  std::vector<PointPx> chosen_group, border_points;
  std::vector<PointPx> vertical_points;  // the vertical border's points, above then below Ih
  bool capacity_exceeded = false;

  void Grow(int width_px, int height_px);
  // Appends a candidate unless the capacity is reached.
  void AddCandidate(int u, int v) {
    if (candidates.size() < candidates.capacity()) {
      candidates.push_back(Candidate{u, v, -1});
    } else {
      capacity_exceeded = true;
    }
  }
};

// The group whose centroid lies nearest (u, v) (Chebyshev) and within radius, the first on
// ties; -1 when none. Integer arithmetic (distance num / den compared by cross products).
// Group: anything with sum_u, sum_v and count (the streaming detector's are smaller).
template <class Group>
int NearestGroup(const Group* groups, int num_groups, std::int64_t u, std::int64_t v,
                 std::int64_t radius) {
  int best = -1;
  std::int64_t best_num = 0, best_den = 1;
  for (int g = 0; g < num_groups; ++g) {
    const std::int64_t n = groups[g].count;
    const std::int64_t du = std::llabs(u * n - groups[g].sum_u);
    const std::int64_t dv = std::llabs(v * n - groups[g].sum_v);
    const std::int64_t num = std::max(du, dv);
    if (num > radius * n) continue;
    if (best < 0 || num * best_den < best_num * n) {
      best = g;
      best_num = num;
      best_den = n;
    }
  }
  return best;
}

// One candidate of the raster order into ws.groups: it joins the group whose centroid is
// nearest (Chebyshev) if within radius, else starts a new one. Integer arithmetic, so the
// groups depend on nothing but the candidate list; a detector fed row by row groups as
// the whole-frame one does.
void JoinNearestGroup(Detector::Workspace& ws, Candidate& c);

// Index of the largest group (the first on ties), or -1.
int ChooseGroup(const Detector::Workspace& ws);

// std::lround for pixel coordinates (|x| < 2^31), without its library call: the traces
// round once per border point.
inline int RoundToInt(double x) {
  const int i = static_cast<int>(x);  // towards zero; x - i is exact
  const double frac = x - i;
  return frac >= 0.5 ? i + 1 : (frac <= -0.5 ? i - 1 : i);
}

// Sub-pixel row of the red/green border in column u near `row`: where R - G crosses
// halfway between its values on the solid colour either side (on a Transposed query: the
// sub-pixel column of the vertical border in a row). The run of passing rows is
// centred on the unclassified band between the blocks, which leans towards the colour
// that classifies less readily; the halfway crossing does not, for any symmetric blur.
template <class ClassQuery>
double RefineBorderRow(const ClassQuery& query, int u, double row, int b, int v_begin, int v_end) {
  const int centre = RoundToInt(row);
  const int top = centre - b - 1, bottom = centre + b + 1;
  if (top < v_begin || bottom >= v_end) return row;
  const int d_top = query.RedMinusGreen(u, top);
  const int d_bottom = query.RedMinusGreen(u, bottom);
  if (d_top == d_bottom) return row;
  // 2 d(v) - (d_top + d_bottom) changes sign at the crossing; integers, so exact.
  const int sum = d_top + d_bottom;
  int prev = 2 * d_top - sum;
  for (int v = top + 1; v <= bottom; ++v) {
    const int cur = 2 * query.RedMinusGreen(u, v) - sum;
    if ((prev < 0) != (cur < 0) || cur == 0) {
      if (cur == prev) return v;
      return (v - 1) + static_cast<double>(prev) / (prev - cur);
    }
    prev = cur;
  }
  return row;
}

// The centre of the run of passing rows in [v_lo, v_hi] of column u nearest v_pred (the
// first on ties); false when no row passes. A row v passes when (u, v - b) and (u, v + b)
// are red and green (dir -1) or green and red (dir +1). A query that keeps its runs
// instead of pixels (the streaming detector's) overloads this.
template <class ClassQuery>
bool NearestRunCentre(const ClassQuery& query, int u, int v_lo, int v_hi, int dir, int b,
                      double v_pred, double* centre) {
  double best_dist = std::numeric_limits<double>::infinity();
  int run_start = -1;
  for (int v = v_lo; v <= v_hi + 1; ++v) {
    bool pass = false;
    if (v <= v_hi) {
      pass = dir < 0 ? (query.Red(u, v - b) && query.Green(u, v + b))
                     : (query.Green(u, v - b) && query.Red(u, v + b));
    }
    if (pass && run_start < 0) run_start = v;
    if (!pass && run_start >= 0) {
      const double run_centre = 0.5 * (run_start + v - 1);
      const double dist = std::fabs(run_centre - v_pred);
      if (dist < best_dist) {
        best_dist = dist;
        *centre = run_centre;
      }
      run_start = -1;
    }
  }
  return best_dist < std::numeric_limits<double>::infinity();
}

// Traces H_GS from Ih along one side (dir -1 left, +1 right) column by column, inside
// [u_begin, u_end) x [v_begin, v_end) in frame coordinates, starting skip_steps columns
// out from Ih, and appends the lateral border points (u, v) to out (as query.ToPoint(u, v)).
// Until its first point the border is looked for on the line through Ih with slope
// `initial_slope` (dv/du), then near the last point found.
// `query` answers Red(u, v), Green(u, v) and RedMinusGreen(u, v). Returns how many points
// it appended. On a Transposed query (u and v swapped throughout) it traces the vertical
// border row by row instead: dir -1 up (red left of it), +1 down (green left).
template <class ClassQuery, class Points>
int TraceBorder(const ClassQuery& query, int u_begin, int v_begin, int u_end, int v_end,
                const DetectorParams& p, double uh, double vh, int dir, int skip_steps,
                double initial_slope, Points& out) {
  const int b = p.border_offset_px;
  const int w = p.border_search_rows;
  int u = static_cast<int>(std::floor(uh)) + (dir < 0 ? -skip_steps : 1 + skip_steps);
  double v_pred = vh;
  int gap = 0;
  int found = 0;
  for (; u >= u_begin && u < u_end; u += dir) {
    if (found == 0 && initial_slope != 0.0) v_pred = vh + initial_slope * (u - uh);
    const int centre = RoundToInt(v_pred);
    const int v_lo = std::max(v_begin + b, centre - w);
    const int v_hi = std::min(v_end - 1 - b, centre + w);
    double best = 0.0;
    if (NearestRunCentre(query, u, v_lo, v_hi, dir, b, v_pred, &best)) {
      best = RefineBorderRow(query, u, best, b, v_begin, v_end);
      if (out.size() < out.capacity()) {
        out.push_back(query.ToPoint(static_cast<float>(u), static_cast<float>(best)));
      }
      v_pred = best;
      gap = 0;
      ++found;
    } else if (++gap > p.border_max_gap_px + (found == 0 ? p.check_offset_px : 0)) {
      // Next to Ih the vertical border, tilted under roll or perspective, can hide H_GS
      // from the first columns: the first point may lie up to a check offset further out.
      break;
    }
  }
  return found;
}

// Fills uh, vh, ng and the chosen group's points from the chosen group.
void FillFromGroup(Detector::Workspace& ws, int group_index, Detection& d);
// Its uh, vh and ng alone.
void FillCentreFromGroup(std::int64_t sum_u, std::int64_t sum_v, int count, int check_offset_px,
                         Detection& d);

// Least-squares line through points read as (along, across): (u, v), or (v, u) when
// `transposed`; across = mean_across + slope (along - mean_along), with the RMS of the
// across residuals. Needs two distinct `along` values.
struct LineFit {
  double mean_along = 0.0, mean_across = 0.0;
  double slope = 0.0;
  double rms_px = 0.0;
};
template <class Points>
LineFit FitLine(const Points& pts, bool transposed) {
  const auto along = [transposed](const PointPx& p) { return transposed ? p.v : p.u; };
  const auto across = [transposed](const PointPx& p) { return transposed ? p.u : p.v; };
  const double n = static_cast<double>(pts.size());
  LineFit fit;
  for (const PointPx& p : pts) {
    fit.mean_along += along(p);
    fit.mean_across += across(p);
  }
  fit.mean_along /= n;
  fit.mean_across /= n;
  double s_xy = 0.0, s_xx = 0.0;
  for (const PointPx& p : pts) {
    s_xy += (along(p) - fit.mean_along) * (across(p) - fit.mean_across);
    s_xx += (along(p) - fit.mean_along) * (along(p) - fit.mean_along);
  }
  fit.slope = s_xy / s_xx;
  double sq = 0.0;
  for (const PointPx& p : pts) {
    const double r = across(p) - (fit.mean_across + fit.slope * (along(p) - fit.mean_along));
    sq += r * r;
  }
  fit.rms_px = std::sqrt(sq / n);
  return fit;
}

// The fitted H_GS and the columns of its outermost border points.
struct BorderFit {
  LineFit line;
  int min_u = 0, max_u = 0;
};

// Fits kh (eq. 5) and su from the lateral border points; sets the status. Returns the fit
// (default when a side had too few points).
template <class Points>
BorderFit FitBorder(const DetectorParams& params, const Points& pts, Detection& d) {
  BorderFit b;
  if (d.border_left < params.min_border_points_per_side ||
      d.border_right < params.min_border_points_per_side) {
    d.status = DetectStatus::kTooFewBorderPoints;
    return b;
  }
  const auto [min_it, max_it] = std::minmax_element(
      pts.begin(), pts.end(), [](const PointPx& p, const PointPx& q) { return p.u < q.u; });
  b.line = FitLine(pts, /*transposed=*/false);
  b.min_u = static_cast<int>(min_it->u);
  b.max_u = static_cast<int>(max_it->u);
  const LineFit& fit = b.line;
  d.kh = fit.slope;  // eq. 5
  d.fit_rms_px = fit.rms_px;
  d.su_px = static_cast<double>(static_cast<int>(max_it->u - min_it->u) + 1);
  // Steeper than max_border_tilt_deg: the border nearer the vertical, not H_GS.
  const bool too_steep =
      std::fabs(std::atan(d.kh)) * (180.0 / 3.14159265358979323846) > params.max_border_tilt_deg;
  const double max_rms = std::min(params.max_fit_rms_px, params.max_fit_rms_per_su * d.su_px);
  d.status =
      d.fit_rms_px <= max_rms && !too_steep ? DetectStatus::kFound : DetectStatus::kPoorBorderFit;
  return b;
}

// Fits kv from the vertical border's points (above, below: how many of them lie on each
// side of Ih) and sets kh_roll_corrected; leaves kv 0, so kh_roll_corrected = kh, when the
// vertical border was not seen on both sides or does not fit one line.
template <class Points>
void FitVerticalBorder(const DetectorParams& params, const Points& pts, int above, int below,
                       Detection& d) {
  d.vertical_points = above + below;
  d.kv = 0.0;
  d.kv_measured = false;
  d.vertical_fit_rms_px = 0.0;
  if (above >= params.min_border_points_per_side && below >= params.min_border_points_per_side) {
    const LineFit fit = FitLine(pts, /*transposed=*/true);
    d.vertical_fit_rms_px = fit.rms_px;
    if (fit.rms_px <= params.max_fit_rms_px) {
      d.kv = fit.slope;
      d.kv_measured = true;
    }
  }
  // tan(atan(kh) + atan(kv)): a camera roll r adds r to atan(kh) and -r to atan(kv)
  // (DetectorAccuracy.RollCorrectedSlopeIsInvariantToCameraRoll); (kh + kv) / (1 - kh kv)
  // is exactly kh when kv = 0.
  d.kh_roll_corrected = (d.kh + d.kv) / (1.0 - d.kh * d.kv);
}

// Rows next to H_GS that the vertical trace skips: where the pixels it reads,
// up to border_search_rows + border_offset_px + 1 columns either side of the vertical
// border, may still see H_GS, tilted by kh, or its blur.
int VerticalTraceSkipRows(const DetectorParams& p, double kh);

// The rotated check's arm for a check offset o: round(o / sqrt 2), where the axis-aligned
// square's corners lie from its centre.
constexpr int RotatedArm(int o) { return (o * 181 + 128) >> 8; }
// Whether the rotated check runs at offset o: asked for, and o even (its candidates are
// kept as the axis-aligned square whose centre they share, at corner = centre - o / 2).
inline bool RotatedCheckRuns(const DetectorParams& p, int o) {
  return p.rotated_check && o % 2 == 0 && o <= p.check_offset_px;
}

// Candidate search of each implementation at ws.offset, appended to ws.candidates: for
// ws.pass kAxisAligned the axis-aligned check in raster order, for kRotated (where
// RotatedCheckRuns) the rotated check with red above and below in raster order of its
// centres, then with green above and below.
void FindCandidatesReference(Detector::Workspace& ws, const ImageView& image);
void ClassifyIntoMasks(Detector::Workspace& ws, const ImageView& image);
void FindCandidatesFromMasks(Detector::Workspace& ws, int width_px, int height_px);
// The portable level's: from the red mask alone (ClassifyIntoMasks fills only it there),
// green tested at the two pixels of each red pair; the same candidates in the same order.
void FindCandidatesRedFirst(Detector::Workspace& ws, const ImageView& image);

// Pixels of a view addressed in frame coordinates; what both class queries share. At is
// always inlined: the traces and the sub-pixel steps read a few pixels per border point,
// and a call each (GCC stops inlining it once detector.cpp grows) cost the bench 5 %.
struct FramePixels {
  const ImageView* image;
  int origin_u, origin_v;  // frame coordinates of the view's pixel (0, 0)
  [[gnu::always_inline]] Rgb At(int u, int v) const {
    return DecodePixel(*image, u - origin_u, v - origin_v);
  }
  int RedMinusGreen(int u, int v) const {
    const Rgb c = At(u, v);
    return c.r - c.g;
  }
  static PointPx ToPoint(float u, float v) { return PointPx{u, v}; }
};

// The reference path: classifies each pixel it is asked about.
struct PixelQuery : FramePixels {
  ColourRule rule;
  MainComponent ComponentAt(int u, int v) const {
    const Rgb c = At(u, v);
    return ClassifyPixel(c.r, c.g, c.b, rule);
  }
  bool Red(int u, int v) const { return ComponentAt(u, v) == MainComponent::kRed; }
  bool Green(int u, int v) const { return ComponentAt(u, v) == MainComponent::kGreen; }
};

// The fast path: reads the bit masks, and the pixels only for the sub-pixel refinement.
struct MaskQuery : FramePixels {
  const std::uint64_t* red;
  const std::uint64_t* green;
  int words_per_row;
  bool Red(int u, int v) const { return Bit(red, u - origin_u, v - origin_v); }
  bool Green(int u, int v) const { return Bit(green, u - origin_u, v - origin_v); }
  bool Bit(const std::uint64_t* plane, int u, int v) const {
    return (plane[static_cast<std::size_t>(v) * words_per_row + (u >> 6)] >> (u & 63)) & 1u;
  }
};

// A class query with u and v swapped, so that TraceBorder, written for H_GS column by
// column, traces the vertical border row by row, and its points come out as (u, v).
template <class ClassQuery>
struct Transposed {
  const ClassQuery& query;
  bool Red(int a, int b) const { return query.Red(b, a); }
  bool Green(int a, int b) const { return query.Green(b, a); }
  int RedMinusGreen(int a, int b) const { return query.RedMinusGreen(b, a); }
  static PointPx ToPoint(float a, float b) { return PointPx{b, a}; }
};

// H_GS traced both ways from Ih and fitted, then (when found) the vertical border: the
// same trace on `transposed`, the query with u and v swapped. Points: std::vector or
// util::FixedVector of PointPx, with room reserved (a trace never grows it). Returns H_GS's
// fit.
template <class ClassQuery, class TransposedQuery, class Points>
BorderFit TraceAndFit(const DetectorParams& params, const ClassQuery& query,
                      const TransposedQuery& transposed, Points& border_points,
                      Points& vertical_points, int u_begin, int v_begin, int u_end, int v_end,
                      Detection& d) {
  border_points.clear();
  d.border_left = TraceBorder(query, u_begin, v_begin, u_end, v_end, params, d.uh_px, d.vh_px, -1,
                              0, 0.0, border_points);
  d.border_right = TraceBorder(query, u_begin, v_begin, u_end, v_end, params, d.uh_px, d.vh_px, +1,
                               0, 0.0, border_points);
  const BorderFit fit = FitBorder(params, border_points, d);
  d.kh_roll_corrected = d.kh;
  if (!d.found()) return fit;
  // The vertical border, row by row: the same trace on the transposed frame, looked for
  // first where the perpendicular of H_GS runs (du/dv = -kh: a turned benchmark's,
  // skip rows out, lies skip |kh| columns aside).
  const int skip = VerticalTraceSkipRows(params, d.kh);
  vertical_points.clear();
  const int above = TraceBorder(transposed, v_begin, u_begin, v_end, u_end, params, d.vh_px,
                                d.uh_px, -1, skip, -d.kh, vertical_points);
  const int below = TraceBorder(transposed, v_begin, u_begin, v_end, u_end, params, d.vh_px,
                                d.uh_px, +1, skip, -d.kh, vertical_points);
  FitVerticalBorder(params, vertical_points, above, below, d);
  return fit;
}

}  // namespace mdock::vision
