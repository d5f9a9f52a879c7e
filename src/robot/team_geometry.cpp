#include "mdock/robot/team_geometry.hpp"

namespace mdock::robot {

StationLayout LayOutStation(const TeamGeometry& team) {
  StationLayout s;
  s.rear_x_m = -team.mother_body_length_m / 2.0;
  s.entrance_x_m = s.rear_x_m - team.station_depth_m;
  s.ih_x_m = s.rear_x_m - team.benchmark_standoff_m;
  return s;
}

}  // namespace mdock::robot
