// The paper's section 4 experiments as lists of independent trials, each with its own seed
// derived from the experiment's seed and the trial's index, so that results depend neither
// on how many threads run them nor on how they are split into shards.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/sim/docking_run.hpp"

namespace mdock::experiments {

enum class Experiment { kTrajectory, kInterference, kComparison, kRepeatability, kPrecision };
const char* ToString(Experiment e);
// False for an unknown name.
bool ParseExperiment(const std::string& name, Experiment* e);

struct PlanOptions {
  Experiment experiment = Experiment::kRepeatability;
  int trials = 0;  // per grade / location and mode / in all; 0: the default
  std::uint64_t seed = 1;
  std::string profile = "realistic";
};

// The default trial count of an experiment (30 per grade, 3 per location and mode, 200
// for precision, 1 for the single-run experiments).
int DefaultTrials(Experiment e);

struct TrialSpec {
  int index = 0;
  std::uint64_t seed = 0;    // the run's seed
  int group = 0;             // grade or location index (0-based); 0 otherwise
  double group_value = 0.0;  // the grade's distance (m) or the location's number
  bool record = false;       // keep the run's records (trajectory plots)
  // The trial runs in the world with its room moved out this far (sim::WithRoomMovedOut);
  // 0: the configured world.
  double room_moved_out_m = 0.0;
  sim::RunOptions options;
};

// The world a trial runs in: config itself, or its room moved out (TrialSpec).
sim::WorldConfig TrialWorld(const sim::WorldConfig& config, const TrialSpec& trial);

// Every trial of the experiment, in index order.
std::vector<TrialSpec> PlanExperiment(const sim::WorldConfig& config, const PlanOptions& options);

// Experiment III's departure locations: number 1..10 spread around the station's side,
// bearings around the mother (deg, her frame) from one side of the entry axis to the other.
std::vector<double> ComparisonBearingsDeg();
inline constexpr double kComparisonDistanceM = 1.2;

// The repeatability grades: the paper's 8 (0.5, 0.8, ..., 2.6 m), then the range grade at
// kRepeatabilityRangeFactor times the farthest of them (3.9 m, issue 13).
std::vector<double> RepeatabilityGradesM();
inline constexpr int kRepeatabilityPaperGrades = 8;
inline constexpr double kRepeatabilityRangeFactor = 1.5;
// How far the room is moved out (sim::WithRoomMovedOut) for the grade of this index: 0 for
// the paper's grades, which run in the configured room; the range grade's distance less
// the farthest paper grade's (1.3 m), so that its starts have the walls and the clutter as
// near as the 2.6 m grade's have them (the default room, [-4, 4]^2 m, cannot hold a child
// 3.9 m from the mother at most bearings, none behind her).
double RepeatabilityRoomMovedOutM(int grade_index);

}  // namespace mdock::experiments
