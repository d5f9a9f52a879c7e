#include "mdock/geometry/docking_conditions.hpp"

#include <cmath>

namespace mdock::geometry {

bool EntryConditionHolds(double uh_px, double kh, double su_px, int image_width_px,
                         const EntryTolerances& tol) {
  // W/2 of the paper's continuous image coordinates is (W - 1)/2 in pixel indices.
  // In double: W - 1 in int overflows for W = INT_MIN.
  const double centre_u = 0.5 * (static_cast<double>(image_width_px) - 1.0);
  return std::fabs(kh) < tol.dk && std::fabs(uh_px - centre_u) < tol.du_px && su_px >= tol.seu_px;
}

SuccessMargin DockingSuccessMargin(double entrance_width_cm, double child_width_cm, double dxe_cm,
                                   double dalpha_rad) {
  return SuccessMargin{entrance_width_cm * std::cos(std::fabs(dalpha_rad)) / 2.0,
                       std::fabs(dxe_cm) + child_width_cm / 2.0};
}

}  // namespace mdock::geometry
