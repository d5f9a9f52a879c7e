// Closed-loop dockings through the real renderer, detector and task machines.
#include "mdock/sim/docking_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "mdock/config/calibration_file.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/run_outputs.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

class DockingRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new WorldConfig(LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml"));
    calibration_ = new control::Calibration(
        config::LoadCalibrationFile(config_->CalibrationPath()).calibration);
  }
  static void TearDownTestSuite() {
    delete config_;
    delete calibration_;
  }
  static RunSummary Run(const RunOptions& o, RunRecord* record = nullptr) {
    return RunDocking(*config_, *calibration_, o, record);
  }
  static std::string Describe(const RunOptions& o, const RunSummary& s) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s start (%.2f, %.2f, %.0f deg) seed %llu: %s %s %s t=%.1f s",
                  control::ToString(o.mode), o.child_start_M.x_m, o.child_start_M.y_m,
                  o.child_start_M.yaw_rad / kDeg, static_cast<unsigned long long>(o.seed),
                  s.success ? "docked" : "FAILED", ToString(s.failure), s.failure_detail.c_str(),
                  s.time_s);
    return buf;
  }
  // The benchmark can be seen from the start (after the child turns on the spot) only
  // from in front of the benchmark's plane: independent docking needs that.
  static bool IndependentPossible(const Pose2& start) {
    const MotherParts parts = BuildMotherParts(config_->world);
    return start.x_m < parts.entrance_x_m;
  }
  static WorldConfig* config_;
  static control::Calibration* calibration_;
};
WorldConfig* DockingRunTest::config_ = nullptr;
control::Calibration* DockingRunTest::calibration_ = nullptr;

TEST_F(DockingRunTest, IdealProfileDocksFromEveryStartOfTheGrid) {
  int runs = 0, docked = 0;
  std::vector<std::string> failures;
  for (int grade = 0; grade < 8; ++grade) {
    const double distance_m = 0.5 + 0.3 * grade;
    for (int b = 0; b < 8; ++b) {
      const double bearing = b * 45.0 * kDeg;
      // Headings vary over the grid: facing away, sideways, towards the mother.
      const double heading = bearing + (90.0 * ((grade + b) % 4)) * kDeg;
      RunOptions o;
      o.profile = "ideal";
      o.child_start_M = StartAroundMother(*config_, distance_m, bearing, heading);
      for (control::DockingMode mode :
           {control::DockingMode::kCoordinated, control::DockingMode::kIndependent}) {
        if (mode == control::DockingMode::kIndependent && !IndependentPossible(o.child_start_M))
          continue;
        o.mode = mode;
        const RunSummary s = Run(o);
        ++runs;
        docked += s.success;
        if (!s.success) failures.push_back(Describe(o, s));
      }
    }
  }
  std::printf("ideal grid: %d/%d docked\n", docked, runs);
  for (const std::string& f : failures) std::printf("  %s\n", f.c_str());
  EXPECT_EQ(docked, runs);
}

// MDOCK_TRIALS (default 24) sets how many: `MDOCK_TRIALS=200 docking_run_test
// --gtest_filter='*RealisticProfile*'` gives the README's figures.
TEST_F(DockingRunTest, RealisticProfileDocksFromSeededRandomStarts) {
  const char* env = std::getenv("MDOCK_TRIALS");
  const int trials = env ? std::max(1, std::atoi(env)) : 24;
  util::Random random(777);
  int runs = 0, docked = 0;
  double time_sum_s = 0.0, max_dxe_cm = 0.0, max_dalpha_deg = 0.0;
  std::vector<std::string> failures;
  for (int i = 0; i < trials; ++i) {
    RunOptions o;
    o.seed = 1000 + i;
    const double distance_m = random.Uniform(0.5, 2.6);
    const double bearing = random.Uniform(-kPi, kPi);
    const double heading = random.Uniform(-kPi, kPi);
    o.child_start_M = StartAroundMother(*config_, distance_m, bearing, heading);
    const RunSummary s = Run(o);
    ++runs;
    docked += s.success;
    time_sum_s += s.time_s;
    if (s.entered_directed) {
      max_dxe_cm = std::max(max_dxe_cm, std::fabs(s.final_dxe_cm));
      max_dalpha_deg = std::max(max_dalpha_deg, std::fabs(s.final_dalpha_deg));
    }
    if (!s.success) failures.push_back(Describe(o, s));
  }
  std::printf(
      "realistic: %d/%d docked, mean time %.1f s, at C3 max |dxe| %.2f cm, max |dalpha| %.2f deg\n",
      docked, runs, time_sum_s / runs, max_dxe_cm, max_dalpha_deg);
  for (const std::string& f : failures) std::printf("  %s\n", f.c_str());
  EXPECT_EQ(docked, runs);
  // Eq. 12 and eq. 16 for this world (mdock precision --config config/world.yaml
  // --calibration config/calibration.yaml): 0.817 cm and 2.556 deg.
  EXPECT_LT(max_dxe_cm, 0.817);
  EXPECT_LT(max_dalpha_deg, 2.556);
}

