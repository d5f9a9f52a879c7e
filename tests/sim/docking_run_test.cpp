// Closed-loop dockings through the real renderer, detector and task machines.
#include "mdock/sim/docking_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mdock/config/calibration_file.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

class DockingRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new WorldConfig(LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml"));
    calibration_ = new control::Calibration(config::LoadCalibrationFile(config_->CalibrationPath()).calibration);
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
                  s.success ? "docked" : "FAILED", s.failure.c_str(), s.failure_detail.c_str(),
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
        if (mode == control::DockingMode::kIndependent && !IndependentPossible(o.child_start_M)) continue;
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

TEST_F(DockingRunTest, RealisticProfileDocksFromSeededRandomStarts) {
  util::Random random(2026);
  int runs = 0, docked = 0;
  std::vector<std::string> failures;
  for (int i = 0; i < 24; ++i) {
    RunOptions o;
    o.seed = 100 + i;
    o.child_start_M = StartAroundMother(*config_, random.Uniform(0.5, 2.6), random.Uniform(-kPi, kPi),
                                        random.Uniform(-kPi, kPi));
    const RunSummary s = Run(o);
    ++runs;
    docked += s.success;
    if (!s.success) failures.push_back(Describe(o, s));
  }
  std::printf("realistic: %d/%d docked\n", docked, runs);
  for (const std::string& f : failures) std::printf("  %s\n", f.c_str());
  EXPECT_EQ(docked, runs);
}

}  // namespace
}  // namespace mdock::sim
