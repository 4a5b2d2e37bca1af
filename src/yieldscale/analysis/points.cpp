#include "yieldscale/analysis/points.hpp"

#include <fmt/format.h>

#include <tuple>

#include "yieldscale/analysis/ensemble_stats.hpp"
#include "yieldscale/analysis/exponential_gof.hpp"
#include "yieldscale/analysis/flow_profile.hpp"
#include "yieldscale/analysis/json_util.hpp"
#include "yieldscale/analysis/kaplan_meier.hpp"
#include "yieldscale/analysis/micro.hpp"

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
    g.trials.gammas.push_back(r.gamma);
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

nlohmann::json point_json(const PointGroup& p, const AnalysisOptions& opt, std::uint64_t seed) {
  const auto& g = p.trials.gammas;
  const auto& c = p.trials.censored;
  int n_censored = 0;
  for (bool b : c) n_censored += b ? 1 : 0;
  const MeanSem plain = mean_sem(g);
  const MeanSem mle = exponential_mle_robust(g, c);
  const MeanSem mle_fisher = exponential_mle(g, c);
  const KaplanMeier km = kaplan_meier(g, c);
  const GofResult gof = exponential_gof(g, c, opt.gof_resamples, seed);

  nlohmann::json micro = nlohmann::json::object();
  for (const auto& [key, m] : micro_averages(p.ms_fields)) {
    micro[key] = {{"mean", num(m.mean)}, {"sem", num(m.sem)}, {"n", m.n}};
  }
  nlohmann::json flow;  // null unless the trials recorded profiles
  if (const auto pooled = pool_profiles(p.flows)) flow = to_json(*pooled);
  nlohmann::json cens = nlohmann::json::array();
  for (bool b : c) cens.push_back(b);
  const int n = static_cast<int>(g.size());
  return {{"geometry", p.geometry},
          {"dim", p.dim},
          {"L", p.trials.L},
          {"sigma", p.trials.sigma},
          {"n", n},
          {"n_ms", n - n_censored},
          {"n_censored", n_censored},
          {"n_failed", p.n_failed},
          {"mean", num(plain.mean)},
          {"sem", num(plain.sem)},
          {"mean_mle", num(mle.mean)},
          {"sem_mle", num(mle.sem)},
          {"sem_mle_fisher", num(mle_fisher.sem)},
          {"median_km", num(km.median)},
          {"rmean_km", num(km.rmean)},
          {"sem_rmean_km", num(km.rmean_sem)},
          {"exp_gof",
           {{"statistic", num(gof.statistic)},
            {"p_value", num(gof.p_value)},
            {"n_resamples", opt.gof_resamples},
            {"test", "KS (Lilliefors-corrected by parametric bootstrap)"}}},
          {"gammas", num_array(g)},
          {"censored", cens},
          {"km", {{"t", num_array(km.t)}, {"S", num_array(km.S)}}},
          {"micro", micro},
          {"flow_profile", flow}};
}

}  // namespace ys::analysis