// Every features message the child sends is accounted for exactly once, in the summary and
// in its JSON: sent = lost + delivered + in_flight; delivered = superseded + taken (she is
// handed the last of a step's arrivals); taken = accepted + rejected + dropped_at_restart.
void ExpectMessageCountsAddUp(const WorldConfig& config, const RunOptions& o, const RunSummary& s,
                              const std::string& what) {
  const LinkStats& l = s.link;
  const robot::MotherMessageCounts& m = s.mother_messages;
  ASSERT_TRUE(s.mother_messages_counted) << what;
  EXPECT_EQ(l.sent, static_cast<std::uint64_t>(s.frames)) << what << ": one message a frame";
  EXPECT_EQ(l.sent, l.lost + l.delivered + l.in_flight) << what;
  EXPECT_EQ(l.delivered, s.mother_superseded + m.arrived) << what;
  EXPECT_EQ(m.arrived, m.accepted + m.rejected + m.dropped_at_restart) << what;
  EXPECT_EQ(m.dropped_at_restart, 0u) << what << ": one docking, no restart";
  const nlohmann::json j = SummaryJson(config, o, s);
  const nlohmann::json& jl = j.at("link");
  const nlohmann::json& jm = j.at("mother_messages");
  EXPECT_EQ(jl.at("sent").get<std::uint64_t>(), jl.at("lost").get<std::uint64_t>() +
                                                    jl.at("delivered").get<std::uint64_t>() +
                                                    jl.at("in_flight").get<std::uint64_t>())
      << what << ": " << j.dump();
  EXPECT_EQ(jm.at("delivered"), jl.at("delivered")) << what;
  EXPECT_EQ(jm.at("delivered").get<std::uint64_t>(),
            jm.at("superseded").get<std::uint64_t>() + jm.at("taken").get<std::uint64_t>())
      << what << ": " << j.dump();
  EXPECT_EQ(jm.at("taken").get<std::uint64_t>(),
            jm.at("accepted").get<std::uint64_t>() + jm.at("rejected").get<std::uint64_t>() +
                jm.at("dropped_at_restart").get<std::uint64_t>())
      << what << ": " << j.dump();
}

TEST_F(DockingRunTest, MessageCountsAddUpExactly) {
  // The realistic profile (5 % lost, 0-50 ms delay: one arrival a step) from the README's
  // start and seeded random ones; then a slower link (0-300 ms, over four steps) on which
  // messages overtake each other, so that some are superseded and some refused as late.
  WorldConfig slow = *config_;
  slow.profiles["realistic"].link_delay_max_ms = 300.0;
  util::Random random(4242);
  std::uint64_t in_flight = 0, superseded = 0, rejected = 0;
  for (int i = 0; i < 8; ++i) {
    const bool slow_link = i >= 4;
    RunOptions o;
    o.seed = 50 + i;
    o.child_start_M = i % 4 == 0
                          ? Pose2{-1.6, 0.6, 160.0 * kDeg}
                          : StartAroundMother(*config_, random.Uniform(0.6, 2.2),
                                              random.Uniform(-kPi, kPi), random.Uniform(-kPi, kPi));
    const WorldConfig& config = slow_link ? slow : *config_;
    const RunSummary s = RunDocking(config, *calibration_, o);
    const std::string what = std::string(slow_link ? "slow link, " : "") + Describe(o, s);
    std::printf(
        "%s: sent %llu = lost %llu + delivered %llu + in flight %llu; superseded %llu, "
        "accepted %llu, rejected %llu\n",
        what.c_str(), static_cast<unsigned long long>(s.link.sent),
        static_cast<unsigned long long>(s.link.lost),
        static_cast<unsigned long long>(s.link.delivered),
        static_cast<unsigned long long>(s.link.in_flight),
        static_cast<unsigned long long>(s.mother_superseded),
        static_cast<unsigned long long>(s.mother_messages.accepted),
        static_cast<unsigned long long>(s.mother_messages.rejected));
    ExpectMessageCountsAddUp(config, o, s, what);
    if (slow_link) {
      superseded += s.mother_superseded;
      rejected += s.mother_messages.rejected;
    }
    in_flight += s.link.in_flight;
  }
  // Each category occurs, so each term of the sums is exercised.
  EXPECT_GT(in_flight, 0u);
  EXPECT_GT(superseded, 0u);
  EXPECT_GT(rejected, 0u);
}

// ---------------------------------------------------------------------------------------
// Helpers of the tests below.

// Exactly equal, or both NaN (a NaN is reproduced as faithfully as a number).
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool Same(const Pose2& a, const Pose2& b) {
  return Same(a.x_m, b.x_m) && Same(a.y_m, b.y_m) && Same(a.yaw_rad, b.yaw_rad);
}

