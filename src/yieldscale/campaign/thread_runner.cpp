#include "yieldscale/campaign/thread_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace ys::campaign {

PoolCounts run_threads(const CampaignSpec& spec, Store& store,
                       const std::vector<PackingTask>& tasks, int jobs, ProgressMeter& progress) {
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n_threads = std::min<int>(jobs, static_cast<int>(tasks.size()));
  std::mutex mu;  // guards store, progress, counts, error
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  PoolCounts counts;

  const TaskSinks sinks{
      [&](int L, int trial, const std::vector<std::uint8_t>& blob, const nlohmann::json& prep) {
        const std::lock_guard lock(mu);
        store.put_packing(L, trial, blob, prep);
        ++counts.prepared;
      },
      [&](const nlohmann::json& result) {
        const std::lock_guard lock(mu);
        store.put_result(result);
        progress.add(result.at("status").get<std::string>());
      }};

  auto worker = [&] {
    try {
      for (std::size_t i; !stop && (i = next++) < tasks.size();) {
        const PackingTask& task = tasks[i];
        std::optional<protocol::Packing> stored;
        if (task.stored) {
          const std::lock_guard lock(mu);
          stored = store.load_packing(task.L, task.trial);
          ++counts.reused;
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
