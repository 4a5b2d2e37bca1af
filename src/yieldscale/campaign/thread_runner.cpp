#include "yieldscale/campaign/thread_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace ys::campaign {

PoolCounts run_threads(const CampaignSpec& spec, Store& store, const WorkPlan& plan, int jobs,
                       ProgressMeter& progress) {
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n_threads = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<long>(plan.pending(), 0)));
  // Guards store, progress, counts, error; the progress meter's, so that an interrupt
  // (campaign/interrupt.hpp) reports exactly what is stored.
  std::mutex& mu = progress.store_mutex();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  PoolCounts counts;

  TaskSinks sinks{
      [&](int L, int trial, const std::vector<std::uint8_t>& blob, const nlohmann::json& prep) {
        const std::lock_guard lock(mu);
        store.put_packing(L, trial, blob, prep);
        ++counts.prepared;
      },
      [&](const protocol::TrialResult& result) {
        const TrialRow row = trial_row(result);
        const std::lock_guard lock(mu);
        store.put(row);
        progress.add(row.key.L, row.key.sigma, row.status);
      },
      [&](int L, double sigma, int trial, const protocol::Checkpoint& c) {
        const std::lock_guard lock(mu);
        store.put_checkpoint(L, sigma, trial, c);
        ++counts.checkpoints;
      },
      [&](int L, double sigma, int trial) {
        const std::lock_guard lock(mu);
        auto c = store.load_checkpoint(L, sigma, trial);
        if (c) ++counts.resumed;
        return c;
      },
      spec.checkpoint_every_s};

  auto worker = [&] {
    try {
      for (std::size_t i; !stop && (i = next++) < plan.slots();) {
        const std::optional<PackingTask> slot = plan.task(i);
        if (!slot) continue;  // every trial of this (L, trial) is stored
        const PackingTask& task = *slot;
        std::optional<protocol::Packing> stored;
        if (task.stored) {  // a damaged packing reads as none: prepared again (load_packing)
          const std::lock_guard lock(mu);
          stored = store.load_packing(task.L, task.trial);
          if (stored) ++counts.reused;
        }
        execute_task(spec, task, stored ? &*stored : nullptr, sinks);
      }
    } catch (...) {
      const std::lock_guard lock(mu);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < n_threads; ++t) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return counts;
}

}  // namespace ys::campaign