bool Same(const TrajectoryRow& a, const TrajectoryRow& b) {
  return Same(a.t_s, b.t_s) && Same(a.X_WK, b.X_WK) && Same(a.mother_yaw_rad, b.mother_yaw_rad) &&
         Same(a.child_v_mps, b.child_v_mps) && Same(a.child_omega_radps, b.child_omega_radps) &&
         Same(a.mother_omega_radps, b.mother_omega_radps) && a.platform_raised == b.platform_raised;
}
bool Same(const FeatureRow& a, const FeatureRow& b) {
  return Same(a.t_s, b.t_s) && a.frame == b.frame && a.found == b.found && Same(a.uh_px, b.uh_px) &&
         Same(a.vh_px, b.vh_px) && Same(a.kh, b.kh) && Same(a.su_px, b.su_px) && a.ng == b.ng &&
         Same(a.fit_rms_px, b.fit_rms_px) && Same(a.true_alpha_rad, b.true_alpha_rad) &&
         Same(a.true_xe_m, b.true_xe_m) && Same(a.true_ye_m, b.true_ye_m) &&
         a.model_in_view == b.model_in_view && Same(a.model_uh_px, b.model_uh_px) &&
         Same(a.model_vh_px, b.model_vh_px) && Same(a.model_kh, b.model_kh) &&
         Same(a.model_su_px, b.model_su_px) && Same(a.kh_corrected, b.kh_corrected);
}
bool Same(const StateRow& a, const StateRow& b) {
  return Same(a.t_s, b.t_s) && a.child == b.child && a.mother == b.mother;
}
bool Same(const EventRow& a, const EventRow& b) {
  return Same(a.t_s, b.t_s) && a.robot == b.robot && a.from == b.from && a.to == b.to &&
         a.cause == b.cause;
}

// The first row in which two tables differ ("" when they are the same).
template <class Row>
std::string FirstDifference(const char* table, const std::vector<Row>& a,
                            const std::vector<Row>& b) {
  if (a.size() != b.size()) {
    return std::string(table) + ": " + std::to_string(a.size()) + " rows against " +
           std::to_string(b.size());
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i], b[i])) return std::string(table) + ": row " + std::to_string(i) + " differs";
  }
  return "";
}

std::string FirstDifference(const RunRecord& a, const RunRecord& b) {
  for (const std::string& d : {FirstDifference("trajectory", a.trajectory, b.trajectory),
                               FirstDifference("features", a.features, b.features),
                               FirstDifference("states", a.states, b.states),
                               FirstDifference("events", a.events, b.events)}) {
    if (!d.empty()) return d;
  }
  return "";
}

// Every field of the summary but wall_time_s that differs, comma separated.
std::string SummaryDifferences(const RunSummary& a, const RunSummary& b) {
  std::string d;
  auto check = [&](bool same, const char* name) {
    if (!same) d += std::string(d.empty() ? "" : ", ") + name;
  };
  check(a.success == b.success, "success");
  check(a.failure == b.failure, "failure");
  check(a.failure_detail == b.failure_detail, "failure_detail");
  check(Same(a.time_s, b.time_s), "time_s");
  check(Same(a.child_path_m, b.child_path_m), "child_path_m");
  check(Same(a.mother_rotation_rad, b.mother_rotation_rad), "mother_rotation_rad");
  check(a.entered_directed == b.entered_directed, "entered_directed");
  check(Same(a.final_dxe_cm, b.final_dxe_cm), "final_dxe_cm");
  check(Same(a.final_dalpha_deg, b.final_dalpha_deg), "final_dalpha_deg");
  check(Same(a.entry_time_s, b.entry_time_s), "entry_time_s");
  check(Same(a.entry_axis_offset_cm, b.entry_axis_offset_cm), "entry_axis_offset_cm");
  check(Same(a.entry_heading_error_deg, b.entry_heading_error_deg), "entry_heading_error_deg");
  check(a.c4_events == b.c4_events, "c4_events");
  check(a.retries == b.retries, "retries");
  check(a.frames == b.frames, "frames");
  check(a.frames_found == b.frames_found, "frames_found");
  check(a.link.sent == b.link.sent && a.link.lost == b.link.lost &&
            a.link.delivered == b.link.delivered,
        "link");
  check(Same(a.gain, b.gain) && Same(a.cast_r, b.cast_r) && Same(a.cast_g, b.cast_g) &&
            Same(a.cast_b, b.cast_b) && Same(a.blur_sigma_px, b.blur_sigma_px),
        "photometry draws");
  return d;
}

struct Stats {
  double median = 0.0, p95 = 0.0, max = 0.0;
};
Stats AbsStats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  for (double& x : v) x = std::fabs(x);
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  s.max = v.back();
  return s;
}

// kh dv/du of H_GS imaged through the camera at X_WC (its ends projected exactly, eq. 4).
double ImagedKh(const geometry::CameraIntrinsics& camera, const MotherParts& parts,
                const WorldSpec& world, const Eigen::Isometry3d& X_WC, const Pose2& X_WM) {
  const Eigen::Vector3d ih_W = IhInWorld(parts, X_WM);
  const Eigen::Vector3d along_W(-std::sin(X_WM.yaw_rad), std::cos(X_WM.yaw_rad), 0.0);  // +y of M
  geometry::ImagePointPx a, b;
  const double half = world.benchmark.width_m / 2.0;
  if (!ProjectWorldPoint(camera, X_WC, ih_W - half * along_W, &a) ||
      !ProjectWorldPoint(camera, X_WC, ih_W + half * along_W, &b)) {
    return std::nan("");
  }
  return (b.v_px - a.v_px) / (b.u_px - a.u_px);
}

