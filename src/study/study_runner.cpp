#include "study/study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/error.hpp"
#include "sim/simulator.hpp"

namespace uavca {

void run_study(std::span<const RunKey> runs, const StudySpec& spec, const Preset& preset,
               const PlannerFactories& planners, int jobs, const StudyCallbacks& callbacks) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto factory_of = [&](const std::string& name) -> const PlannerFactory& {
    for (const auto& [n, f] : planners) {
      if (n == name) return f;
    }
    throw std::logic_error("run_study: no factory for planner '" + name + "'");
  };

  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable wake;
  std::vector<RunRecord> finished;
  std::size_t workers_left = std::size_t(std::max(1, jobs));
  std::exception_ptr failure;

  const auto work = [&] {
    try {
      for (std::size_t i = next++; i < runs.size(); i = next++) {
        const RunKey& key = runs[i];
        const auto run_started = Clock::now();
        RunRecord record{key, scenario_seed_of(spec, key), {}};
        const Scenario scenario = scenario_of(spec, preset, key);
        const bool traced = bool(callbacks.inspect_traced_run);
        RunOutput flown =
            simulate(scenario, preset, factory_of(key.planner), {key.planner, traced});
        if (traced) callbacks.inspect_traced_run(key, scenario, flown);
        record.metrics = std::move(flown.metrics);
        record.cost_s = std::chrono::duration<double>(Clock::now() - run_started).count();
        const std::lock_guard lock(mutex);
        finished.push_back(std::move(record));
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      next = runs.size();  // the others stop at their next run
    }
    const std::lock_guard lock(mutex);
    --workers_left;
    wake.notify_all();
  };

  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(work);

  std::size_t done = 0;
  const auto period = std::chrono::duration<double>(callbacks.batch_period_s);
  try {
    for (bool running = true; running;) {
      std::vector<RunRecord> batch;
      {
        std::unique_lock lock(mutex);
        wake.wait_for(lock, period, [&] { return workers_left == 0; });
        batch.swap(finished);
        running = workers_left > 0;
      }
      done += batch.size();
      if (!batch.empty() && callbacks.on_batch) callbacks.on_batch(std::move(batch));
      if (callbacks.on_progress) {
        callbacks.on_progress(
            {done, runs.size(), std::chrono::duration<double>(Clock::now() - started).count()});
      }
    }
  } catch (...) {
    // The store failed: stop the workers before the error leaves.
    next = runs.size();
    for (auto& t : pool) t.join();
    throw;
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace uavca
