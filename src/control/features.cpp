#include "mdock/control/features.hpp"

#include <cmath>

#include "mdock/geometry/benchmark_projection.hpp"

namespace mdock::control {

Features FeaturesFromDetection(const vision::Detection& d, const geometry::CameraIntrinsics& camera,
                               double tilt_rad) {
  Features f;
  f.found = d.found();
  if (!f.found) return f;
  f.uh_px = d.uh_px;
  f.vh_px = d.vh_px;
  f.su_px = d.su_px;
  f.kh = d.kv_measured
             ? geometry::RollCorrectedSlope(
                   d.kh, geometry::RollFromVerticalSlope(camera, tilt_rad, d.uh_px, d.vh_px, d.kv))
             : d.kh;
  return f;
}

bool FeaturesUsable(const Features& f) {
  return f.found && std::isfinite(f.uh_px) && std::isfinite(f.vh_px) && std::isfinite(f.kh) &&
         std::isfinite(f.su_px) && f.su_px > 0.0;
}

}  // namespace mdock::control
