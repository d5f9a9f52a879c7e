// The precision analysis of section 3.4 (eqs. 9-16), as pure functions.
#pragma once

namespace mdock::geometry {

// Eq. 9: variance of a sub-team centre uniform over an o x o square, (1/o^2) int int
// (u - o/2)^2 du dv = o^2 / 12 (16/3 for o = 8).
double SubTeamCentreVariance(double check_offset_px);

// Eq. 10: Eu <= sqrt(4 Duf / TN).
double UhStdDevBound(double duf_px2, double min_group_size);

// Eq. 13: variance of a border row uniform over +-b, (1 / 2b) int (v^2) dv = b^2 / 3
// (4/3 for b = 2).
double BorderRowVariance(double border_offset_px);

// Eq. 14: Ek ~= sqrt(Dvi / sum_{i=1..su} (i - su/2)^2) = sqrt(12 Dvi / (su (su^2 + 2)));
// NaN (no slope fitted) for su < 1.
double SlopeStdDev(double dvi_px2, int su_px);

// Eq. 11: |d_eps| <= arctan((3 Eu + du) / (sqrt(H^2 + W^2) / 2) tan(theta_f / 2) + tan(d_delta)).
double HeadingOffsetBoundRad(double eu_px, double du_px, int width_px, int height_px,
                             double fov_diagonal_rad, double optical_deviation_rad);

// Eq. 12: |dxe| < de (tan of the eq. 11 bound), in the unit of de.
double LateralOffsetBound(double criterion_distance, double heading_offset_bound_rad);

// Eq. 16: |dalpha| < arctan((de + h tan theta) / |h sec theta / (3 Ek + dk) - |dxe||),
// with kx ~= ky. de, h and dxe in one unit.
double EntryAngleOffsetBoundRad(double criterion_distance, double benchmark_height, double tilt_rad,
                                double ek, double dk, double dxe_bound);

struct PrecisionInputs {
  double check_offset_px = 8;          // o, of the candidate check
  double min_group_size = 32;          // TN
  double border_offset_px = 2;         // b, of the lateral border check
  int width_px = 640;                  // W
  int height_px = 480;                 // H
  double fov_diagonal_rad = 0.0;       // theta_f
  double optical_deviation_rad = 0.0;  // d_delta
  double du_px = 5;                    // tolerance margins of eq. 7
  double dk = 0.02;
  int seu_px = 203;
  double criterion_distance_cm = 22;  // de
  double benchmark_height_cm = 23;    // h
  double tilt_rad = 0.0;              // theta
  double entrance_width_cm = 19;      // be
  double child_width_cm = 17;         // bc
};

struct PrecisionReport {
  double duf_px2, eu_px, dvi_px2, ek;
  double heading_offset_bound_rad;
  double dxe_bound_cm, dalpha_bound_rad;
  double eq8_lhs_cm, eq8_rhs_cm;
  bool feasible;
};

// Eqs. 9-16 and 8 in the order of section 4.1.
PrecisionReport AnalysePrecision(const PrecisionInputs& in);

}  // namespace mdock::geometry
