#include "mdock/sim/diff_drive.hpp"
#include "mdock/util/angles.hpp"

#include <algorithm>
#include <cmath>

namespace mdock::sim {

namespace {

double StepToward(double now, double target, double max_step) {
  return now + std::clamp(target - now, -max_step, max_step);
}

}  // namespace

void LimitCommand(const DriveLimits& limits, double v_now, double omega_now, double dt_s,
                  double& v_cmd, double& omega_cmd) {
  const double v_target = std::clamp(v_cmd, -limits.max_speed_mps, limits.max_speed_mps);
  const double w_target =
      std::clamp(omega_cmd, -limits.max_angular_speed_radps, limits.max_angular_speed_radps);
  v_cmd = StepToward(v_now, v_target, limits.max_accel_mps2 * dt_s);
  omega_cmd = StepToward(omega_now, w_target, limits.max_angular_accel_radps2 * dt_s);
}

Pose2 IntegrateArc(const Pose2& X_WB, double v_mps, double omega_radps, double dt_s) {
  const double dyaw = omega_radps * dt_s;
  const double c = std::cos(X_WB.yaw_rad), s = std::sin(X_WB.yaw_rad);
  double forward = v_mps * dt_s, left = 0.0;
  if (std::abs(dyaw) > 1e-9) {
    const double radius = v_mps / omega_radps;
    forward = radius * std::sin(dyaw);
    left = radius * (1.0 - std::cos(dyaw));
  }
  return {X_WB.x_m + c * forward - s * left, X_WB.y_m + s * forward + c * left,
          util::WrapToPi(X_WB.yaw_rad + dyaw)};
}

DriveState StepDrive(const DriveLimits& limits, const DriveState& state, double v_cmd_mps,
                     double omega_cmd_radps, const WheelErrors& errors, double dt_s) {
  double v = v_cmd_mps, w = omega_cmd_radps;
  LimitCommand(limits, state.v_mps, state.omega_radps, dt_s, v, w);
  // The motor controllers track (v, w) through the wheels, each with its own error.
  const double half_base = limits.wheel_base_m / 2.0;
  const double left = (v - w * half_base) * (1.0 + errors.left);
  const double right = (v + w * half_base) * (1.0 + errors.right);
  // Over the floor: the true radius and the slip, which the encoders do not see.
  const double left_ground = left * errors.left_ground;
  const double right_ground = right * errors.right_ground;
  const double v_actual = (left_ground + right_ground) / 2.0;
  const double w_actual = (right_ground - left_ground) / limits.wheel_base_m;
  DriveState next;
  next.X_WB = IntegrateArc(state.X_WB, v_actual, w_actual, dt_s);
  // The velocity state stays the commanded one: the errors are the wheels', not the
  // controllers' (which would otherwise integrate them away).
  next.v_mps = v;
  next.omega_radps = w;
  next.v_actual_mps = v_actual;
  next.omega_actual_radps = w_actual;
  next.v_encoder_mps = (left + right) / 2.0;
  next.omega_encoder_radps = (right - left) / limits.wheel_base_m;
  return next;
}

double WheelGroundFactor(double radius_error, double slip) {
  return (1.0 + radius_error) * (1.0 - slip);
}

double TurnOnTheSpotEncoderGain(const WheelErrors& errors) {
  return 1.0 + (errors.left + errors.right) / 2.0;
}

double TurnOnTheSpotGroundGain(const WheelErrors& errors) {
  const double left = 1.0 + errors.left, right = 1.0 + errors.right;
  return (left * errors.left_ground + right * errors.right_ground) / (left + right);
}

DriveLimits ChildDriveLimits(const config::ChildSpec& child) {
  DriveLimits l;
  l.max_speed_mps = child.max_speed_mps;
  l.max_accel_mps2 = child.max_accel_mps2;
  l.max_angular_speed_radps = child.max_angular_speed_radps;
  l.max_angular_accel_radps2 = child.max_angular_accel_radps2;
  l.wheel_base_m = child.wheel_base_m;
  return l;
}

DriveLimits MotherTurnLimits(const config::MotherSpec& mother) {
  DriveLimits l;
  l.max_angular_speed_radps = mother.max_angular_speed_radps;
  l.max_angular_accel_radps2 = mother.max_angular_accel_radps2;
  return l;
}

}  // namespace mdock::sim
