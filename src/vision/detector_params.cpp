#include "mdock/vision/detector_params.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace mdock::vision {

namespace {

void RequireRange(std::vector<std::string>& errors, const char* name, double value, double lo,
                  double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream msg;
    msg << name << ": must be in [" << lo << ", " << hi << "], got " << value;
    errors.push_back(msg.str());
  }
}

}  // namespace

std::vector<std::string> DetectorParams::Validate() const {
  std::vector<std::string> e;
  RequireRange(e, "check_offset_px", check_offset_px, 1, 64);
  RequireRange(e, "min_group_size", min_group_size, 1, 1 << 20);
  RequireRange(e, "group_radius_px", group_radius_px, 1, 256);
  RequireRange(e, "border_offset_px", border_offset_px, 1, 32);
  RequireRange(e, "border_search_rows", border_search_rows, 0, 64);
  RequireRange(e, "border_max_gap_px", border_max_gap_px, 0, 64);
  RequireRange(e, "min_border_points_per_side", min_border_points_per_side, 1, 4096);
  RequireRange(e, "max_fit_rms_px", max_fit_rms_px, 0.0, 1000.0);
  RequireRange(e, "dominance_ratio", dominance_ratio, 1.0, 4.0);
  RequireRange(e, "min_intensity", min_intensity, 0, 255);
  RequireRange(e, "max_candidates", max_candidates, 1, 1 << 22);
  RequireRange(e, "max_groups", max_groups, 1, 1 << 16);
  RequireRange(e, "tracking_window_scale", tracking_window_scale, 0.5, 100.0);
  RequireRange(e, "tracking_min_half_size_px", tracking_min_half_size_px, 8, 16384);
  return e;
}

}  // namespace mdock::vision
