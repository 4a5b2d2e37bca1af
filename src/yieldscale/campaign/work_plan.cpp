#include "yieldscale/campaign/work_plan.hpp"

#include <algorithm>

#include "yieldscale/campaign/packing_blob.hpp"

namespace ys::campaign {

std::vector<PackingTask> plan_work(const CampaignSpec& spec, const std::set<TrialKey>& done,
                                   const std::set<std::pair<int, int>>& packings) {
  std::vector<int> sizes = spec.sizes;
  std::sort(sizes.rbegin(), sizes.rend());
  std::vector<PackingTask> tasks;
  for (int L : sizes)
    for (int t = 0; t < spec.trials; ++t) {
      PackingTask task{L, t, {}, packings.count({L, t}) > 0};
      for (double s : spec.sigmas)
        if (!done.count({L, s, t})) task.sigmas.push_back(s);
      if (!task.sigmas.empty()) tasks.push_back(std::move(task));
    }
  return tasks;
}

long pending_trials(const std::vector<PackingTask>& tasks) {
  long n = 0;
  for (const auto& t : tasks) n += static_cast<long>(t.sigmas.size());
  return n;
}

void execute_task(const CampaignSpec& spec, const PackingTask& task,
                  const protocol::Packing* stored, const TaskSinks& sinks) {
  protocol::Packing fresh;
  if (!stored) {
    // prepare() ignores Sigma: the packing depends on (seed, dim, L, trial) and the physics only.
    fresh = protocol::prepare(spec.trial_params(task.L, task.sigmas.front(), task.trial));
    sinks.packing(task.L, task.trial, encode_packing(fresh), protocol::to_json(fresh.prep));
  }
  const protocol::Packing& k = stored ? *stored : fresh;
  for (double s : task.sigmas)
    sinks.result(protocol::to_json(protocol::shear(spec.trial_params(task.L, s, task.trial), k)));
}

}  // namespace ys::campaign
