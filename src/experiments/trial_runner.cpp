#include "mdock/experiments/trial_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "mdock/sim/run_outputs.hpp"

namespace mdock::experiments {

std::vector<TrialRow> RunTrials(const sim::WorldConfig& config,
                                const control::Calibration& calibration, Experiment experiment,
                                const std::vector<TrialSpec>& trials,
                                const RunnerOptions& options) {
  std::vector<const TrialSpec*> mine;
  for (const TrialSpec& t : trials) {
    if (t.index % options.shard_count == options.shard_index) mine.push_back(&t);
  }
  // The worlds the trials run in (TrialWorld), each built once: the configured one, and
  // one for each room moved out.
  std::map<double, sim::WorldConfig> moved_out;
  for (const TrialSpec* t : mine) {
    if (t->room_moved_out_m > 0.0 && !moved_out.count(t->room_moved_out_m)) {
      moved_out.emplace(t->room_moved_out_m, TrialWorld(config, *t));
    }
  }
  auto world_of = [&](const TrialSpec& t) -> const sim::WorldConfig& {
    return t.room_moved_out_m > 0.0 ? moved_out.at(t.room_moved_out_m) : config;
  };
  std::vector<TrialRow> rows(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // progress and the first error
  RunProgress progress;
  progress.total = static_cast<int>(mine.size());
  std::exception_ptr error;
  const auto start = std::chrono::steady_clock::now();

  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= mine.size()) return;
      const TrialSpec& t = *mine[i];
      try {
        sim::RunRecord record;
        const sim::WorldConfig& world = world_of(t);
        const sim::RunSummary s =
            sim::RunDocking(world, calibration, t.options, t.record ? &record : nullptr);
        if (t.record && !options.records_dir.empty()) {
          sim::WriteRunOutputs(options.records_dir + "/runs/" + std::to_string(t.index), world,
                               t.options, s, record);
        }
        rows[i] = MakeRow(experiment, t, s);
        std::lock_guard<std::mutex> lock(mutex);
        ++progress.done;
        progress.successes += s.success ? 1 : 0;
        progress.elapsed_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (options.on_progress) options.on_progress(progress);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = mine.size();
        return;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(mine.size())));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return rows;
}

}  // namespace mdock::experiments
