// What separates the simulated robots from ideal ones: sensor, actuator and link errors.
// Named profiles ("realistic", "ideal") live in config/world.yaml.
#pragma once

#include <string>
#include <vector>

namespace mdock::sim {

struct NoiseProfile {
  // Camera image.
  double pixel_noise_sigma = 4.0;     // additive Gaussian, 8-bit units
  double gain_min = 0.6;              // per-trial light gain, uniform in [min, max]
  double gain_max = 1.3;
  double colour_cast = 0.15;          // per-trial, per channel: uniform in [1 - c, 1 + c]
  double blur_max_px = 1.0;           // per-trial Gaussian blur sigma, uniform in [0, max]
  int latency_frames = 1;             // frames between capture and the command it drives
  // Camera mounting, per trial: yaw, pitch and roll each uniform in +-angle, the position
  // each uniform in +-offset.
  double mount_angle_error_deg = 1.0;
  double mount_offset_error_mm = 3.0;
  // Wheels: each wheel's speed is off by a per-trial bias (uniform in +-bias) and by a
  // fresh Gaussian error of this relative sigma every control step.
  double wheel_speed_noise = 0.05;
  double wheel_speed_bias = 0.02;
  // The features link from child to mother.
  double link_loss = 0.05;            // probability a message is lost
  double link_delay_min_ms = 0.0;     // delay uniform in [min, max]
  double link_delay_max_ms = 50.0;

  std::vector<std::string> Validate(const std::string& prefix) const;
};

// Every error off.
NoiseProfile IdealProfile();
// The defaults above.
NoiseProfile RealisticProfile();

}  // namespace mdock::sim
