// The paper's docking conditions: the entry condition of Remark 3 and the success
// condition of section 3.4.
#pragma once

namespace mdock::geometry {

struct EntryTolerances {
  double du_px = 5.0;   // tolerance margin of uh
  double dk = 0.02;     // tolerance margin of kh
  double seu_px = 203;  // su criterion at the criterion distance de
};

// Eq. 7: kh in (-dk, dk), uh in (W/2 - du, W/2 + du) and su >= seu.
bool EntryConditionHolds(double uh_px, double kh, double su_px, int image_width_px,
                         const EntryTolerances& tol);

struct SuccessMargin {
  double lhs_cm = 0.0;  // be cos|dalpha| / 2
  double rhs_cm = 0.0;  // |dxe| + bc / 2
  bool succeeds() const { return lhs_cm > rhs_cm; }
};

// Eq. 8: be cos|dalpha| / 2 > |dxe| + bc / 2.
SuccessMargin DockingSuccessMargin(double entrance_width_cm, double child_width_cm, double dxe_cm,
                                   double dalpha_rad);

}  // namespace mdock::geometry