// How far the realistic profile's mount errors without roll (yaw and pitch +-angle, the
// position +-offset, each at -, 0 or +) can move the true kh from the nominal camera's.
double MountKhEnvelope(const WorldConfig& config, const NoiseProfile& profile, const Pose2& X_WK,
                       const Pose2& X_WM) {
  const WorldSpec& world = config.world;
  const MotherParts parts = BuildMotherParts(world);
  const geometry::CameraIntrinsics camera = config.system.intrinsics();
  const double tilt = config.system.camera.tilt_deg * kDeg;
  const double nominal =
      ImagedKh(camera, parts, world, ChildCameraPose(world.child, tilt, X_WK), X_WM);
  const double a = profile.mount_angle_error_deg * kDeg;
  const double o = profile.mount_offset_error_mm / 1000.0;
  double envelope = 0.0;
  for (int i = 0; i < 243; ++i) {  // 3^5 combinations
    int code = i;
    auto next = [&code](double magnitude) {
      const double value = magnitude * (code % 3 - 1);
      code /= 3;
      return value;
    };
    CameraMountError e;
    e.yaw_rad = next(a);
    e.pitch_rad = next(a);
    e.lateral_m = next(o);
    e.forward_m = next(o);
    e.vertical_m = next(o);
    const double kh =
        ImagedKh(camera, parts, world, ChildCameraPose(world.child, tilt, X_WK, e), X_WM);
    if (std::isfinite(kh)) envelope = std::max(envelope, std::fabs(kh - nominal));
  }
  return envelope;
}

const EventRow* FindEvent(const RunRecord& r, const std::string& robot, const std::string& to,
                          double after_s = -1.0) {
  for (const EventRow& e : r.events) {
    if (e.robot == robot && e.to == to && e.t_s > after_s) return &e;
  }
  return nullptr;
}

// The start to reproduce a run with: x, y in m and the heading in deg, to 4 decimals.
std::string ExactStart(const RunOptions& o) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f deg)", o.child_start_M.x_m, o.child_start_M.y_m,
                o.child_start_M.yaw_rad / kDeg);
  return buf;
}

void PrintEvents(const RunRecord& r) {
  for (const EventRow& e : r.events) {
    std::printf("    %6.2f %-6s %s -> %s  (%s)\n", e.t_s, e.robot.c_str(), e.from.c_str(),
                e.to.c_str(), e.cause.c_str());
  }
}

// ---------------------------------------------------------------------------------------

// Sweep safety: starts close beside, in front of or behind her (inside the circle her
// station sweeps), drawn at random from a seed, any heading. Before her proximity ring held
// her turn and the child cleared the sweep, her station swung a wall into most of them.
TEST_F(DockingRunTest, StartsCloseBesideAndInFrontOfTheMotherDock) {
  util::Random r(2026);
  const CollisionModel collision(config_->world, BuildMotherParts(config_->world));
  int runs = 0, inside_sweep = 0;
  while (runs < 14) {
    const double radius_m = r.Uniform(0.33, 0.9), bearing = r.Uniform(-kPi, kPi);
    RunOptions o;
    o.child_start_M = {radius_m * std::cos(bearing), radius_m * std::sin(bearing),
                       r.Uniform(-kPi, kPi)};
    o.seed = static_cast<std::uint64_t>(runs + 1);
    if (!CheckStartPose(*config_, o.child_start_M).empty()) continue;
    ++runs;
    for (const Point2& p : collision.ChildFootprint(o.child_start_M)) {
      if (std::hypot(p.x_m, p.y_m) < 0.572) {
        ++inside_sweep;
        break;
      }
    }
    RunRecord record;
    const RunSummary s = Run(o, &record);
    EXPECT_TRUE(s.success) << Describe(o, s);
  }
  EXPECT_GE(inside_sweep, 7);  // most start where her turn would sweep into them
}

