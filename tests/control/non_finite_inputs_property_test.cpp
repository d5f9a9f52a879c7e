// Property: every public function of the core's geometry and control headers gives a
// defined result for any input, finite or not: random finite values in and out of their
// physical ranges, NaN, +-inf, huge and tiny magnitudes, +-0, and extreme integers. No
// crash, no undefined behaviour (the asan preset runs this under ASan and UBSan, which
// also catches a float-to-int overflow), every "usable" status false when an input is NaN,
// and every commanded velocity finite, zero when the law's inputs are not finite.
//
// Seeded: MDOCK_PROPERTY_SEED=N reruns one seed (printed at the start); MDOCK_PROPERTY_CASES
// sets the cases per property (default 20000).
#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "mdock/control/calibration.hpp"
#include "mdock/control/child_control_law.hpp"
#include "mdock/control/child_task.hpp"
#include "mdock/control/features.hpp"
#include "mdock/control/mother_control_law.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/geometry/docking_conditions.hpp"
#include "mdock/geometry/pose_from_features.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/util/random.hpp"

namespace mdock {
namespace {

using control::ChildCommand;
using control::Features;
using geometry::CameraIntrinsics;
using geometry::CameraMount;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t Seed() {
  static const std::uint64_t seed = [] {
    const char* env = std::getenv("MDOCK_PROPERTY_SEED");
    const std::uint64_t s = env ? std::strtoull(env, nullptr, 10) : 20261224;
    std::printf("non-finite property seed %llu (MDOCK_PROPERTY_SEED=%llu to rerun)\n",
                static_cast<unsigned long long>(s), static_cast<unsigned long long>(s));
    return s;
  }();
  return seed;
}

int Cases() {
  const char* env = std::getenv("MDOCK_PROPERTY_CASES");
  return env ? std::max(1, std::atoi(env)) : 20000;
}

// The values fed in: mostly finite in [lo, hi], the rest the awkward ones.
class Values {
 public:
  explicit Values(std::uint64_t stream) : random_(util::MixSeed(Seed(), stream)) {}

