// The one definition of pi and of the degree, for every unit that converts angles.
#pragma once

#include <cmath>

namespace mdock::util {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;

// The angle wrapped into (-pi, pi]: the one wrap of every heading, yaw and angle error.
inline double WrapToPi(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace mdock::util
