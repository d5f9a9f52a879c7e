// Loading a world file with many clutter boxes: read, parsed (libyaml), checked and turned
// into the world, as every command that takes --config does. Target: 20,000 boxes (a 2.3 MB
// file) under 1 s. The default world (9 boxes) is the baseline of the same run.
//
//   build/bench/mdock_bench --benchmark_filter=LoadWorldFile
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "mdock/sim/world_config.hpp"

#ifndef MDOCK_SOURCE_DIR
#error "MDOCK_SOURCE_DIR must name the source tree (config/world.yaml)"
#endif

namespace mdock::bench {
namespace {

// config/world.yaml with its clutter replaced by `boxes` small boxes along the room's walls,
// placed by a fixed rule (no randomness: the same text every run).
std::string WorldWithClutter(int boxes) {
  std::ifstream in(MDOCK_SOURCE_DIR "/config/world.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (boxes < 0) return text;
  const std::size_t from = text.find("    clutter:");
  const std::size_t to = text.find("simulation:", from);
  if (from == std::string::npos || to == std::string::npos) return {};
  std::string clutter = "    clutter:\n";
  char row[200];
  for (int i = 0; i < boxes; ++i) {
    const double x_m = -3.8 + 7.6 * ((i * 7919) % 10007) / 10007.0;
    const double y_m = (i % 2 ? 1.0 : -1.0) * (3.4 + 0.4 * ((i * 104729) % 1009) / 1009.0);
    std::snprintf(row, sizeof row,
                  "      - {x_m: %.3f, y_m: %.3f, yaw_deg: %d, length_m: 0.05, width_m: 0.05, "
                  "height_m: 0.3, colour: [%d, %d, %d]}\n",
                  x_m, y_m, i % 180 - 90, i % 256, (i * 7) % 256, (i * 13) % 256);
    clutter += row;
  }
  return text.substr(0, from) + clutter + text.substr(to);
}

void BM_LoadWorldFile(benchmark::State& state) {
  const int boxes = static_cast<int>(state.range(0));
  const std::string text = WorldWithClutter(boxes);
  if (text.empty()) {
    state.SkipWithError("config/world.yaml has no clutter section");
    return;
  }
  std::size_t loaded = 0;
  for (auto _ : state) {
    const sim::WorldConfig c =
        sim::ParseWorldConfig(text, "bench_world.yaml", MDOCK_SOURCE_DIR "/config");
    loaded = c.world.room.clutter.size();
    benchmark::DoNotOptimize(loaded);
  }
  if (boxes >= 0 && loaded != static_cast<std::size_t>(boxes)) {
    state.SkipWithError("the world did not load every box");
  }
  state.counters["boxes"] = static_cast<double>(loaded);
  state.counters["bytes"] = static_cast<double>(text.size());
  state.counters["boxes/s"] = benchmark::Counter(static_cast<double>(loaded),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
// -1: the default world as shipped (9 boxes): the baseline.
BENCHMARK(BM_LoadWorldFile)->Arg(-1)->Arg(1000)->Arg(20000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mdock::bench
