// The work of one run: what is missing from the database, cut into packing tasks. A task is one
// (L, trial) packing (prepared, or read back from the store) and then every pending Sigma from it,
// so each packing is prepared once. Every trial is deterministic given its parameters and its
// packing, so the order in which tasks run (threads, MPI ranks, reruns) never changes a result.
#pragma once
#include <cstdint>
#include <functional>
#include <set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"

namespace ys::campaign {

struct PackingTask {
  int L = 0;
  int trial = 0;
  std::vector<double> sigmas;  // pending, in campaign-file order
  bool stored = false;         // the packing is in the database already
};

// Largest L first (the longest tasks start first, which balances the pool), then by trial.
std::vector<PackingTask> plan_work(const CampaignSpec& spec, const std::set<TrialKey>& done,
                                   const std::set<std::pair<int, int>>& packings);
long pending_trials(const std::vector<PackingTask>& tasks);

struct TaskSinks {
  std::function<void(int L, int trial, const std::vector<std::uint8_t>& blob,
                     const nlohmann::json& prep)>
      packing;                                            // called once if the task prepared it
  std::function<void(const nlohmann::json& result)> result;  // once per Sigma, to_json(TrialResult)
};

// Runs one task single-threaded; `stored` is the packing read back from the store (or null).
void execute_task(const CampaignSpec& spec, const PackingTask& task,
                  const protocol::Packing* stored, const TaskSinks& sinks);

}  // namespace ys::campaign
