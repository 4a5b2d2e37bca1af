// yieldscale campaign estimate campaign.toml [--jobs N] [--from DB_OR_DUMP ...]: the predicted
// CPU time of the trials a `campaign run` would still run, per size and in all, and the wall time
// on N workers (campaign/cost_model.hpp). Nothing is run or written.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/cost_model.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {

int estimate_command(const std::vector<std::string>& args) {
  std::string file;
  std::vector<std::string> from;
  int jobs = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--jobs" || a == "--from") {
      if (i + 1 >= args.size())
        throw io::ConfigError(fmt::format("command line: '{}' needs a value", a));
      const std::string v = args[++i];
      if (a == "--from") {
        from.push_back(v);
        continue;
      }
      std::size_t used = 0;
      try {
        jobs = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != v.size() || jobs < 1 || jobs > 1000000)
        throw io::ConfigError(fmt::format(
            "command line: --jobs '{}' is not allowed (allowed: integer, 1 <= jobs <= 1000000)",
            v));
    } else if (a.rfind("--", 0) == 0) {
      throw io::ConfigError(
          fmt::format("command line: 'campaign estimate' has no option '{}' "
                      "(allowed: --jobs N, --from DB_OR_DUMP)",
                      a));
    } else if (file.empty()) {
      file = a;
    } else {
      throw io::ConfigError(fmt::format("command line: unexpected argument '{}'", a));
    }
  }
  if (file.empty())
    throw io::ConfigError("command line: 'campaign estimate' needs a campaign file");
  const campaign::CampaignSpec spec = campaign::load_campaign(file);
  // Calibration: the given stores or dumps, and this campaign's own database when it exists.
  std::vector<campaign::CostSample> samples;
  std::set<campaign::TrialKey> done;
  std::set<std::pair<int, int>> packings;
  if (std::filesystem::exists(spec.db_path)) {
    const auto store = campaign::Store::open(spec.db_path, true);
    done = store->done_trials();
    packings = store->stored_packings();
    from.push_back(spec.db_path);
  }
  for (const auto& f : from) {
    auto s = campaign::load_cost_samples(f);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  // The same trial read twice (the campaign's own store and a dump of it, or two overlapping
  // dumps) counts once: equal in every field is the same stored result.
  const auto fields = [](const campaign::CostSample& c) {
    return std::tie(c.geometry, c.dim, c.L, c.sigma, c.gamma, c.gamma_max, c.censored, c.particles,
                    c.prep_steps, c.shear_steps, c.cpu_s, c.dt_frac);
  };
  std::sort(samples.begin(), samples.end(),
            [&](const auto& a, const auto& b) { return fields(a) < fields(b); });
  samples.erase(std::unique(samples.begin(), samples.end(),
                            [&](const auto& a, const auto& b) { return fields(a) == fields(b); }),
                samples.end());
  const campaign::CostModel model(samples, spec.base.gamma_max, spec.base.dt_frac);
  // Per size, from the grid and the stored rows (never trial by trial: a grid may hold 1e9).
  std::map<int, std::pair<long, double>> by_L;  // pending trials, CPU seconds
  double total = 0.0, longest = 0.0;
  long pending_all = 0;
  for (int L : spec.sizes) {
    std::map<int, long> done_of_trial;
    std::map<double, long> done_at_sigma;
    for (const auto& k : done)
      if (k.L == L) ++done_of_trial[k.trial], ++done_at_sigma[k.sigma];
    long complete = 0;
    for (const auto& [t, n] : done_of_trial)
      complete += n >= static_cast<long>(spec.sigmas.size()) ? 1 : 0;
    long stored = 0;
    for (const auto& [l, t] : packings) stored += l == L ? 1 : 0;
    const Params p0 = spec.trial_params(L, spec.sigmas.front(), 0);
    const long preps = std::max(0L, spec.trials - complete - stored);
    double seconds = static_cast<double>(preps) * model.prep_seconds(p0),
           task = model.prep_seconds(p0);
    long pending = 0;
    for (double sigma : spec.sigmas) {
      const long n = spec.trials - done_at_sigma[sigma];
      const double sh = model.shear_seconds(spec.trial_params(L, sigma, 0));
      seconds += static_cast<double>(n) * sh;
      task += sh;
      pending += n;
    }
    by_L[L] = {pending, seconds};
    total += seconds;
    pending_all += pending;
    if (pending > 0) longest = std::max(longest, task);
  }
  std::cout << fmt::format("campaign estimate: {} ({}D, {} of {} trials to run)\n", spec.name,
                           spec.base.dim, pending_all, spec.total_trials());
  std::cout << "model: " << model.describe(spec.base) << "\n";
  if (model.samples(spec.base) == 0)
    std::cout << "  (no stored trials of this geometry and dimension to calibrate with: pass "
                 "--from a campaign database or dump of the same boundaries, or run a few trials "
                 "first)\n";
  for (const auto& [L, v] : by_L)
    std::cout << fmt::format("  L = {:>3}: {:>9} trials  {:>10.4g} CPU-hours\n", L, v.first,
                             v.second / 3600.0);
  const double wall = std::max(total / jobs, longest);
  std::cout << fmt::format(
      "total: {:.4g} CPU-hours; wall time on {} worker{}: {:.3g} hours "
      "(the longest single packing task: {:.3g} hours)\n",
      total / 3600.0, jobs, jobs == 1 ? "" : "s", wall / 3600.0, longest / 3600.0);
  return 0;
}

}  // namespace ys::cli
