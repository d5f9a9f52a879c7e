// The image features the child steers by and sends to the mother (section 2).
#pragma once

#include "mdock/geometry/camera.hpp"
#include "mdock/vision/detection.hpp"

namespace mdock::control {

// One frame's measurement of the benchmark: Ih = (uh, vh), the imaged slope kh of H_GS
// and its horizontal pixel length su. Meaningless unless found.
struct Features {
  bool found = false;
  double uh_px = 0.0;
  double vh_px = 0.0;
  double kh = 0.0;
  double su_px = 0.0;
};

// The detector's result as features (found only when the detection is). kh is measured
// against the checker's imaged vertical border, which cancels the camera's roll (a 1 deg
// mounting roll adds 0.017 to the raw kh, as much as eq. 7's dk): the roll is the angle from
// the vertical border the nominal camera would image at Ih to the measured one
// (geometry::RollFromVerticalSlope). The raw kh when the vertical border was not measured.
Features FeaturesFromDetection(const vision::Detection& d, const geometry::CameraIntrinsics& camera,
                               double tilt_rad);

// Found, with every value finite and su positive: what the controllers may act on.
bool FeaturesUsable(const Features& f);

}  // namespace mdock::control
