// Parameters of the benchmark detector (section 3.1), with defaults and validation.
#pragma once

#include <string>
#include <vector>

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

  // Every problem, one message each, naming the field; empty when valid.
  std::vector<std::string> Validate() const;
  ColourRule colour_rule() const { return ColourRule::FromRatio(dominance_ratio, min_intensity); }
};

}  // namespace mdock::vision