// The repeatability experiment's range grade (3.9 m, 1.5x the farthest of the paper's)
// does not fit the configured room: it runs with the room moved out by 1.3 m, its walls
// and its clutter as near to those starts as they are to the 2.6 m starts here.
TEST_F(DockingRunTest, WithRoomMovedOutMovesTheWallsAndEveryClutterBoxOut) {
  EXPECT_EQ(DumpWorldConfig(WithRoomMovedOut(*config_, 0.0)), DumpWorldConfig(*config_));
  EXPECT_THROW(WithRoomMovedOut(*config_, -0.1), std::invalid_argument);
  const WorldConfig moved = WithRoomMovedOut(*config_, 1.3);
  EXPECT_DOUBLE_EQ(moved.world.room.half_size_m, config_->world.room.half_size_m + 1.3);
  const CollisionModel collision(config_->world, BuildMotherParts(config_->world));
  const std::vector<ClutterBox>& before = config_->world.room.clutter;
  const std::vector<ClutterBox>& after = moved.world.room.clutter;
  ASSERT_EQ(after.size(), before.size());
  ASSERT_FALSE(before.empty());
  for (std::size_t i = 0; i < before.size(); ++i) {
    SCOPED_TRACE(i);
    // 1.3 m farther from the mother's footprint (to the millimetre: the footprint, body and
    // station, is not convex, and the box at (-2.2, 3.65) is nearly as near the station's
    // corner as the body's), and nothing else changed.
    EXPECT_NEAR(collision.DistanceToMother({after[i].x_m, after[i].y_m}, Pose2{}),
                collision.DistanceToMother({before[i].x_m, before[i].y_m}, Pose2{}) + 1.3, 1e-3);
    EXPECT_EQ(after[i].yaw_deg, before[i].yaw_deg);
    EXPECT_EQ(after[i].length_m, before[i].length_m);
    EXPECT_EQ(after[i].colour, before[i].colour);
  }
  EXPECT_TRUE(moved.Validate().empty());
  // Every bearing and heading: a 3.9 m start fits the moved room as a 2.6 m start fits the
  // configured one; the configured one refuses most of them, every one behind her.
  int refused_here = 0;
  for (int i = 0; i < 360; ++i) {
    const double bearing = -kPi + 2.0 * kPi * i / 360.0;
    for (double heading : {0.0, 1.0, 2.0, -2.5}) {
      EXPECT_TRUE(CheckStartPose(moved, StartAroundMother(moved, 3.9, bearing, heading)).empty())
          << bearing;
      EXPECT_TRUE(
          CheckStartPose(*config_, StartAroundMother(*config_, 2.6, bearing, heading)).empty())
          << bearing;
      const bool refused =
          !CheckStartPose(*config_, StartAroundMother(*config_, 3.9, bearing, heading)).empty();
      refused_here += refused;
      if (std::fabs(bearing) >= 160.0 * kDeg) EXPECT_TRUE(refused) << bearing;
    }
  }
  EXPECT_GT(refused_here, 360 * 4 / 2);
}

// The range grade under the harsh profile. A camera pitched up 2 deg more than its mount
// says images a benchmark 3.9 m away below the horizon it assumes; the child took that for
// "at the gate", reversed, and hit the clutter behind it (the first start here, trial 244
// of `mdock experiment repeatability --profile harsh`). The distance now comes from su
// there (control::DistanceToMotherCentreM). Seeded random starts at 3.9 m, and one close.
TEST_F(DockingRunTest, HarshStartsAtTheRangeGradeDockInTheRoomMovedOut) {
  const WorldConfig moved = WithRoomMovedOut(*config_, 1.3);
  std::vector<RunOptions> runs;
  RunOptions o;
  o.profile = "harsh";
  o.child_start_M = {0.9315, 4.0985, 124.987 * kDeg};
  o.seed = 6368995274019226376u;
  runs.push_back(o);
  util::Random random(1313);
  for (int i = 0; i < 6; ++i) {
    const double bearing = random.Uniform(-kPi, kPi), heading = random.Uniform(-kPi, kPi);
    o.child_start_M = StartAroundMother(moved, 3.9, bearing, heading);
    o.seed = 3900 + i;
    runs.push_back(o);
  }
  o.child_start_M = StartAroundMother(moved, 0.5, 2.0, -1.0);
  o.seed = 500;
  runs.push_back(o);
  for (const RunOptions& r : runs) {
    ASSERT_TRUE(CheckStartPose(moved, r.child_start_M).empty());
    const RunSummary s = RunDocking(moved, *calibration_, r);
    EXPECT_TRUE(s.success) << Describe(r, s);
  }
}

TEST_F(DockingRunTest, SameSeedGivesBitIdenticalRecords) {
  RunOptions o;
  o.profile = "realistic";
  o.seed = 31;
  o.child_start_M = StartAroundMother(*config_, 1.3, 130 * kDeg, -70 * kDeg);
  RunRecord first, second, other;
  const RunSummary s1 = Run(o, &first);
  const RunSummary s2 = Run(o, &second);
  RunOptions o_other = o;
  o_other.seed = 32;
  const RunSummary s3 = Run(o_other, &other);
  std::printf(
      "seed 31 twice: %zu trajectory, %zu feature, %zu state, %zu event rows, %s t=%.3f s; "
      "seed 32: %s t=%.3f s, gain %.4f vs %.4f\n",
      first.trajectory.size(), first.features.size(), first.states.size(), first.events.size(),
      s1.success ? "docked" : ToString(s1.failure), s1.time_s,
      s3.success ? "docked" : ToString(s3.failure), s3.time_s, s1.gain, s3.gain);
  ASSERT_GT(first.trajectory.size(), 10u);
  ASSERT_GT(first.events.size(), 2u);
  EXPECT_EQ(FirstDifference(first, second), "");
  EXPECT_EQ(SummaryDifferences(s1, s2), "");
  EXPECT_NE(FirstDifference(first, other), "");
  EXPECT_NE(SummaryDifferences(s1, s3), "");
}

