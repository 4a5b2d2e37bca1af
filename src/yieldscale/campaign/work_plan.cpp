#include "yieldscale/campaign/work_plan.hpp"

#include <algorithm>

#include "yieldscale/campaign/packing_blob.hpp"

namespace ys::campaign {

WorkPlan::WorkPlan(const CampaignSpec& spec, std::set<TrialKey> done,
                   std::set<std::pair<int, int>> packings)
    : sizes_(spec.sizes),
      sigmas_(spec.sigmas),
      trials_(spec.trials),
      done_(std::move(done)),
      packings_(std::move(packings)) {
  std::sort(sizes_.rbegin(), sizes_.rend());
  long stored = 0;  // rows of the database that belong to this grid
  for (const auto& k : done_)
    if (k.trial < trials_ && std::count(sizes_.begin(), sizes_.end(), k.L) &&
        std::count(sigmas_.begin(), sigmas_.end(), k.sigma))
      ++stored;
  pending_ = spec.total_trials() - stored;
}

std::optional<PackingTask> WorkPlan::task(std::size_t i) const {
  if (i >= slots()) return std::nullopt;
  const int L = sizes_[i / static_cast<std::size_t>(trials_)];
  const int t = static_cast<int>(i % static_cast<std::size_t>(trials_));
  PackingTask task{L, t, {}, packings_.count({L, t}) > 0};
  for (double s : sigmas_)
    if (!done_.count({L, s, t})) task.sigmas.push_back(s);
  if (task.sigmas.empty()) return std::nullopt;
  return task;
}

namespace {

// Trial options for one stage of a task: checkpoints to the sink, resume from the stored one.
protocol::TrialOptions stage_options(const TaskSinks& sinks, int L, double sigma, int trial,
                                     std::optional<protocol::Checkpoint>& resume) {
  protocol::TrialOptions opt;
  if (sinks.checkpoint && sinks.checkpoint_every_s > 0.0) {
    opt.checkpoint = [&sinks, L, sigma, trial](const protocol::Checkpoint& c) {
      sinks.checkpoint(L, sigma, trial, c);
    };
    opt.checkpoint_every_s = sinks.checkpoint_every_s;
  }
  if (sinks.resume) resume = sinks.resume(L, sigma, trial);
  if (resume) opt.resume = &*resume;
  return opt;
}

}  // namespace

void execute_task(const CampaignSpec& spec, const PackingTask& task,
                  const protocol::Packing* stored, const TaskSinks& sinks) {
  protocol::Packing fresh;
  if (!stored) {
    // prepare() ignores Sigma: the packing depends on (seed, dim, L, trial) and the physics only.
    std::optional<protocol::Checkpoint> resume;
    const auto opt = stage_options(sinks, task.L, std::nan(""), task.trial, resume);
    fresh = protocol::prepare(spec.trial_params(task.L, task.sigmas.front(), task.trial), opt);
    sinks.packing(task.L, task.trial, encode_packing(fresh), protocol::to_json(fresh.prep));
  }
  const protocol::Packing& k = stored ? *stored : fresh;
  for (double s : task.sigmas) {
    std::optional<protocol::Checkpoint> resume;
    const auto opt = stage_options(sinks, task.L, s, task.trial, resume);
    sinks.result(protocol::shear(spec.trial_params(task.L, s, task.trial), k, opt));
  }
}

}  // namespace ys::campaign
