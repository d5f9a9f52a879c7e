#include "mdock/vision/detector_params.hpp"

#include "mdock/util/range_check.hpp"

namespace mdock::vision {

std::vector<std::string> DetectorParams::Validate() const {
  std::vector<std::string> e;
  using util::CheckRange;
  CheckRange(e, "check_offset_px", check_offset_px, 1, 64);
  CheckRange(e, "min_group_size", min_group_size, 1, 1 << 20);
  CheckRange(e, "group_radius_px", group_radius_px, 1, 256);
  CheckRange(e, "border_offset_px", border_offset_px, 1, 32);
  CheckRange(e, "border_search_rows", border_search_rows, 0, 64);
  CheckRange(e, "border_max_gap_px", border_max_gap_px, 0, 64);
  CheckRange(e, "min_border_points_per_side", min_border_points_per_side, 1, 4096);
  CheckRange(e, "max_fit_rms_px", max_fit_rms_px, 0.0, 1000.0);
  CheckRange(e, "dominance_ratio", dominance_ratio, 1.0, 4.0);
  CheckRange(e, "min_intensity", min_intensity, 0, 255);
  CheckRange(e, "max_candidates", max_candidates, 1, 1 << 22);
  CheckRange(e, "max_groups", max_groups, 1, 1 << 16);
  CheckRange(e, "tracking_window_scale", tracking_window_scale, 0.5, 100.0);
  CheckRange(e, "tracking_min_half_size_px", tracking_min_half_size_px, 8, 16384);
  return e;
}

}  // namespace mdock::vision