TEST_F(DockingRunTest, MeasuredKhAgreesWithTheModelWhereSuIsLarge) {
  const NoiseProfile& realistic = config_->profiles.at("realistic");
  struct Sample {
    double raw_err, corrected_err, envelope;
  };
  auto collect = [&](const std::string& profile, std::vector<Sample>& samples) {
    const double bearings_deg[] = {180.0, 155.0, -150.0};
    for (int i = 0; i < 3; ++i) {
      RunOptions o;
      o.profile = profile;
      o.seed = 500 + i;
      o.child_start_M =
          StartAroundMother(*config_, 0.9 + 0.3 * i, bearings_deg[i] * kDeg, 20.0 * kDeg);
      RunRecord r;
      const RunSummary s = Run(o, &r);
      EXPECT_TRUE(s.success) << Describe(o, s);
      ASSERT_EQ(r.features.size(), r.trajectory.size());
      for (std::size_t k = 0; k < r.features.size(); ++k) {
        const FeatureRow& f = r.features[k];
        if (!f.found || !f.model_in_view || f.su_px < 150.0) continue;
        const TrajectoryRow& t = r.trajectory[k];
        samples.push_back(
            {f.kh - f.model_kh, f.kh_corrected - f.model_kh,
             MountKhEnvelope(*config_, realistic, t.X_WK, {0.0, 0.0, t.mother_yaw_rad})});
      }
    }
  };
  std::vector<Sample> ideal, real;
  collect("ideal", ideal);
  collect("realistic", real);
  ASSERT_GE(ideal.size(), 30u);
  ASSERT_GE(real.size(), 30u);
  struct Report {
    Stats raw, corrected, envelope;
    int corrected_beyond = 0, raw_beyond = 0;  // frames off the model by more than the bound
  };
  // The detector's own kh error where su >= 150 px: measured on the ideal profile (no
  // noise, no mount error) as at most 0.0028 corrected, 0.0012 raw; 0.003 allows for it.
  constexpr double kDetectorAllowance = 0.003;
  auto report = [&](const char* name, const std::vector<Sample>& v) {
    Report rep;
    std::vector<double> raw, corrected, envelope;
    for (const Sample& s : v) {
      raw.push_back(s.raw_err);
      corrected.push_back(s.corrected_err);
      envelope.push_back(s.envelope);
      rep.corrected_beyond += std::fabs(s.corrected_err) > s.envelope + kDetectorAllowance;
      rep.raw_beyond += std::fabs(s.raw_err) > s.envelope + kDetectorAllowance;
    }
    rep.raw = AbsStats(raw);
    rep.corrected = AbsStats(corrected);
    rep.envelope = AbsStats(envelope);
    std::printf(
        "%s, %zu frames with su >= 150 px: |kh - model_kh| raw median %.4f p95 %.4f max %.4f; "
        "corrected median %.4f p95 %.4f max %.4f; mount-error envelope median %.4f max "
        "%.4f; beyond envelope + %.3f: corrected %d, raw %d frames\n",
        name, v.size(), rep.raw.median, rep.raw.p95, rep.raw.max, rep.corrected.median,
        rep.corrected.p95, rep.corrected.max, rep.envelope.median, rep.envelope.max,
        kDetectorAllowance, rep.corrected_beyond, rep.raw_beyond);
    return rep;
  };
  const Report i = report("ideal", ideal);
  const Report r = report("realistic", real);
  // Ideal: no roll, no mount error; what is left is the detector's.
  EXPECT_LT(i.corrected.median, 0.001);
  EXPECT_LT(i.corrected.max, kDetectorAllowance);
  EXPECT_LT(i.raw.max, kDetectorAllowance);
  // Realistic: the roll (up to 0.0175 in kh) is removed; what is left is the true kh change
  // the mount's yaw, pitch and offsets cause (the envelope, evaluated per frame by projecting
  // H_GS through the camera with those errors) plus the detector's error.
  EXPECT_EQ(r.corrected_beyond, 0);
  EXPECT_LT(r.corrected.median, r.envelope.median);
  EXPECT_LT(r.corrected.median, r.raw.median);
  EXPECT_LT(r.corrected.max, config_->system.entry_tolerances().dk / 2.0);
}

