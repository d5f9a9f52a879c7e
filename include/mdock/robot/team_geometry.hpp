// The team's bodies as the robots' own laws need them, in SI units: where the mother's
// station and benchmark are, and the child's size and camera position. The simulator
// draws and collides the same bodies; both lay the station out with LayOutStation.
#pragma once

namespace mdock::robot {

struct TeamGeometry {
  double mother_body_length_m = 0.60;      // along her x; the station sticks out behind (-x)
  double mother_body_width_m = 0.50;       // along her y
  double station_depth_m = 0.26;           // length of the walls and the platform
  double station_entrance_width_m = 0.19;  // be, between the walls' inner faces
  double station_wall_thickness_m = 0.02;
  double benchmark_width_m = 0.12;      // length of H_GS
  double benchmark_standoff_m = 0.005;  // plate to the mother's rear face
  double hgs_height_m = 0.20;           // H_GS above the floor
  double child_length_m = 0.20;
  double child_width_m = 0.17;            // bc
  double child_camera_forward_m = 0.095;  // camera ahead of the child's centre
  double child_camera_height_m = 0.08;    // optical centre above the floor
};

// The station in the mother's frame M (x forward, y left; the entrance faces -x).
struct StationLayout {
  double rear_x_m = 0.0;      // the body's rear face
  double entrance_x_m = 0.0;  // the walls' outer ends
  double ih_x_m = 0.0;        // Ih, the centre of H_GS (on the entry axis, y = 0)
};
StationLayout LayOutStation(const TeamGeometry& team);

// h of section 2: H_GS above the camera.
inline double BenchmarkHeightAboveCameraM(const TeamGeometry& team) {
  return team.hgs_height_m - team.child_camera_height_m;
}

}  // namespace mdock::robot
