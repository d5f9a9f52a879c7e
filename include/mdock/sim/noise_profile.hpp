// What separates the simulated robots from ideal ones: sensor, actuator and link errors.
// Named profiles ("realistic", "harsh", "ideal") live in config/world.yaml.
#pragma once

#include <string>
#include <vector>

#include "mdock/sim/diff_drive.hpp"
#include "mdock/util/fields.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {

struct NoiseProfile {
  // Camera image.
  double pixel_noise_sigma = 4.0;  // additive Gaussian, 8-bit units
  double gain_min = 0.6;           // per-trial light gain, uniform in [min, max]
  double gain_max = 1.3;
  double colour_cast = 0.15;  // per-trial, per channel: uniform in [1 - c, 1 + c]
  double blur_max_px = 1.0;   // per-trial Gaussian blur sigma, uniform in [0, max]
  int latency_frames = 1;     // frames between capture and the command it drives
  // Camera mounting, per trial: yaw, pitch and roll each uniform in +-angle, the position
  // each uniform in +-offset.
  double mount_angle_error_deg = 1.0;
  double mount_offset_error_mm = 3.0;
  // Wheels: each wheel's speed is off by a per-trial bias (uniform in +-bias) and by a
  // fresh Gaussian error of this relative sigma every control step.
  double wheel_speed_noise = 0.05;
  double wheel_speed_bias = 0.02;
  // Wheels on the floor, which the encoders do not see (the odometry takes every wheel's
  // turn at the nominal radius): each wheel's true radius is the nominal one
  // x (1 + U[-e, e]), per trial, and each wheel loses a fraction U[0, s] of its travel to
  // slip, fresh every control step. Off in the realistic profile.
  double wheel_radius_error_fraction = 0.0;
  double wheel_slip_max_fraction = 0.0;
  // The features link from child to mother.
  double link_loss = 0.05;         // probability a message is lost
  double link_delay_min_ms = 0.0;  // delay uniform in [min, max]
  double link_delay_max_ms = 50.0;

  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    a.Field("pixel_noise_sigma", pixel_noise_sigma, In(0.0, 64.0));
    a.Field("gain_min", gain_min, In(0.0, 4.0, Bound::kOpen, Bound::kClosed));
    a.Field("gain_max", gain_max, In(gain_min, 4.0));
    a.Field("colour_cast", colour_cast, In(0.0, 1.0, Bound::kClosed, Bound::kOpen));
    a.Field("blur_max_px", blur_max_px, In(0.0, 10.0));
    a.Field("latency_frames", latency_frames, In(0.0, 30.0));
    a.Field("mount_angle_error_deg", mount_angle_error_deg, In(0.0, 10.0));
    a.Field("mount_offset_error_mm", mount_offset_error_mm, In(0.0, 50.0));
    a.Field("wheel_speed_noise", wheel_speed_noise, In(0.0, 0.5));
    a.Field("wheel_speed_bias", wheel_speed_bias, In(0.0, 0.5));
    a.Field("wheel_radius_error_fraction", wheel_radius_error_fraction, In(0.0, 0.5));
    a.Field("wheel_slip_max_fraction", wheel_slip_max_fraction, In(0.0, 0.5));
    a.Field("link_loss", link_loss, In(0.0, 1.0, Bound::kClosed, Bound::kOpen));
    a.Field("link_delay_min_ms", link_delay_min_ms, In(0.0, 10000.0));
    a.Field("link_delay_max_ms", link_delay_max_ms, In(link_delay_min_ms, 10000.0));
  }

  // Every problem, named under prefix ("profiles.realistic").
  std::vector<std::string> Validate(const std::string& prefix) const {
    return util::ValidateFields(*this, prefix);
  }
};

// Every error off.
NoiseProfile IdealProfile();
// The defaults above.
NoiseProfile RealisticProfile();
// Every error larger than realistic's, and the wheels slip and are off in radius.
NoiseProfile HarshProfile();

// One robot's per-trial wheel constants: each wheel's speed bias and true radius / nominal - 1.
struct WheelTrialDraws {
  double bias_left = 0.0, bias_right = 0.0;
  double radius_left = 0.0, radius_right = 0.0;
};

// A control step's wheel errors: the trial's bias plus fresh noise (two Normal() draws from
// noise, left then right) and the radius with fresh slip (two from slip, left then right).
WheelErrors DrawWheelErrors(const NoiseProfile& p, const WheelTrialDraws& trial,
                            util::Random& noise, util::Random& slip);

}  // namespace mdock::sim
