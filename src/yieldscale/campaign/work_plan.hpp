// The work of one run: what is missing from the database, cut into packing tasks. A task is one
// (L, trial) packing (prepared, or read back from the store) and then every pending Sigma from it,
// so each packing is prepared once. Every trial is deterministic given its parameters and its
// packing, so the order in which tasks run (threads, MPI ranks, reruns) never changes a result.
// The plan is lazy: a task is made when a runner asks for slot i, so planning takes memory for
// what the database holds, never for the grid (a grid of 1e9 trials plans in O(rows)).
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/protocol/checkpoint.hpp"

namespace ys::campaign {

struct PackingTask {
  int L = 0;
  int trial = 0;
  std::vector<double> sigmas;  // pending, in campaign-file order
  bool stored = false;         // the packing is in the database already
};

// Slots in order: largest L first (the longest tasks start first, which balances the pool), then
// by trial.
class WorkPlan {
 public:
  WorkPlan(const CampaignSpec& spec, std::set<TrialKey> done,
           std::set<std::pair<int, int>> packings);
  std::size_t slots() const { return sizes_.size() * static_cast<std::size_t>(trials_); }
  // The task of slot i, or nothing when every trial of it is stored.
  std::optional<PackingTask> task(std::size_t i) const;
  long pending() const { return pending_; }  // trials of the grid not stored

 private:
  std::vector<int> sizes_;
  std::vector<double> sigmas_;
  int trials_ = 0;
  std::set<TrialKey> done_;
  std::set<std::pair<int, int>> packings_;
  long pending_ = 0;
};

// Checkpoint keys: sigma = NaN for the preparation of the (L, trial) packing.
struct TaskSinks {
  std::function<void(int L, int trial, const std::vector<std::uint8_t>& blob,
                     const nlohmann::json& prep)>
      packing;  // called once if the task prepared it
  std::function<void(const protocol::TrialResult& result)> result;  // once per Sigma
  // Optional: the running stage's state every checkpoint_every_s, and the stored one to resume.
  std::function<void(int L, double sigma, int trial, const protocol::Checkpoint&)> checkpoint;
  std::function<std::optional<protocol::Checkpoint>(int L, double sigma, int trial)> resume;
  double checkpoint_every_s = 0.0;
};

// Runs one task single-threaded; `stored` is the packing read back from the store (or null).
void execute_task(const CampaignSpec& spec, const PackingTask& task,
                  const protocol::Packing* stored, const TaskSinks& sinks);

}  // namespace ys::campaign