  double Any(double lo, double hi) {
    const double sign = random_.Chance(0.5) ? 1.0 : -1.0;
    switch (random_.Next() % 20) {
      case 0: return kNaN;
      case 1: return kInf;
      case 2: return -kInf;
      case 3: return sign * DBL_MAX;
      case 4: return sign * 1e300;
      case 5: return sign * std::numeric_limits<double>::denorm_min();
      case 6: return sign * 0.0;
      case 7: return sign * random_.LogUniform(1e-300, 1e300);
      default: return random_.Uniform(lo, hi);
    }
  }
  // Finite always, at times far outside [lo, hi].
  double Finite(double lo, double hi) {
    switch (random_.Next() % 10) {
      case 0: return (random_.Chance(0.5) ? 1.0 : -1.0) * random_.LogUniform(1e-300, 1e300);
      case 1: return 0.0;
      default: return random_.Uniform(lo, hi);
    }
  }
  int AnyInt(int lo, int hi) {
    switch (random_.Next() % 10) {
      case 0: return INT_MIN;
      case 1: return INT_MAX;
      case 2: return 0;
      case 3: return -1;
      default:
        return lo + static_cast<int>(random_.Next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
  }
  bool Bool() { return random_.Chance(0.5); }
  bool Chance(double p) { return random_.Chance(p); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(random_.Next()); }
  template <class Enum>
  Enum OneOf(Enum last) {
    return static_cast<Enum>(random_.Next() % (static_cast<std::uint64_t>(last) + 1));
  }

  Features AnyFeatures() {
    Features f;
    f.found = random_.Chance(0.8);
    f.uh_px = Any(-100.0, 740.0);
    f.vh_px = Any(-100.0, 580.0);
    f.kh = Any(-0.5, 0.5);
    f.su_px = Any(-10.0, 400.0);
    return f;
  }
  CameraIntrinsics AnyCamera() {
    if (random_.Chance(0.7)) return Nominal();
    CameraIntrinsics c;
    c.kx_px = Any(100.0, 1000.0);
    c.ky_px = Any(100.0, 1000.0);
    c.u0_px = Any(0.0, 640.0);
    c.v0_px = Any(0.0, 480.0);
    c.width_px = AnyInt(1, 4000);
    c.height_px = AnyInt(1, 4000);
    return c;
  }
  CameraMount AnyMount() {
    if (random_.Chance(0.7)) return CameraMount{15.0 * util::kRadPerDeg, 0.23};
    return CameraMount{Any(0.0, 1.5), Any(0.0, 1.0)};
  }
  geometry::BenchmarkPose AnyPose() {
    return {Any(-2.0, 2.0), Any(-1.0, 3.0), Any(0.0, util::kPi)};
  }
  static CameraIntrinsics Nominal() {
    return geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * util::kRadPerDeg);
  }

 private:
  util::Random random_;
};

bool Finite(double x) { return std::isfinite(x); }
bool AllFinite(const Features& f) {
  return Finite(f.uh_px) && Finite(f.vh_px) && Finite(f.kh) && Finite(f.su_px);
}
bool AnyNaN(const Features& f) {
  return std::isnan(f.uh_px) || std::isnan(f.vh_px) || std::isnan(f.kh) || std::isnan(f.su_px);
}
bool AllFinite(const CameraIntrinsics& c) {
  return Finite(c.kx_px) && Finite(c.ky_px) && Finite(c.u0_px) && Finite(c.v0_px);
}
bool AllFinite(const CameraMount& m) { return Finite(m.tilt_rad) && Finite(m.benchmark_height_m); }
bool CommandFinite(const ChildCommand& c) { return Finite(c.v_mps) && Finite(c.omega_radps); }
bool IsZero(const ChildCommand& c) { return c.v_mps == 0.0 && c.omega_radps == 0.0; }

std::string Show(const Features& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "found %d uh %g vh %g kh %g su %g", f.found, f.uh_px, f.vh_px,
                f.kh, f.su_px);
  return buf;
}

TEST(NonFiniteInputs, GeometryGivesADefinedResultAndNaNIsNeverUsable) {
  Values v(1);
  for (int i = 0; i < Cases(); ++i) {
    const CameraIntrinsics camera = v.AnyCamera();
    const CameraMount mount = v.AnyMount();
    const geometry::BenchmarkPose pose = v.AnyPose();
    const bool pose_nan =
        std::isnan(pose.xe_m) || std::isnan(pose.ye_m) || std::isnan(pose.alpha_rad);
    // camera.hpp
    (void)geometry::IntrinsicsFromDiagonalFov(v.AnyInt(1, 4000), v.AnyInt(1, 4000),
                                              v.Any(0.1, 3.0));
    (void)geometry::ProjectToImage(camera, v.Any(-2, 2), v.Any(-2, 2), v.Any(-1, 3));
    // benchmark_projection.hpp (eqs. 1-6)
    const double d_m = v.Any(-1.0, 3.0);
    (void)geometry::PointOfHgsInCameraYZ(d_m, mount);
    const bool faces = geometry::BenchmarkFacesCamera(pose);
    if (pose_nan) EXPECT_FALSE(faces);
    (void)geometry::PointOfHgsCameraX(d_m, pose);
    (void)geometry::ProjectPointOfHgs(camera, mount, pose, d_m);
    (void)geometry::ProjectPointAlongHgs(camera, mount, pose, v.Any(-0.1, 0.1));
    (void)geometry::TheoreticalSlope(camera, mount, pose);
    (void)geometry::NominalVerticalSlope(camera, v.Any(0, 1.5), v.Any(0, 640), v.Any(0, 480));
    (void)geometry::RollFromVerticalSlope(camera, v.Any(0, 1.5), v.Any(0, 640), v.Any(0, 480),
                                          v.Any(-1, 1));
    (void)geometry::RollCorrectedSlope(v.Any(-1, 1), v.Any(-0.1, 0.1));
    const double length_m = v.Any(0.0, 0.2);
    const geometry::PredictedFeatures pf = geometry::PredictFeatures(camera, mount, pose, length_m);
    if (pose_nan || std::isnan(length_m)) EXPECT_FALSE(pf.in_view);
    if (pf.in_view) {
      EXPECT_TRUE(pf.in_front);
      EXPECT_TRUE(Finite(pf.uh_px) && Finite(pf.vh_px)) << pf.uh_px << " " << pf.vh_px;
    }
    // pose_from_features.hpp (the model inverted)
    const Features f = v.AnyFeatures();
    (void)geometry::HorizonRowPx(camera, mount);
    const double ye_m = geometry::ForwardDistanceFromRow(camera, mount, f.vh_px);
    (void)geometry::LateralFromColumn(camera, mount, f.uh_px, ye_m);
    (void)geometry::EntryAngleFromSlope(camera, mount, f.kh, v.Any(-2, 2), v.Any(0, 3));
    (void)geometry::BearingOfIhRad(camera, f.uh_px);
    const geometry::PoseEstimate est =
        geometry::EstimatePose(camera, mount, f.uh_px, f.vh_px, f.kh);
    if (!Finite(f.uh_px) || !Finite(f.vh_px) || !Finite(f.kh)) EXPECT_FALSE(est.valid);
    if (est.valid) {
      EXPECT_TRUE(Finite(est.xe_m) && est.ye_m > 0.0 && Finite(est.ye_m)) << Show(f);
      EXPECT_TRUE(est.alpha_rad > 0.0 && est.alpha_rad < util::kPi) << Show(f);
    }
    // docking_conditions.hpp (eqs. 7, 8)
    geometry::EntryTolerances tol{v.Any(0, 10), v.Any(0, 0.05), v.Any(100, 300)};
    const bool entry =
        geometry::EntryConditionHolds(f.uh_px, f.kh, f.su_px, v.AnyInt(1, 4000), tol);
    if (std::isnan(f.uh_px) || std::isnan(f.kh) || std::isnan(f.su_px)) EXPECT_FALSE(entry);
    const double dxe_cm = v.Any(-2, 2), dalpha_rad = v.Any(-0.1, 0.1);
    const geometry::SuccessMargin margin =
        geometry::DockingSuccessMargin(v.Any(15, 25), v.Any(10, 20), dxe_cm, dalpha_rad);
    if (std::isnan(dxe_cm) || std::isnan(dalpha_rad)) EXPECT_FALSE(margin.succeeds());
  }
}

TEST(NonFiniteInputs, PrecisionAnalysisIsDefinedForAnyInput) {
  Values v(2);
  for (int i = 0; i < Cases(); ++i) {
    (void)geometry::SubTeamCentreVariance(v.Any(0, 16));
    (void)geometry::UhStdDevBound(v.Any(0, 10), v.Any(1, 64));
    (void)geometry::BorderRowVariance(v.Any(0, 4));
    const int su_px = v.AnyInt(-10, 1000);
    const double ek = geometry::SlopeStdDev(v.Any(0, 4), su_px);
    if (su_px < 1) EXPECT_TRUE(std::isnan(ek)) << "su " << su_px << ": no slope is fitted";
    (void)geometry::HeadingOffsetBoundRad(v.Any(0, 2), v.Any(0, 10), v.AnyInt(1, 4000),
                                          v.AnyInt(1, 4000), v.Any(0.1, 3), v.Any(0, 0.1));
    (void)geometry::LateralOffsetBound(v.Any(10, 30), v.Any(0, 0.2));
    (void)geometry::EntryAngleOffsetBoundRad(v.Any(10, 30), v.Any(10, 30), v.Any(0, 1.5),
                                             v.Any(0, 0.01), v.Any(0, 0.05), v.Any(0, 2));
    geometry::PrecisionInputs in;
    in.check_offset_px = v.Any(0, 16);
    in.min_group_size = v.Any(1, 64);
    in.border_offset_px = v.Any(0, 4);
    in.width_px = v.AnyInt(1, 4000);
    in.height_px = v.AnyInt(1, 4000);
    in.fov_diagonal_rad = v.Any(0.1, 3);
    in.optical_deviation_rad = v.Any(0, 0.1);
    in.du_px = v.Any(0, 10);
    in.dk = v.Any(0, 0.05);
    in.seu_px = v.AnyInt(1, 400);
    in.criterion_distance_cm = v.Any(10, 30);
    in.benchmark_height_cm = v.Any(10, 30);
    in.tilt_rad = v.Any(0, 1.5);
    in.entrance_width_cm = v.Any(15, 25);
    in.child_width_cm = v.Any(10, 20);
    const geometry::PrecisionReport r = geometry::AnalysePrecision(in);
    if (std::isnan(in.entrance_width_cm) || std::isnan(in.child_width_cm) || in.seu_px < 1) {
      EXPECT_FALSE(r.feasible);
    }
  }
}

TEST(NonFiniteInputs, ChildLawsCommandFiniteVelocitiesAndZeroOnNonFiniteInputs) {
  Values v(3);
  const control::ChildTaskParams p;
  for (int i = 0; i < Cases(); ++i) {
    const CameraIntrinsics camera = v.AnyCamera();
    const CameraMount mount = v.AnyMount();
    const Features f = v.AnyFeatures();
    const geometry::EntryTolerances tol =
        v.Chance(0.7) ? p.tolerances
                      : geometry::EntryTolerances{v.Any(0, 10), v.Any(0, 0.05), v.Any(100, 300)};
    const double de_m = v.Chance(0.7) ? 0.22 : v.Any(0.1, 0.5);
    const double standoff_m = v.Any(0.5, 1.5), band_m = v.Any(0, 0.1);
    // The laws' inputs are finite: the command must be; any of them not: zero.
    const bool seen_finite = AllFinite(f) && AllFinite(camera) && AllFinite(mount);
    const bool inputs_finite =
        seen_finite && Finite(tol.du_px) && Finite(tol.dk) && Finite(tol.seu_px) && Finite(de_m);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  " de %g; camera kx %g ky %g u0 %g v0 %g W %d; tilt %g h %g; du %g dk %g seu %g",
                  de_m, camera.kx_px, camera.ky_px, camera.u0_px, camera.v0_px, camera.width_px,
                  mount.tilt_rad, mount.benchmark_height_m, tol.du_px, tol.dk, tol.seu_px);
    const std::string what = Show(f) + buf;
    struct Law {
      const char* name;
      ChildCommand command;
      bool inputs_finite;
    };
    const Law laws[] = {
        {"approach", control::ApproachCommand(p.gains, camera, mount, tol, de_m, f), inputs_finite},
        {"matching", control::MatchingCommand(p.gains, camera, mount, tol, de_m, f), inputs_finite},
        {"independent", control::IndependentCommand(p.gains, camera, mount, tol, de_m, f, false),
         inputs_finite},
        {"independent matching",
         control::IndependentCommand(p.gains, camera, mount, tol, de_m, f, true), inputs_finite},
        {"waiting", control::WaitingCommand(p.gains, camera, mount, standoff_m, band_m, f),
         seen_finite && Finite(standoff_m) && Finite(band_m)},
    };
    for (const Law& law : laws) {
      const ChildCommand& c = law.command;
      EXPECT_TRUE(CommandFinite(c))
          << law.name << ": " << what << ": v " << c.v_mps << " omega " << c.omega_radps;
      if (!law.inputs_finite) {
        EXPECT_TRUE(IsZero(c)) << law.name << ": " << what << ": v " << c.v_mps << " omega "
                               << c.omega_radps;
      }
    }
    const double omega = control::SteerTowardIh(p.gains, camera, f.uh_px);
    EXPECT_TRUE(Finite(omega)) << what;
    if (!Finite(f.uh_px)) EXPECT_EQ(omega, 0.0) << what;
    const double scale = control::BearingSpeedScale(p.gains, v.Any(-1, 1));
    EXPECT_TRUE(scale >= 0.0 && scale <= 1.0) << scale;
    const double speed = control::AdvanceSpeed(v.Any(0, 1), v.Any(100, 300), f.su_px, de_m,
                                               v.Any(0, 0.05), v.Any(0.05, 0.3));
    EXPECT_TRUE(Finite(speed)) << what << ": " << speed;
    (void)control::SlopeAtCriterionDistance(f.kh, f.su_px, tol.seu_px);
    if (std::isnan(f.kh) || std::isnan(f.su_px)) EXPECT_FALSE(control::AlignedForEntry(tol, f));
    if (AnyNaN(f)) EXPECT_FALSE(control::FeaturesUsable(f)) << what;
    (void)control::RangeToIhM(camera, mount, f);
    (void)control::DistanceToMotherCentreM(p.gains, camera, mount, f);
    (void)control::AtGate(p.gains, camera, mount, f);
    const double limit = control::GateSpeedLimit(p.gains, camera, mount, tol, f);
    EXPECT_FALSE(std::isnan(limit)) << what;
    (void)control::FovLimitRad(p.gains, camera, f.su_px);
    const geometry::PoseEstimate est =
        geometry::EstimatePose(camera, mount, f.uh_px, f.vh_px, f.kh);
    (void)control::ComputeAxisAim(p.gains, camera, est, f);
    (void)control::OffAxisAngleRad(est);
    (void)control::PreDockWaypoint(est, v.Any(0.2, 1.5));
    const control::OdometryPose odo{v.Any(-1, 1), v.Any(-1, 1), v.Any(-4, 4)};
    (void)control::IntegrateOdometry(odo, v.Any(-0.1, 0.1), v.Any(-0.1, 0.1));
    control::ParkTarget target{v.Bool(), v.Any(-2, 2), v.Any(-2, 2), v.Any(-4, 4)};
    (void)control::ParkGoalInK(target, v.Any(-1, 0), v.Any(-0.1, 0.1), odo);
    // The clearing law: a NaN distance or bearing commands zero; infinite clearances are
    // "nothing there".
    const double obstacle_m = v.Any(0, 1), bearing_rad = v.Any(-4, 4);
    const double ahead_m = v.Any(0, 1), behind_m = v.Any(0, 1), turn_m = v.Any(0, 0.1);
    const ChildCommand clearing = control::ClearingCommand(
        p.clearing, obstacle_m, bearing_rad, turn_m, ahead_m, behind_m, v.AnyInt(-1, 1));
    EXPECT_TRUE(CommandFinite(clearing)) << clearing.v_mps << " " << clearing.omega_radps;
    if (std::isnan(obstacle_m) || !Finite(bearing_rad) || std::isnan(ahead_m) ||
        std::isnan(behind_m) || std::isnan(turn_m)) {
      EXPECT_TRUE(IsZero(clearing))
          << "obstacle " << obstacle_m << " bearing " << bearing_rad << " ahead " << ahead_m
          << " behind " << behind_m << " turn " << turn_m;
    }
    // features.hpp, calibration.hpp
    vision::Detection d;
    d.status = v.Chance(0.8) ? vision::DetectStatus::kFound : vision::DetectStatus::kNoCandidates;
    d.uh_px = f.uh_px;
    d.vh_px = f.vh_px;
    d.kh = f.kh;
    d.su_px = v.AnyInt(0, 400);  // the detector's count of columns
    d.kv = v.Any(-1, 1);
    d.kv_measured = v.Bool();
    (void)control::FeaturesFromDetection(d, camera, mount.tilt_rad);
    const bool within = control::WithinCriterionDistance(p.calibration, f.kh, f.su_px);
    if (std::isnan(f.kh) || std::isnan(f.su_px)) EXPECT_FALSE(within) << what;
  }
}

TEST(NonFiniteInputs, MotherLawTurnsFiniteAndNotAtAllOnNonFiniteInputs) {
  Values v(4);
  const control::MotherGains g;
  for (int i = 0; i < Cases(); ++i) {
    const double kh = v.Any(-0.5, 0.5), su_px = v.Any(-10, 400), seu_px = v.Any(100, 300);
    (void)control::NormalisedSlope(g, kh, su_px, seu_px);
    const double omega = control::AlignOmega(g, kh, su_px, seu_px);
    EXPECT_TRUE(Finite(omega)) << kh << " " << su_px << " " << seu_px;
    EXPECT_LE(std::fabs(omega), g.max_omega_radps);
    if (!Finite(kh) || !Finite(su_px) || !Finite(seu_px)) {
      EXPECT_EQ(omega, 0.0) << "kh " << kh << " su " << su_px << " seu " << seu_px;
    }
  }
}

control::ChildInputs AnyChildInputs(Values& v) {
  control::ChildInputs in;
  in.features = v.AnyFeatures();
  in.dt_s = v.Chance(0.9) ? 1.0 / 15.0 : v.Any(0, 0.2);
  in.odometry_distance_m = v.Chance(0.8) ? v.Finite(-0.02, 0.02) : v.Any(-0.02, 0.02);
  in.odometry_yaw_rad = v.Chance(0.8) ? v.Finite(-0.05, 0.05) : v.Any(-0.05, 0.05);
  in.on_platform = v.Chance(0.1);
  in.platform_raised = v.Chance(0.1);
  in.platform_lowered = v.Chance(0.1);
  in.undock_request = v.Chance(0.05);
  in.granted = v.Chance(0.9);
  in.held = v.Chance(0.05);
  in.mother_busy = v.Chance(0.1);
  in.sweep_blocked = v.Chance(0.1);
  in.obstacle_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.obstacle_bearing_rad = v.Any(-4, 4);
  in.clear_ahead_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.clear_behind_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.in_team = v.Chance(0.3);
  in.clear_front_half_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.clear_rear_half_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.clear_left_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.clear_right_m = v.Chance(0.8) ? 1e9 : v.Any(0, 1);
  in.park_target = {v.Bool(), v.Any(-2, 2), v.Any(-2, 2), v.Any(-4, 4)};
  return in;
}

TEST(NonFiniteInputs, StepChildAlwaysCommandsFiniteVelocities) {
  Values v(5);
  for (control::DockingMode mode :
       {control::DockingMode::kCoordinated, control::DockingMode::kIndependent}) {
    control::ChildTaskParams p;
    p.mode = mode;
    const int runs = std::max(1, Cases() / 200);
    for (int run = 0; run < runs; ++run) {
      control::ChildTaskState s;
      // Start anywhere in the machine, not only where a docking begins.
      s.state = v.OneOf(control::ChildState::kFailed);
      for (int k = 0; k < 200; ++k) {
        const control::ChildInputs in = AnyChildInputs(v);
        const control::ChildStep step = control::StepChild(p, s, in);
        ASSERT_TRUE(CommandFinite(step.command))
            << "run " << run << " step " << k << " in " << control::ToString(s.state) << ": "
            << Show(in.features) << " dt " << in.dt_s << " odometry " << in.odometry_distance_m
            << " m " << in.odometry_yaw_rad << " rad: v " << step.command.v_mps << " omega "
            << step.command.omega_radps;
        if (control::IsTerminal(step.next.state)) EXPECT_TRUE(IsZero(step.command));
        s = step.next;
      }
    }
  }
}

TEST(NonFiniteInputs, StepMotherAlwaysCommandsAFiniteTurn) {
  Values v(6);
  for (control::DockingMode mode :
       {control::DockingMode::kCoordinated, control::DockingMode::kIndependent}) {
    control::MotherTaskParams p;
    p.mode = mode;
    const int runs = std::max(1, Cases() / 200);
    for (int run = 0; run < runs; ++run) {
      control::MotherTaskState s;
      s.state = v.OneOf(control::MotherState::kFailed);
      for (int k = 0; k < 200; ++k) {
        control::MotherInputs in;
        in.new_message = v.Chance(0.8);
        in.message.seq = v.Chance(0.9) ? s.last_seq + 1 : v.U32();
        in.message.capture_time_s = v.Any(0, 100);
        in.message.features = v.AnyFeatures();
        in.message.child_state = v.OneOf(control::ChildState::kFailed);
        in.message_age_s = v.Any(0, 0.5);
        in.dt_s = v.Chance(0.9) ? 1.0 / 15.0 : v.Any(0, 0.2);
        in.child_on_platform = v.Chance(0.1);
        in.platform_raised = v.Chance(0.1);
        in.platform_lowered = v.Chance(0.1);
        in.undock_request = v.Chance(0.05);
        const control::MotherStep step = control::StepMother(p, s, in);
        ASSERT_TRUE(Finite(step.command.omega_radps))
            << "run " << run << " step " << k << " in " << control::ToString(s.state) << ": "
            << Show(in.message.features) << " age " << in.message_age_s << " dt " << in.dt_s;
        EXPECT_LE(std::fabs(step.command.omega_radps),
                  std::max(p.gains.max_omega_radps, p.link_omega_radps));
        s = step.next;
      }
    }
  }
}

// One NaN step time must not stop the clocks: a NaN in a timer never elapses.
TEST(NonFiniteInputs, ANaNStepTimeDoesNotStopTheTimeouts) {
  control::ChildTaskParams child;
  control::ChildTaskState c;
  control::ChildInputs ci;
  ci.dt_s = kNaN;
  c = control::StepChild(child, c, ci).next;
  ci.dt_s = 1.0 / 15.0;
  for (double t_s = 0.0; t_s < child.timeouts.linking_s + 1.0; t_s += ci.dt_s) {
    c = control::StepChild(child, c, ci).next;
  }
  EXPECT_EQ(c.state, control::ChildState::kFailed);
  EXPECT_EQ(c.failure, control::FailureCause::kNotFound);

  control::MotherTaskParams mother;
  control::MotherTaskState m;
  control::MotherInputs mi;
  mi.dt_s = kNaN;
  m = control::StepMother(mother, m, mi).next;
  mi.dt_s = 1.0 / 15.0;
  for (double t_s = 0.0; t_s < mother.timeouts.linking_s + 1.0; t_s += mi.dt_s) {
    m = control::StepMother(mother, m, mi).next;
  }
  EXPECT_EQ(m.state, control::MotherState::kFailed);
  EXPECT_EQ(m.failure, control::FailureCause::kTimeout);
}

TEST(NonFiniteInputs, StepStationAlwaysCommandsAFiniteTurn) {
  Values v(7);
  control::StationParams p;
  const int runs = std::max(1, Cases() / 200);
  for (int run = 0; run < runs; ++run) {
    control::StationMission mission;
    mission.retrieve_mask = v.U32() & 0x7u;
    mission.deploy_mask = v.U32() & 0x7u & ~mission.retrieve_mask;
    mission.policy = v.OneOf(control::GrantPolicy::kPriority);
    std::array<int, control::kMaxTeamChildren> stowed{};
    stowed.fill(-1);
    for (int c = 0; c < control::kMaxTeamChildren && c < p.capsules; ++c) {
      if (mission.deploy_mask & (1u << c)) stowed[c] = c;
    }
    std::vector<std::string> problems;
    control::StationTaskState s = control::StartMission(p, mission, stowed, &problems);
    if (!problems.empty()) continue;
    for (int k = 0; k < 200; ++k) {
      control::StationInputs in;
      in.dt_s = v.Chance(0.9) ? 1.0 / 15.0 : v.Any(0, 0.2);
      for (int c = 0; c < control::kMaxTeamChildren; ++c) {
        control::StationLink& link = in.links[c];
        link.arrived = v.Chance(0.5);
        link.message.seq = s.children[c].last_seq + 1;
        link.message.child_id = static_cast<std::uint32_t>(c + 1);
        link.message.features = v.AnyFeatures();
        link.message.child_state = v.OneOf(control::ChildState::kFailed);
        link.message.priority = static_cast<std::int32_t>(v.U32());
        link.age_s = v.Any(0, 0.5);
      }
      in.child_on_platform = v.Chance(0.1);
      in.platform_raised = v.Chance(0.2);
      in.platform_lowered = v.Chance(0.2);
      in.yaw_rad = v.Any(-4, 4);
      const control::StationStep step = control::StepStation(p, s, in);
      ASSERT_TRUE(Finite(step.command.omega_radps))
          << "run " << run << " step " << k << " in " << control::StationStateName(s) << ": yaw "
          << in.yaw_rad << " dt " << in.dt_s;
      s = step.next;
    }
  }
}

}  // namespace
}  // namespace mdock
