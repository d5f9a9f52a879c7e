// What a robot's computer is configured with, in SI units (metres, radians, seconds):
// its camera, the paper's eq. 7 tolerances and criterion distance, the detector, the
// team's bodies, the named safety margins and the task machines' tuning. mdock::config
// builds it from the YAML (where the paper's cm and degrees stay); the task machines'
// parameters follow from it and a calibration by ChildTaskParamsFor / MotherTaskParamsFor.
#pragma once

#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/robot/team_geometry.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fields.hpp"
#include "mdock/vision/detector_params.hpp"

namespace mdock::robot {

// The margins the robots keep from the station, each with its reason.
struct SafetyMargins {
  // The gate circle lies this far outside the circle the station's entrance corners sweep
  // when the mother turns: outside it the child is clear of the walls. With the child's
  // gate band (0.04 m, where it waits for her) the waiting child stays 0.04 m outside the
  // sweep, beyond sweep_clearance_m.
  double gate_margin_m = 0.08;
  // The mother does not turn while her ring sees a robot within this of her sweep.
  double sweep_clearance_m = 0.02;
  // A child waiting for her grant holds its front this far outside the gate.
  double standoff_beyond_gate_m = 0.25;
  // The mother holds still once the child is this far inside the gate circle (its front
  // is then near or between the walls, which her turn would sweep into it).
  double mother_hold_inside_gate_m = 0.02;
  // Directed: the child's front stops this short of the benchmark's plate, with the whole
  // child on the platform.
  double directed_stop_margin_m = 0.015;

  template <class Archive>
  void Serialize(Archive& a) {
    const util::Range margin = util::In(0.0, 1.0);
    a.Field("gate_margin_m", gate_margin_m, margin);
    a.Field("mother_hold_inside_gate_m", mother_hold_inside_gate_m, margin);
    a.Field("directed_stop_margin_m", directed_stop_margin_m, margin);
    a.Field("sweep_clearance_m", sweep_clearance_m, margin);
    a.Field("standoff_beyond_gate_m", standoff_beyond_gate_m, util::In(0.0, 10.0));
  }
};

struct RobotConfig {
  // The child's camera: pinhole intrinsics (W, H and the diagonal field of view) and its
  // upward tilt theta.
  geometry::CameraIntrinsics camera =
      geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * util::kRadPerDeg);
  double tilt_rad = 15.0 * util::kRadPerDeg;
  // Eq. 7: du, dk, and de (seu comes from the calibration).
  double tolerance_u_px = 5.0;
  double tolerance_k = 0.02;
  double criterion_distance_m = 0.22;
  vision::DetectorParams detector;
  TeamGeometry team;
  SafetyMargins margins;
  double camera_rate_hz = 15.0;    // frames per second: the mother steps at this rate too
  double max_task_time_s = 180.0;  // the child's whole task, from its first step
  // The child commands zero when no frame has come for this long (its watchdog).
  double input_timeout_s = 0.2;
  // The child's id in a team (1, 2, ...): it docks only when the mother grants it. 0: a
  // child alone, always granted.
  int child_id = 0;
  int child_priority = 0;  // its requests' priority (the mother's `priority` policy)
  // Frames between a frame's capture and the command it drives: 0 acts on each frame as
  // it comes (a robot); the simulator's profiles model a slower board with 1.
  int pipeline_latency_frames = 0;
  // The task machines' tuning (the YAML's control section); the fields that follow from
  // the camera, the calibration and the bodies are filled in by *TaskParamsFor.
  control::ChildTaskParams child;
  control::MotherTaskParams mother;

  // The nominal camera of section 2: theta and h.
  geometry::CameraMount mount() const { return {tilt_rad, BenchmarkHeightAboveCameraM(team)}; }
  // Every problem with the values themselves, one line each; empty when usable.
  std::vector<std::string> Validate() const;
};

// The child's task parameters: the tuning with the camera, the mount, eq. 7, the
// calibration, the gate (the sweep of the station plus gate_margin_m), the directed
// distance (de less the camera's distance to the plate and directed_stop_margin_m) and the
// whole-task limit max_task_time_s.
control::ChildTaskParams ChildTaskParamsFor(const RobotConfig& config,
                                            const control::Calibration& calibration,
                                            control::DockingMode mode);

// The mother's: the tuning with seu and where she holds still (su of a head-on view
// mother_hold_inside_gate_m inside the gate, over seu).
control::MotherTaskParams MotherTaskParamsFor(const RobotConfig& config,
                                              const control::Calibration& calibration,
                                              control::DockingMode mode);

// The margins against the child's gate band, one line each (prefix + the field): a child
// waiting in its band must stand outside what the mother's ring treats as her sweep, or
// she could never turn to align it.
std::vector<std::string> MarginProblems(const SafetyMargins& margins,
                                        const control::ChildTaskParams& child,
                                        const std::string& prefix);

// The circle the station's entrance corners sweep about the mother's centre when she turns.
double SweepRadiusM(const RobotConfig& config);
// The gate circle's radius about the mother's centre: the sweep plus gate_margin_m.
double GateRadiusM(const RobotConfig& config);

}  // namespace mdock::robot
