#include "yieldscale/campaign/run_campaign.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "yieldscale/campaign/cost_model.hpp"
#include "yieldscale/campaign/interrupt.hpp"
#include "yieldscale/campaign/progress.hpp"
#include "yieldscale/campaign/thread_runner.hpp"
#include "yieldscale/campaign/work_plan.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/memory_estimate.hpp"
#ifdef YS_HAVE_MPI
#include "yieldscale/campaign/mpi_runner.hpp"
#endif

namespace ys::campaign {

std::unique_ptr<Store> open_for_run(const CampaignSpec& spec) {
  if (!std::filesystem::exists(spec.db_path)) {
    auto store = Store::create(spec.db_path, spec.config(), spec.name);
    store->claim_runner_lease();
    store->set_meta("grid", spec.grid().dump());
    return store;
  }
  Store::require_writable(spec.db_path);  // before reading: a read-only store is named as such
  {
    const auto ro = Store::open(spec.db_path, true);
    const std::string diff = config_difference(ro->config(), spec.config());
    if (!diff.empty())
      throw io::ConfigError(fmt::format(
          "{}: refusing to change the physics of campaign database '{}': {} (a new physics "
          "needs a new database: set key 'db')",
          spec.source, spec.db_path, diff));
    const std::string version = ro->meta("code_version");
    if (version != protocol::version_string())
      std::cerr << fmt::format(
          "warning: {} was started by {}, this is {}; results are bitwise "
          "reproducible only within one build\n",
          spec.db_path, version, protocol::version_string());
  }
  auto store = Store::open(spec.db_path, false);  // quick_check, read-only refused
  store->claim_runner_lease();
  store->set_meta("grid", spec.grid().dump());
  return store;
}

std::string summary_line(const RunSummary& s) {
  const double per_hour = s.wall_s > 0.0 ? 3600.0 * static_cast<double>(s.ran) / s.wall_s : 0.0;
  const double store_ms = s.ran > 0 ? 1e3 * s.store_s / static_cast<double>(s.ran) : 0.0;
  std::string line = fmt::format(
      "campaign: ran {} trials ({} packings prepared, {} reused) in {:.2f} s, "
      "{:.0f} trials/hour, store {:.3f} ms/trial; {}/{} trials stored",
      s.ran, s.prepared, s.reused, s.wall_s, per_hour, store_ms, s.stored_before + s.ran, s.total);
  if (s.checkpoints > 0 || s.resumed > 0)
    line += fmt::format("; {} checkpoints written ({:.3f} s), {} stages resumed", s.checkpoints,
                        s.checkpoint_s, s.resumed);
  return line;
}

void set_predicted_cost(ProgressMeter& progress, const CampaignSpec& spec, const Store& store) {
  // Calibrated on this store's own trials (the built-in model until there are some).
  auto model = std::make_shared<const CostModel>(store_cost_samples(store), spec.base.gamma_max,
                                                 spec.base.dt_frac);
  const auto done = store.done_trials();
  double pending = 0.0;
  for (int L : spec.sizes)
    for (double sigma : spec.sigmas) {
      long missing = spec.trials;
      for (int t = 0; t < spec.trials; ++t) missing -= done.count({L, sigma, t}) ? 1 : 0;
      pending +=
          static_cast<double>(missing) * model->trial_seconds(spec.trial_params(L, sigma, 0));
    }
  progress.set_cost(
      [model, spec](int L, double sigma) {
        return model->trial_seconds(spec.trial_params(L, sigma, 0));
      },
      pending);
}

RunSummary run_campaign(const std::string& campaign_file, const RunOptions& opts) {
  const CampaignSpec spec = load_campaign(campaign_file);  // every input error before any DB
#ifdef YS_HAVE_MPI
  if (mpi_launched()) return run_mpi(spec, opts);
#endif
  const auto t0 = std::chrono::steady_clock::now();
  {  // every thread holds one trial: the largest L times the threads must fit
    const int jobs = opts.jobs > 0
                         ? opts.jobs
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int L_max = *std::max_element(spec.sizes.begin(), spec.sizes.end());
    const long slots = static_cast<long>(spec.sizes.size()) * spec.trials;
    io::check_memory(spec.trial_params(L_max, spec.sigmas.front(), 0), spec.source,
                     static_cast<int>(std::min<long>(jobs, slots)));
  }
  // Ctrl-C or SIGTERM from here on: say what is stored and how to go on, exit 130 / 143. Made
  // before the store opens, so that the lease's thread and the workers inherit the blocked mask;
  // the meter is declared first, so it outlives the handler.
  std::optional<ProgressMeter> meter;
  std::atomic<bool> counting{false};
  std::optional<InterruptExit> on_interrupt;
  if (opts.exit_on_interrupt)
    on_interrupt.emplace([&](const char* sig) {
      if (!counting) return fmt::format("campaign: interrupted by {} before any trial ran", sig);
      meter->break_line();
      return fmt::format(
          "campaign: interrupted by {}: {} of {} trials stored in {} (a trial in flight is "
          "lost, or continues from its last checkpoint); rerun the same command to resume",
          sig, meter->stored(), meter->total(), spec.db_path);
    });
  const auto store = open_for_run(spec);
  const WorkPlan plan(spec, store->done_trials(), store->stored_packings());
  RunSummary s;
  s.total = spec.total_trials();
  s.stored_before = s.total - plan.pending();
  ProgressMeter& progress = meter.emplace(s.stored_before, s.total, opts.progress);
  if (on_interrupt) on_interrupt->set_lock(&progress.store_mutex());
  counting = true;
  set_predicted_cost(progress, spec, *store);
  const PoolCounts c = run_threads(spec, *store, plan, opts.jobs, progress);
  if (s.ran = progress.ran(); s.ran > 0) progress.finish();
  s.prepared = c.prepared;
  s.reused = c.reused;
  s.resumed = c.resumed;
  s.checkpoints = c.checkpoints;
  s.checkpoint_s = store->checkpoint_seconds();
  s.store_s = store->write_seconds();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << summary_line(s) << "\n";
  return s;
}

}  // namespace ys::campaign