// Experiment II: the child is picked up while approaching and put down elsewhere, its back
// to the benchmark. It loses the features (C4), moves on, links again and docks; the mother
// keeps aligning throughout.
TEST_F(DockingRunTest, InterferenceMidApproachTriggersC4AndStillDocks) {
  RunOptions o;
  o.seed = 41;
  o.child_start_M = StartAroundMother(*config_, 2.0, 160 * kDeg, -90 * kDeg);
  RunRecord undisturbed;
  const RunSummary s0 = Run(o, &undisturbed);
  ASSERT_TRUE(s0.success) << Describe(o, s0);
  const EventRow* approaching = FindEvent(undisturbed, "child", "approaching");
  ASSERT_NE(approaching, nullptr);
  const double at_s = approaching->t_s + 3.0;
  // Until at_s the disturbed run is the undisturbed one.
  std::size_t k = 0;
  while (k < undisturbed.states.size() && undisturbed.states[k].t_s < at_s) ++k;
  ASSERT_LT(k, undisturbed.states.size());
  ASSERT_EQ(undisturbed.states[k].child, control::ChildState::kApproaching);
  ASSERT_EQ(undisturbed.states[k].mother, control::MotherState::kAligning);

  // 1.2 m from the station entrance, 35 deg off its axis, facing straight away from Ih.
  const MotherParts parts = BuildMotherParts(config_->world);
  const Pose2 X_WM{0.0, 0.0, undisturbed.trajectory[k].mother_yaw_rad};
  const double off_axis = 35 * kDeg;
  const Point2 p_W =
      Transform(X_WM, {parts.entrance_x_m - 1.2 * std::cos(off_axis), -1.2 * std::sin(off_axis)});
  const Point2 ih_W = Transform(X_WM, {parts.ih_x_m, parts.ih_y_m});
  const Pose2 put_down{p_W.x_m, p_W.y_m, std::atan2(p_W.y_m - ih_W.y_m, p_W.x_m - ih_W.x_m)};
  o.interferences = {{at_s, put_down}};
  RunRecord r;
  const RunSummary s = Run(o, &r);
  std::printf("interference at %.2f s (approaching since %.2f s) to (%.2f, %.2f, %.0f deg): %s\n",
              at_s, approaching->t_s, put_down.x_m, put_down.y_m, put_down.yaw_rad / kDeg,
              Describe(o, s).c_str());
  std::printf("  undisturbed t=%.2f s; disturbed t=%.2f s, c4_events %d, retries %d\n", s0.time_s,
              s.time_s, s.c4_events, s.retries);
  PrintEvents(r);

  const EventRow* moved = FindEvent(r, "world", "");
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->cause.rfind("interference", 0), 0u) << moved->cause;
  const EventRow* c4 = FindEvent(r, "child", "linking", moved->t_s - 1e-9);
  ASSERT_NE(c4, nullptr);
  EXPECT_EQ(c4->cause.rfind("C4", 0), 0u) << c4->cause;
  EXPECT_GE(s.c4_events, 1);
  const EventRow* c1 = FindEvent(r, "child", "approaching", c4->t_s);
  ASSERT_NE(c1, nullptr);
  EXPECT_EQ(c1->cause.rfind("C1", 0), 0u) << c1->cause;
  int aligning_rows = 0;
  for (const StateRow& row : r.states) {
    if (row.t_s < moved->t_s || row.t_s > c1->t_s) continue;
    ++aligning_rows;
    ASSERT_EQ(row.mother, control::MotherState::kAligning)
        << "at " << row.t_s << " s the mother is " << control::ToString(row.mother);
  }
  EXPECT_GT(aligning_rows, 5);
  EXPECT_TRUE(s.success) << Describe(o, s);
}

TEST_F(DockingRunTest, UndockAfterDocking) {
  RunOptions o;
  o.seed = 61;
  o.undock = true;
  o.child_start_M = StartAroundMother(*config_, 1.0, 170 * kDeg, -20 * kDeg);
  RunRecord r;
  const RunSummary s = Run(o, &r);
  ASSERT_FALSE(r.trajectory.empty());
  const TrajectoryRow& last = r.trajectory.back();
  const Pose2 X_WM{0.0, 0.0, last.mother_yaw_rad};
  const MotherParts parts = BuildMotherParts(config_->world);
  const CollisionModel collision(config_->world, parts);
  const Pose2 X_MK = Compose(Inverse(X_WM), last.X_WK);
  std::printf(
      "undock: %s; last pose in M (%.3f, %.3f, %.1f deg), entrance at x = %.3f, "
      "centre %.3f m from the mother's footprint\n",
      Describe(o, s).c_str(), X_MK.x_m, X_MK.y_m, X_MK.yaw_rad / kDeg, parts.entrance_x_m,
      collision.DistanceToMother({last.X_WK.x_m, last.X_WK.y_m}, X_WM));
  PrintEvents(r);
  EXPECT_TRUE(s.success) << Describe(o, s);
  EXPECT_NE(FindEvent(r, "child", "docked"), nullptr);
  EXPECT_EQ(r.states.back().child, control::ChildState::kUndocked);
  EXPECT_FALSE(collision.OnPlatform(last.X_WK, X_WM));
  EXPECT_FALSE(collision.OverlapsMother(last.X_WK, X_WM));
  EXPECT_EQ(collision.FirstContact(last.X_WK, X_WM), ContactPart::kNone);
  EXPECT_EQ(last.child_v_mps, 0.0);
  EXPECT_EQ(last.child_omega_radps, 0.0);
}

