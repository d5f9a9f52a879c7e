// A differential-drive (unicycle) base with speed and acceleration limits and wheel errors.
#pragma once

#include "mdock/sim/world.hpp"

namespace mdock::sim {

struct DriveLimits {
  double max_speed_mps = 0.3;
  double max_accel_mps2 = 0.6;
  double max_angular_speed_radps = 1.5;
  double max_angular_accel_radps2 = 4.0;
  double wheel_base_m = 0.15;
};

// The child's limits, and the mother's turn-on-the-spot limits, from their specs.
DriveLimits ChildDriveLimits(const config::ChildSpec& child);
DriveLimits MotherTurnLimits(const config::MotherSpec& mother);

struct DriveState {
  Pose2 X_WB;                // the base's pose in the world
  double v_mps = 0.0;        // the motor controllers' speed set-point (accel-limited)
  double omega_radps = 0.0;  // ... and turn rate, counter-clockwise
  // How the base actually moved over the last step.
  double v_actual_mps = 0.0;
  double omega_actual_radps = 0.0;
  // What its wheel encoders measured over the last step: the wheels' turn times the nominal
  // radius. The same as the actual motion unless the wheels slip or their radii are off.
  double v_encoder_mps = 0.0;
  double omega_encoder_radps = 0.0;
};

// The two wheels' errors for one step.
struct WheelErrors {
  // Relative errors of the wheels' speeds (turn = commanded * (1 + e)): the motor
  // controllers', which the encoders see.
  double left = 0.0;
  double right = 0.0;
  // What the encoders do not see: the floor moves each wheel's contact by its turn times
  // the nominal radius times this factor ((true radius / nominal) x (1 - slip)).
  double left_ground = 1.0;
  double right_ground = 1.0;
};

// The ground factor of a wheel: its radius off by radius_error (relative) and a fraction
// slip of its travel lost to the floor.
double WheelGroundFactor(double radius_error, double slip);

// A base turning on the spot, its wheels at -+omega b/2 with these errors: the encoders'
// turn rate relative to the commanded, and the true turn's relative to the encoders'.
double TurnOnTheSpotEncoderGain(const WheelErrors& errors);
double TurnOnTheSpotGroundGain(const WheelErrors& errors);

// The commanded (v, omega), clamped to the limits and moved toward from the current
// velocities by at most the acceleration limits over dt. Pure.
void LimitCommand(const DriveLimits& limits, double v_now, double omega_now, double dt_s,
                  double& v_cmd, double& omega_cmd);

// One step of dt: the velocities follow the command within the limits, each wheel then
// runs off by its error (what the encoders measure) and moves over the floor by its ground
// factor, and the pose integrates the resulting arc exactly.
DriveState StepDrive(const DriveLimits& limits, const DriveState& state, double v_cmd_mps,
                     double omega_cmd_radps, const WheelErrors& errors, double dt_s);

// The pose after driving at constant (v, omega) for dt (the exact arc).
Pose2 IntegrateArc(const Pose2& X_WB, double v_mps, double omega_radps, double dt_s);

}  // namespace mdock::sim
