// A whole docking in the simulator, rendering and extraction included: one iteration is one
// run of mdock::sim::RunDocking (coordinated, realistic profile, experiment I's start).
// Target: >= 50x real time on one core.
//
//   build/bench/mdock_bench --benchmark_filter=WholeDocking
#include <benchmark/benchmark.h>

#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/team_run.hpp"

namespace mdock::bench {
namespace {

void BM_WholeDocking(benchmark::State& state, const char* profile) {
  const sim::WorldConfig config = sim::WorldConfig::Defaults();
  const control::Calibration calibration = sim::CalibrateInSimulation(config).calibration;
  sim::RunOptions options;
  options.child_start_M = {-1.6, 0.6, 160.0 * 3.14159265358979323846 / 180.0};
  options.profile = profile;
  double simulated_s = 0.0;
  int docked = 0, runs = 0;
  for (auto _ : state) {
    const sim::RunSummary s = sim::RunDocking(config, calibration, options);
    simulated_s += s.time_s;
    docked += s.success ? 1 : 0;
    ++runs;
    benchmark::DoNotOptimize(s);
  }
  // Simulated seconds per second of CPU time of the loop: the realtime factor.
  state.counters["x_realtime"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = simulated_s / runs;
  state.counters["docked"] = static_cast<double>(docked) / runs;
}
BENCHMARK_CAPTURE(BM_WholeDocking, realistic, "realistic")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_WholeDocking, ideal, "ideal")->Unit(benchmark::kMillisecond)->MinTime(2.0);

// A whole 3-child retrieve (sim::RunTeam, realistic, mdock team --children 3 --seed 1's
// starts): three cameras rendered and three detectors every step. Target: >= 30x real time
// on one core. The baseline in the same run is the single docking above: per child-second
// the team should cost about what one docking does.
void BM_WholeTeamMission(benchmark::State& state) {
  const sim::WorldConfig config = sim::WorldConfig::Defaults();
  const control::Calibration calibration = sim::CalibrateInSimulation(config).calibration;
  sim::TeamOptions options;
  options.children = sim::RandomTeamStarts(config, 3, 1, 0.3, 2.0);
  options.mission.retrieve_mask = 0b111u;
  double simulated_s = 0.0;
  int done = 0, runs = 0;
  for (auto _ : state) {
    const sim::TeamSummary s = sim::RunTeam(config, calibration, options);
    simulated_s += s.time_s;
    done += s.success ? 1 : 0;
    ++runs;
    benchmark::DoNotOptimize(s);
  }
  state.counters["x_realtime"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = simulated_s / runs;
  state.counters["done"] = static_cast<double>(done) / runs;
}
BENCHMARK(BM_WholeTeamMission)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace mdock::bench
