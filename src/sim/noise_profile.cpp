#include "mdock/sim/noise_profile.hpp"

#include "mdock/util/range_check.hpp"

namespace mdock::sim {

std::vector<std::string> NoiseProfile::Validate(const std::string& prefix) const {
  using util::Bound;
  using util::CheckRange;
  std::vector<std::string> p;
  const std::string f = prefix + ".";
  CheckRange(p, f + "pixel_noise_sigma", pixel_noise_sigma, 0.0, 64.0);
  CheckRange(p, f + "gain_min", gain_min, 0.0, 4.0, Bound::kOpen, Bound::kClosed);
  CheckRange(p, f + "gain_max", gain_max, gain_min, 4.0);
  CheckRange(p, f + "colour_cast", colour_cast, 0.0, 1.0, Bound::kClosed, Bound::kOpen);
  CheckRange(p, f + "blur_max_px", blur_max_px, 0.0, 10.0);
  CheckRange(p, f + "latency_frames", latency_frames, 0.0, 30.0);
  CheckRange(p, f + "mount_angle_error_deg", mount_angle_error_deg, 0.0, 10.0);
  CheckRange(p, f + "mount_offset_error_mm", mount_offset_error_mm, 0.0, 50.0);
  CheckRange(p, f + "wheel_speed_noise", wheel_speed_noise, 0.0, 0.5);
  CheckRange(p, f + "wheel_speed_bias", wheel_speed_bias, 0.0, 0.5);
  CheckRange(p, f + "link_loss", link_loss, 0.0, 1.0, Bound::kClosed, Bound::kOpen);
  CheckRange(p, f + "link_delay_min_ms", link_delay_min_ms, 0.0, 10000.0);
  CheckRange(p, f + "link_delay_max_ms", link_delay_max_ms, link_delay_min_ms, 10000.0);
  return p;
}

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
