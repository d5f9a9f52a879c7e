#include "mdock/sim/noise_profile.hpp"

#include "mdock/util/range_check.hpp"

namespace mdock::sim {

NoiseProfile IdealProfile() {
  NoiseProfile p;
  p.pixel_noise_sigma = 0.0;
  p.gain_min = p.gain_max = 1.0;
  p.colour_cast = 0.0;
  p.blur_max_px = 0.0;
  p.latency_frames = 0;
  p.mount_angle_error_deg = 0.0;
  p.mount_offset_error_mm = 0.0;
  p.wheel_speed_noise = 0.0;
  p.wheel_speed_bias = 0.0;
  p.link_loss = 0.0;
  p.link_delay_min_ms = p.link_delay_max_ms = 0.0;
  return p;
}

NoiseProfile RealisticProfile() { return NoiseProfile{}; }

}  // namespace mdock::sim