TEST_F(DockingRunTest, FailureCausesAreTyped) {
  auto expect_stopped = [](const char* what, const RunRecord& r, bool child_too) {
    ASSERT_FALSE(r.trajectory.empty()) << what;
    const TrajectoryRow& last = r.trajectory.back();
    std::printf(
        "  %s: last commands child (%.3f m/s, %.3f rad/s), mother %.3f rad/s; states %s, %s\n",
        what, last.child_v_mps, last.child_omega_radps, last.mother_omega_radps,
        control::ToString(r.states.back().child), control::ToString(r.states.back().mother));
    if (child_too) {
      EXPECT_EQ(last.child_v_mps, 0.0) << what;
      EXPECT_EQ(last.child_omega_radps, 0.0) << what;
    }
    EXPECT_EQ(last.mother_omega_radps, 0.0) << what;
  };
  const MotherParts parts = BuildMotherParts(config_->world);

  // (a) In front of the mother: her station, and the benchmark's plate, face away. The
  // mother does not turn in independent mode, so the child never sees the benchmark.
  {
    RunOptions o;
    o.mode = control::DockingMode::kIndependent;
    o.seed = 71;
    o.child_start_M = StartAroundMother(*config_, 1.0, 0.0, 90 * kDeg);
    RunRecord r;
    const RunSummary s = Run(o, &r);
    std::printf("not_found: %s, %d/%d frames found\n", Describe(o, s).c_str(), s.frames_found,
                s.frames);
    EXPECT_FALSE(s.success);
    EXPECT_EQ(s.failure, RunFailure::kNotFound);
    EXPECT_EQ(s.frames_found, 0);
    expect_stopped("not_found", r, true);
  }
  // (b) A low box (below the camera, so it hides nothing above it) across the straight
  // line from the child to the entrance: the controllers do not avoid obstacles.
  {
    WorldConfig world = *config_;
    ClutterBox box;
    box.x_m = parts.entrance_x_m - 0.8;
    box.length_m = 0.12;
    box.width_m = 0.50;
    box.height_m = 0.05;
    box.colour = {128, 128, 128};
    world.world.room.clutter.push_back(box);
    RunOptions o;
    o.seed = 72;
    o.child_start_M = {parts.entrance_x_m - 1.6, 0.0, 0.0};
    ASSERT_TRUE(CheckStartPose(world, o.child_start_M).empty());
    RunRecord r;
    const RunSummary s = RunDocking(world, *calibration_, o, &r);
    std::printf("collision: %s\n", Describe(o, s).c_str());
    EXPECT_FALSE(s.success);
    EXPECT_EQ(s.failure, RunFailure::kCollision);
    EXPECT_NE(s.failure_detail.find("clutter"), std::string::npos) << s.failure_detail;
    expect_stopped("collision", r, false);
  }
  // (c) Far too little time.
  {
    RunOptions o;
    o.seed = 73;
    o.max_time_s = 3.0;
    o.child_start_M = StartAroundMother(*config_, 1.5, 150 * kDeg, 0.0);
    RunRecord r;
    const RunSummary s = Run(o, &r);
    std::printf("timeout: %s\n", Describe(o, s).c_str());
    EXPECT_FALSE(s.success);
    EXPECT_EQ(s.failure, RunFailure::kTimeout);
    EXPECT_LE(s.time_s, 3.0 + 1e-9);
    expect_stopped("timeout", r, false);
  }
}

// Independent docking works where the child can see the benchmark: in front of the
// station (the mother's -x side, bearing pi), within +-40 deg of its entry axis.
TEST_F(DockingRunTest, RealisticIndependentDocksWhereTheBenchmarkIsInView) {
  util::Random random(4040);
  int docked = 0;
  const int runs = 7;
  for (int i = 0; i < runs; ++i) {
    RunOptions o;
    o.mode = control::DockingMode::kIndependent;
    o.seed = 800 + i;
    o.child_start_M =
        StartAroundMother(*config_, random.Uniform(0.8, 2.2),
                          kPi + random.Uniform(-40.0, 40.0) * kDeg, random.Uniform(-kPi, kPi));
    ASSERT_TRUE(IndependentPossible(o.child_start_M));
    const RunSummary s = Run(o);
    docked += s.success;
    std::printf("  %s, retries %d, c4 %d, start %s\n", Describe(o, s).c_str(), s.retries,
                s.c4_events, ExactStart(o).c_str());
    EXPECT_TRUE(s.success) << Describe(o, s);
  }
  std::printf("realistic independent in view: %d/%d docked\n", docked, runs);
}

// Where the entry does not face the child, the mother turning it towards the child is
// faster than the child driving round to the entry axis.
TEST_F(DockingRunTest, CoordinatedIsFasterThanIndependentWhereTheEntryDoesNotFaceTheChild) {
  struct Start {
    double off_axis_deg, distance_m;
  };
  // Independent docking needs the benchmark detected first: beyond about 65 deg off the
  // entry axis the plate is seen too obliquely (the detector's |kh| < 0.35) and it fails.
  for (const Start& start : {Start{62.0, 1.6}, Start{-65.0, 2.0}, Start{60.0, 2.4}}) {
    const double off_axis_deg = start.off_axis_deg;
    RunOptions o;
    o.profile = "ideal";
    const double bearing = kPi - off_axis_deg * kDeg;
    o.child_start_M =
        StartAroundMother(*config_, start.distance_m, bearing, bearing + kPi);  // facing her
    ASSERT_TRUE(IndependentPossible(o.child_start_M)) << off_axis_deg;
    o.mode = control::DockingMode::kCoordinated;
    const RunSummary coordinated = Run(o);
    o.mode = control::DockingMode::kIndependent;
    const RunSummary independent = Run(o);
    std::printf(
        "%+.0f deg off the entry axis, start %s: coordinated %.2f s, independent %.2f s "
        "(retries %d)\n",
        off_axis_deg, ExactStart(o).c_str(), coordinated.time_s, independent.time_s,
        independent.retries);
    EXPECT_TRUE(coordinated.success) << Describe(o, coordinated);
    EXPECT_TRUE(independent.success) << Describe(o, independent);
    EXPECT_LT(coordinated.time_s, independent.time_s) << off_axis_deg;
  }
}

}  // namespace
}  // namespace mdock::sim
