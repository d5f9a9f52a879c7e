// Parameters of the benchmark detector (section 3.1), with defaults and validation.
#pragma once

#include <string>
#include <vector>

#include "mdock/util/fields.hpp"
#include "mdock/vision/colour_rule.hpp"

namespace mdock::vision {

struct DetectorParams {
  // Candidate check: pixel (u, v) red, (u + o, v) green, (u + o, v + o) red, (u, v + o) green.
  int check_offset_px = 8;
  // TN: the chosen candidate group must hold at least this many pixel points (NG counts
  // four per passing check, so 32 means 8 passing squares).
  int min_group_size = 32;
  // A passing pixel joins the nearest group whose centroid lies within this distance
  // (Chebyshev, pixels); otherwise it starts a new group.
  int group_radius_px = 8;
  // Lateral border point: (u, v - b) and (u, v + b) are red and green (left of Ih) or
  // green and red (right of Ih).
  int border_offset_px = 2;
  // Rows searched above and below the border row predicted from the previous column.
  int border_search_rows = 4;
  // Columns in a row without a border point before a side's search stops.
  int border_max_gap_px = 2;
  // Each side of Ih must give at least this many border points, or H_GS is not seen.
  int min_border_points_per_side = 3;
  // The border points must fit a line to this RMS (pixels), or what was traced is not
  // one straight H_GS (stripes under perspective, clutter).
  double max_fit_rms_px = 1.2;
  // Loose colour attributes: see ColourRule.
  double dominance_ratio = 1.5;
  int min_intensity = 40;
  // Fixed capacities, so that a frame never allocates: candidate pixels kept and groups.
  int max_candidates = 8192;
  int max_groups = 512;
  // Tracking: the window around the previous Ih spans this many times the previous su
  // (and at least tracking_min_half_size_px) on each side.
  double tracking_window_scale = 1.5;
  int tracking_min_half_size_px = 48;

  // The one description of the fields (util/fields.hpp): names, ranges.
  template <class Archive>
  void Serialize(Archive& a) {
    using util::In;
    a.Field("check_offset_px", check_offset_px, In(1, 64));
    a.Field("min_group_size", min_group_size, In(1, 1 << 20));
    a.Field("group_radius_px", group_radius_px, In(1, 256));
    a.Field("border_offset_px", border_offset_px, In(1, 32));
    a.Field("border_search_rows", border_search_rows, In(0, 64));
    a.Field("border_max_gap_px", border_max_gap_px, In(0, 64));
    a.Field("min_border_points_per_side", min_border_points_per_side, In(1, 4096));
    a.Field("max_fit_rms_px", max_fit_rms_px, In(0.0, 1000.0));
    a.Field("dominance_ratio", dominance_ratio, In(1.0, 4.0));
    a.Field("min_intensity", min_intensity, In(0, 255));
    a.Field("max_candidates", max_candidates, In(1, 1 << 22));
    a.Field("max_groups", max_groups, In(1, 1 << 16));
    a.Field("tracking_window_scale", tracking_window_scale, In(0.5, 100.0));
    a.Field("tracking_min_half_size_px", tracking_min_half_size_px, In(8, 16384));
  }

  // Every problem, one message each, naming the field; empty when valid.
  std::vector<std::string> Validate() const { return util::ValidateFields(*this); }
  ColourRule colour_rule() const { return ColourRule::FromRatio(dominance_ratio, min_intensity); }
};

}  // namespace mdock::vision
