// The one definition of pi and of the degree, for every unit that converts angles.
#pragma once

namespace mdock::util {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace mdock::util
