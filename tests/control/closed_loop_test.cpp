// Both task machines in a kinematic loop with ideal features from the model (eqs. 1-6):
// not the simulator, only a check that the control laws and transitions dock from typical
// starts in both modes, with the child on the entry axis when C3 fires.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.05;
constexpr double kIhBehindCentreM = 0.30;  // Ih on the mother's rear face, on her -x axis
constexpr double kLengthM = 0.12;          // H_GS
constexpr double kDeM = 0.30;              // criterion distance: camera just outside the entrance
constexpr double kMatchingM = 0.60;

struct Outcome {
  bool docked = false;
  double offset_at_c3_m = NAN;  // camera from the entry axis when C3 fired
  double heading_err_at_c3_rad = NAN;
  double time_s = 0.0;
  int c4_events = 0;
  int retries = 0;
  ChildState child = ChildState::kLinking;
};

ChildTaskParams ChildParams(DockingMode mode) {
  ChildTaskParams p;
  p.mode = mode;
  p.mount = geometry::CameraMount{15 * kDeg, 0.12};
  p.calibration = ModelCalibration(p.camera, p.mount, kLengthM, kMatchingM, kDeM);
  p.tolerances.seu_px = p.calibration.seu_px;
  p.directed_distance_m = 0.2;
  return p;
}

// The child's camera ground point at (x, y) heading yaw in the world; the mother at the
// origin heading mother_yaw, her entry direction V_E = her +x (the child drives toward +x of
// M to board from her rear).
Outcome Run(DockingMode mode, double x, double y, double yaw, double mother_yaw) {
  const ChildTaskParams cp = ChildParams(mode);
  MotherTaskParams mp;
  mp.mode = mode;
  mp.seu_px = cp.tolerances.seu_px;
  EXPECT_TRUE(cp.Validate().empty());
  EXPECT_TRUE(mp.Validate().empty());
  ChildTaskState cs;
  MotherTaskState ms;
  ChildCommand cc;
  double platform_up_s = 0.0;
  std::uint32_t seq = 0;
  Outcome out;
  for (int step = 0; step < 6000; ++step) {
    // Perception.
    const double hx = std::cos(yaw), hy = std::sin(yaw);   // Y_R
    const double rx = std::sin(yaw), ry = -std::cos(yaw);  // X_R
    const double ihx = -kIhBehindCentreM * std::cos(mother_yaw);
    const double ihy = -kIhBehindCentreM * std::sin(mother_yaw);
    const double vx = std::cos(mother_yaw), vy = std::sin(mother_yaw);
    const geometry::BenchmarkPose pose{(ihx - x) * rx + (ihy - y) * ry,
                                       (ihx - x) * hx + (ihy - y) * hy,
                                       std::atan2(vx * hx + vy * hy, vx * rx + vy * ry)};
    const bool faces = pose.alpha_rad > 0.0 && geometry::BenchmarkFacesCamera(pose);
    const geometry::PredictedFeatures pf =
        faces ? geometry::PredictFeatures(cp.camera, cp.mount, pose, kLengthM)
              : geometry::PredictedFeatures{};
    Features f;
    if (pf.in_view && pf.su_px >= 12 && std::fabs(pf.kh) < 0.35) {
      f = Features{true, pf.uh_px, pf.vh_px, pf.kh, pf.su_px};
    }
    // Platform: the camera point over the platform, near the axis, in M.
    const double mx = x * std::cos(mother_yaw) + y * std::sin(mother_yaw);
    const double my = -x * std::sin(mother_yaw) + y * std::cos(mother_yaw);
    const bool on_platform =
        mx > -kIhBehindCentreM - 0.2 && mx < -kIhBehindCentreM && std::fabs(my) < 0.03;

    ChildInputs ci;
    ci.features = f;
    ci.dt_s = kDt;
    ci.odometry_distance_m = cc.v_mps * kDt;
    ci.odometry_yaw_rad = cc.omega_radps * kDt;
    ci.on_platform = on_platform;
    ci.platform_raised = platform_up_s >= 1.0;
    ci.platform_lowered = platform_up_s <= 0.0;
    const ChildStep c = StepChild(cp, cs, ci);
    if (c.transitioned && c.transition.to == ChildState::kDirected) {
      out.offset_at_c3_m = my;
      out.heading_err_at_c3_rad = std::remainder(yaw - mother_yaw, 2 * M_PI);
    }
    if (c.transitioned && std::getenv("MDOCK_TRACE")) {
      std::printf("  %6.2f s child %s -> %s (%s)  su %.0f kh %.3f\n", step * kDt,
                  ToString(c.transition.from), ToString(c.transition.to), c.transition.cause,
                  f.su_px, f.kh);
    }
    cs = c.next;
    cc = c.command;

    MotherInputs mi;
    mi.new_message = true;
    mi.message = FeatureMessage{++seq, step * kDt, f, cs.state};
    mi.message_age_s = 0.05;
    mi.dt_s = kDt;
    mi.child_on_platform = on_platform;
    mi.platform_raised = platform_up_s >= 1.0;
    mi.platform_lowered = platform_up_s <= 0.0;
    const MotherStep m = StepMother(mp, ms, mi);
    if (m.transitioned && std::getenv("MDOCK_TRACE")) {
      std::printf("  %6.2f s mother %s -> %s (%s)\n", step * kDt, ToString(m.transition.from),
                  ToString(m.transition.to), m.transition.cause);
    }
    ms = m.next;
    if (m.command.platform == PlatformCommand::kRaise) platform_up_s += kDt;

    // Motion (the robots' own limits).
    const double v = std::clamp(cc.v_mps, -0.3, 0.3);
    const double w = std::clamp(cc.omega_radps, -1.5, 1.5);
    yaw += w * kDt;
    x += v * std::cos(yaw) * kDt;
    y += v * std::sin(yaw) * kDt;
    mother_yaw += std::clamp(m.command.omega_radps, -0.6, 0.6) * kDt;
    out.time_s = (step + 1) * kDt;
    if (IsTerminal(cs.state)) break;
  }
  out.docked = cs.state == ChildState::kDocked;
  out.c4_events = cs.c4_events;
  out.retries = cs.retries;
  out.child = cs.state;
  return out;
}

