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
  p.wheel_radius_error_fraction = 0.0;
  p.wheel_slip_max_fraction = 0.0;
  p.link_loss = 0.0;
  p.link_delay_min_ms = p.link_delay_max_ms = 0.0;
  return p;
}

NoiseProfile RealisticProfile() { return NoiseProfile{}; }

NoiseProfile HarshProfile() {
  NoiseProfile p;
  p.pixel_noise_sigma = 8.0;
  p.gain_min = 0.4;
  p.gain_max = 1.6;
  p.colour_cast = 0.25;
  p.blur_max_px = 2.0;
  p.latency_frames = 2;
  p.mount_angle_error_deg = 2.0;
  p.mount_offset_error_mm = 5.0;
  // The motor controllers' errors as realistic's.
  p.wheel_speed_noise = 0.05;
  p.wheel_speed_bias = 0.02;
  p.wheel_radius_error_fraction = 0.02;
  p.wheel_slip_max_fraction = 0.05;
  p.link_loss = 0.2;
  p.link_delay_min_ms = 0.0;
  p.link_delay_max_ms = 100.0;
  return p;
}

WheelErrors DrawWheelErrors(const NoiseProfile& p, const WheelTrialDraws& trial,
                            util::Random& noise, util::Random& slip) {
  WheelErrors e;
  e.left = trial.bias_left + p.wheel_speed_noise * noise.Normal();
  e.right = trial.bias_right + p.wheel_speed_noise * noise.Normal();
  e.left_ground =
      WheelGroundFactor(trial.radius_left, slip.Uniform(0.0, p.wheel_slip_max_fraction));
  e.right_ground =
      WheelGroundFactor(trial.radius_right, slip.Uniform(0.0, p.wheel_slip_max_fraction));
  return e;
}

}  // namespace mdock::sim
