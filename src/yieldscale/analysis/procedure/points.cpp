#include "yieldscale/analysis/procedure/points.hpp"

#include <fmt/format.h>

#include <tuple>

#include "yieldscale/analysis/stats/ensemble_stats.hpp"
#include "yieldscale/analysis/stats/exponential_gof.hpp"
#include "yieldscale/analysis/stats/kaplan_meier.hpp"
#include "yieldscale/analysis/stats/micro.hpp"
#include "yieldscale/analysis/stats/pooled_flow.hpp"

namespace ys::analysis {

std::vector<PointGroup> group_points(const std::vector<TrialRecord>& records) {
  std::map<std::tuple<std::string, int, int, double>, PointGroup> groups;
  for (const TrialRecord& r : records) {
    PointGroup& g = groups[{r.geometry, r.dim, r.L, r.sigma}];
    g.geometry = r.geometry;
    g.dim = r.dim;
    g.trials.L = r.L;
    g.trials.sigma = r.sigma;
    if (r.status == TrialStatus::failed) {
      ++g.n_failed;
      continue;
    }
    g.trials.gammas.push_back(r.strain);
    g.trials.censored.push_back(r.status == TrialStatus::censored);
    g.trials.trial_ids.push_back(r.trial);
    g.trials.packing_set = r.packing_set;  // one store per point (campaign/store_union.hpp)
    if (r.status == TrialStatus::ms) g.ms_fields.push_back(&r.fields);
    if (!r.flow.disp.empty()) g.flows.push_back(&r.flow);
  }
  std::vector<PointGroup> out;
  out.reserve(groups.size());
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  return out;
}

std::string point_label(const PointGroup& p) {
  return fmt::format("point ({}, {}, {}, {})", p.geometry, p.dim, p.trials.L, p.trials.sigma);
}

PointStats point_stats(const PointGroup& p, const AnalysisOptions& opt, std::uint64_t seed) {
  PointStats s;
  s.geometry = p.geometry;
  s.dim = p.dim;
  s.L = p.trials.L;
  s.sigma = p.trials.sigma;
  s.gammas = p.trials.gammas;
  s.censored = p.trials.censored;
  const auto& g = s.gammas;
  const auto& c = s.censored;
  for (bool b : c) s.n_censored += b ? 1 : 0;
  s.n = static_cast<int>(g.size());
  s.n_ms = s.n - s.n_censored;
  s.n_failed = p.n_failed;
  s.plain = mean_sem(g);
  s.mle = exponential_mle_robust(g, c);
  s.mle_fisher = exponential_mle(g, c);
  s.km = kaplan_meier(g, c);
  s.gof = exponential_gof(g, c, opt.gof_resamples, seed);
  s.gof_resamples = opt.gof_resamples;
  s.micro = micro_averages(p.ms_fields);
  s.flow = pool_profiles(p.flows);
  return s;
}

}  // namespace ys::analysis
