#include "mdock/experiments/experiment_plan.hpp"

#include <cmath>

#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"

namespace mdock::experiments {

namespace {

using util::kPi;
constexpr double kDeg = util::kRadPerDeg;

// Streams of the experiment's seed: each trial's start draws, and each trial's run.
constexpr std::uint64_t kStartStream = 1u << 20;
constexpr std::uint64_t kRunStream = 2u << 20;

}  // namespace

const char* ToString(Experiment e) {
  switch (e) {
    case Experiment::kTrajectory: return "trajectory";
    case Experiment::kInterference: return "interference";
    case Experiment::kComparison: return "comparison";
    case Experiment::kRepeatability: return "repeatability";
    case Experiment::kPrecision: return "precision";
  }
  return "?";
}

bool ParseExperiment(const std::string& name, Experiment* e) {
  for (Experiment x : {Experiment::kTrajectory, Experiment::kInterference, Experiment::kComparison,
                       Experiment::kRepeatability, Experiment::kPrecision}) {
    if (name == ToString(x)) {
      *e = x;
      return true;
    }
  }
  return false;
}

int DefaultTrials(Experiment e) {
  switch (e) {
    case Experiment::kComparison: return 3;
    case Experiment::kRepeatability: return 30;
    case Experiment::kPrecision: return 200;
    default: return 1;
  }
}

std::vector<double> ComparisonBearingsDeg() {
  // 180 deg is the entry axis (the station faces -x of the mother); locations 5 and 6 are
  // the nearest to it, where the entry already faces the child.
  std::vector<double> out;
  for (int i = 0; i < 10; ++i) out.push_back(180.0 - 63.0 + 14.0 * i);
  return out;
}

std::vector<double> RepeatabilityGradesM() {
  std::vector<double> out;
  for (int i = 0; i < kRepeatabilityPaperGrades; ++i) out.push_back(0.5 + 0.3 * i);
  // To the millimetre, as a user would write it (3.9, not 3.9000000000000004).
  out.push_back(std::round(kRepeatabilityRangeFactor * out.back() * 1000.0) / 1000.0);
  return out;
}

double RepeatabilityRoomMovedOutM(int grade_index) {
  const std::vector<double> grades = RepeatabilityGradesM();
  if (grade_index < kRepeatabilityPaperGrades || grade_index >= static_cast<int>(grades.size())) {
    return 0.0;
  }
  // To the millimetre: the same value as `mdock simulate --room-moved-out 1.3` takes.
  return std::round((grades[grade_index] - grades[kRepeatabilityPaperGrades - 1]) * 1000.0) /
         1000.0;
}

sim::WorldConfig TrialWorld(const sim::WorldConfig& config, const TrialSpec& trial) {
  return trial.room_moved_out_m > 0.0 ? sim::WithRoomMovedOut(config, trial.room_moved_out_m)
                                      : config;
}

std::vector<TrialSpec> PlanExperiment(const sim::WorldConfig& config, const PlanOptions& options) {
  const int n = options.trials > 0 ? options.trials : DefaultTrials(options.experiment);
  std::vector<TrialSpec> out;
  auto add = [&](int group, double group_value, const sim::Pose2& start,
                 control::DockingMode mode) {
    TrialSpec t;
    t.index = static_cast<int>(out.size());
    t.seed = util::MixSeed(options.seed, kRunStream + static_cast<std::uint64_t>(t.index));
    t.group = group;
    t.group_value = group_value;
    t.options.mode = mode;
    t.options.child_start_M = start;
    t.options.seed = t.seed;
    t.options.profile = options.profile;
    out.push_back(t);
    return &out.back();
  };
  auto random_for = [&](int index) {
    return util::Random(
        util::MixSeed(options.seed, kStartStream + static_cast<std::uint64_t>(index)));
  };
  switch (options.experiment) {
    case Experiment::kTrajectory:
      // Experiment I: facing away from the mother, 1.7 m from the station.
      for (int i = 0; i < n; ++i) {
        add(0, 0.0, {-1.6, 0.6, 160.0 * kDeg}, control::DockingMode::kCoordinated)->record = i == 0;
      }
      break;
    case Experiment::kInterference:
      // Experiment II: mid-approach the child is put down elsewhere, its back to the benchmark.
      for (int i = 0; i < n; ++i) {
        TrialSpec* t = add(0, 0.0, {-2.41, 0.88, -90.0 * kDeg}, control::DockingMode::kCoordinated);
        t->record = i == 0;
        t->options.interferences.push_back({4.5, {-1.63, -0.45, -160.0 * kDeg}});
      }
      break;
    case Experiment::kComparison: {
      const std::vector<double> bearings = ComparisonBearingsDeg();
      for (std::size_t loc = 0; loc < bearings.size(); ++loc) {
        for (control::DockingMode mode :
             {control::DockingMode::kCoordinated, control::DockingMode::kIndependent}) {
          for (int k = 0; k < n; ++k) {
            // The child faces the mother, as placed by hand.
            const double b = bearings[loc] * kDeg;
            TrialSpec* t =
                add(static_cast<int>(loc), static_cast<double>(loc + 1),
                    sim::StartAroundMother(config, kComparisonDistanceM, b, b + kPi), mode);
            t->record = loc == 0 && k == 0;
          }
        }
      }
      break;
    }
    case Experiment::kRepeatability: {
      // The grades in order, so that the paper's keep their trials' indices and seeds.
      const std::vector<double> grades = RepeatabilityGradesM();
      for (std::size_t g = 0; g < grades.size(); ++g) {
        const double moved_out_m = RepeatabilityRoomMovedOutM(static_cast<int>(g));
        for (int k = 0; k < n; ++k) {
          util::Random r = random_for(static_cast<int>(out.size()));
          const double bearing = r.Uniform(-kPi, kPi);
          const double heading = r.Uniform(-kPi, kPi);
          add(static_cast<int>(g), grades[g],
              sim::StartAroundMother(config, grades[g], bearing, heading),
              control::DockingMode::kCoordinated)
              ->room_moved_out_m = moved_out_m;
        }
      }
      break;
    }
    case Experiment::kPrecision:
      for (int k = 0; k < n; ++k) {
        util::Random r = random_for(k);
        const double distance = r.Uniform(0.5, 2.6);
        const double bearing = r.Uniform(-kPi, kPi);
        const double heading = r.Uniform(-kPi, kPi);
        add(0, 0.0, sim::StartAroundMother(config, distance, bearing, heading),
            control::DockingMode::kCoordinated);
      }
      break;
  }
  return out;
}

}  // namespace mdock::experiments
