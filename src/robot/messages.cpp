#include "mdock/robot/messages.hpp"

#include <limits>

#include "mdock/util/angles.hpp"

namespace mdock::robot {

double RangeScan::BearingRad(int i) const {
  return beams > 0 ? util::WrapToPi(2.0 * util::kPi * i / beams) : 0.0;
}

double RangeScan::NearestM(double* bearing_rad) const {
  double nearest_m = std::numeric_limits<double>::infinity();
  double bearing = 0.0;
  for (int i = 0; i < beams && i < kMaxBeams; ++i) {
    if (range_m[i] < nearest_m) {  // false for NaN: a broken beam is ignored
      nearest_m = range_m[i];
      bearing = BearingRad(i);
    }
  }
  if (bearing_rad) *bearing_rad = bearing;
  return nearest_m;
}

}  // namespace mdock::robot