struct Start {
  double range_m, bearing_deg, heading_deg, mother_deg;
};

void ExpectDocks(DockingMode mode, const Start& s, double max_offset_m) {
  // The start on a circle around Ih, bearing measured from the entry axis (behind the mother).
  const double ang = M_PI + s.bearing_deg * kDeg;
  const double x = -kIhBehindCentreM + s.range_m * std::cos(ang);
  const double y = s.range_m * std::sin(ang);
  const double to_ih = std::atan2(-y, -kIhBehindCentreM - x);
  const Outcome o = Run(mode, x, y, to_ih + s.heading_deg * kDeg, s.mother_deg * kDeg);
  std::printf(
      "%-11s range %.1f bearing %+5.0f heading %+5.0f mother %+4.0f: %-9s %5.1f s, "
      "offset at C3 %+6.2f cm, heading error %+5.2f deg, C4 %d, retries %d\n",
      ToString(mode), s.range_m, s.bearing_deg, s.heading_deg, s.mother_deg, ToString(o.child),
      o.time_s, 100 * o.offset_at_c3_m, o.heading_err_at_c3_rad / kDeg, o.c4_events, o.retries);
  EXPECT_TRUE(o.docked) << ToString(o.child);
  EXPECT_LT(std::fabs(o.offset_at_c3_m), max_offset_m);
  EXPECT_LT(std::fabs(o.heading_err_at_c3_rad), 4 * kDeg);
}

TEST(ClosedLoop, CoordinatedDocksFromTypicalStarts) {
  for (const Start& s :
       {Start{1.5, 0, 0, 0}, Start{1.5, 30, 0, 0}, Start{2.0, -45, 10, 0}, Start{1.0, 60, -15, 0},
        Start{2.5, 20, 170, 0}, Start{1.2, -30, 90, 0}, Start{1.8, 0, 0, 25}}) {
    ExpectDocks(DockingMode::kCoordinated, s, 0.02);
  }
}

TEST(ClosedLoop, IndependentDocksFromTypicalStarts) {
  for (const Start& s : {Start{1.5, 0, 0, 0}, Start{1.5, 20, 0, 0}, Start{2.0, -30, 10, 0},
                         Start{1.2, 35, -10, 0}, Start{2.5, 15, 170, 0}, Start{1.0, 40, 0, 0},
                         Start{2.0, 40, 0, 0}, Start{0.8, -30, 0, 0}}) {
    ExpectDocks(DockingMode::kIndependent, s, 0.02);
  }
}

}  // namespace
}  // namespace mdock::control
