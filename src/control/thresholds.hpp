// Private: the task machines' threshold tests on sums of dt and of odometry.
#pragma once

namespace mdock::control::detail {

// Elapsed times are sums of dt: a threshold of 1 s is reached after 10 steps of 0.1 s.
inline bool Elapsed(double elapsed_s, double limit_s) {
  constexpr double kTimeEpsS = 1e-9;
  return elapsed_s >= limit_s - kTimeEpsS;
}

// Likewise for odometry sums.
inline bool Reached(double distance_m, double limit_m) {
  constexpr double kDistanceEpsM = 1e-9;
  return distance_m >= limit_m - kDistanceEpsM;
}

}  // namespace mdock::control::detail
