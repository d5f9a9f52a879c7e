#include "mdock/control/mother_control_law.hpp"

#include <algorithm>
#include <cmath>

namespace mdock::control {

double NormalisedSlope(const MotherGains& g, double kh, double su_px, double seu_px) {
  const double scale = su_px > 0.0 ? std::min(seu_px / su_px, g.max_su_scale) : g.max_su_scale;
  return kh * scale;
}

double AlignOmega(const MotherGains& g, double kh, double su_px, double seu_px) {
  // su or seu not finite: no scale to trust (NormalisedSlope takes max_su_scale for a NaN
  // su, and seu / su saturates there for an infinite seu).
  if (!std::isfinite(su_px) || !std::isfinite(seu_px)) return 0.0;
  const double kh_n = NormalisedSlope(g, kh, su_px, seu_px);
  if (!std::isfinite(kh_n) || std::fabs(kh_n) < g.dead_band) return 0.0;
  const double magnitude =
      std::clamp(g.k_align_radps * std::fabs(kh_n), g.min_omega_radps, g.max_omega_radps);
  return kh_n < 0.0 ? magnitude : -magnitude;
}

}  // namespace mdock::control
