// Where the mother asks a deployed child to park: a pose in her frame M (x forward, y to
// her left, yaw from her x axis, counter-clockwise), given with a Deploy goal.
#pragma once

namespace mdock::control {

struct ParkTarget {
  bool given = false;  // false: the child parks beside the entry (park_lateral_m)
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

}  // namespace mdock::control
