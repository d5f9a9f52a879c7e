#include "mdock/geometry/precision.hpp"

#include <cmath>
#include <limits>

#include "mdock/geometry/docking_conditions.hpp"

namespace mdock::geometry {

double SubTeamCentreVariance(double check_offset_px) {
  return check_offset_px * check_offset_px / 12.0;
}

double UhStdDevBound(double duf_px2, double min_group_size) {
  return std::sqrt(4.0 * duf_px2 / min_group_size);
}

double BorderRowVariance(double border_offset_px) {
  return border_offset_px * border_offset_px / 3.0;
}

double SlopeStdDev(double dvi_px2, int su_px) {
  // No column, no fitted slope. (A loop over i <= su_px overflowed for su_px = INT_MAX.)
  if (su_px < 1) return std::numeric_limits<double>::quiet_NaN();
  // sum_{i=1..n} (i - n/2)^2 = n (n^2 + 2) / 12, in double.
  const double n = su_px;
  return std::sqrt(dvi_px2 / (n * (n * n + 2.0) / 12.0));
}

double HeadingOffsetBoundRad(double eu_px, double du_px, int width_px, int height_px,
                             double fov_diagonal_rad, double optical_deviation_rad) {
  const double half_diagonal_px = 0.5 * std::hypot(width_px, height_px);
  return std::atan((3.0 * eu_px + du_px) / half_diagonal_px * std::tan(0.5 * fov_diagonal_rad) +
                   std::tan(optical_deviation_rad));
}

double LateralOffsetBound(double criterion_distance, double heading_offset_bound_rad) {
  return criterion_distance * std::tan(heading_offset_bound_rad);
}

double EntryAngleOffsetBoundRad(double criterion_distance, double benchmark_height, double tilt_rad,
                                double ek, double dk, double dxe_bound) {
  const double slope_bound = 3.0 * ek + dk;
  const double h_sec = benchmark_height / std::cos(tilt_rad);
  return std::atan((criterion_distance + benchmark_height * std::tan(tilt_rad)) /
                   std::fabs(h_sec / slope_bound - std::fabs(dxe_bound)));
}

PrecisionReport AnalysePrecision(const PrecisionInputs& in) {
  PrecisionReport r{};
  r.duf_px2 = SubTeamCentreVariance(in.check_offset_px);
  r.eu_px = UhStdDevBound(r.duf_px2, in.min_group_size);
  r.dvi_px2 = BorderRowVariance(in.border_offset_px);
  r.ek = SlopeStdDev(r.dvi_px2, in.seu_px);
  r.heading_offset_bound_rad = HeadingOffsetBoundRad(r.eu_px, in.du_px, in.width_px, in.height_px,
                                                     in.fov_diagonal_rad, in.optical_deviation_rad);
  r.dxe_bound_cm = LateralOffsetBound(in.criterion_distance_cm, r.heading_offset_bound_rad);
  r.dalpha_bound_rad = EntryAngleOffsetBoundRad(in.criterion_distance_cm, in.benchmark_height_cm,
                                                in.tilt_rad, r.ek, in.dk, r.dxe_bound_cm);
  const SuccessMargin m = DockingSuccessMargin(in.entrance_width_cm, in.child_width_cm,
                                               r.dxe_bound_cm, r.dalpha_bound_rad);
  r.eq8_lhs_cm = m.lhs_cm;
  r.eq8_rhs_cm = m.rhs_cm;
  r.feasible = m.succeeds();
  return r;
}

}  // namespace mdock::geometry
