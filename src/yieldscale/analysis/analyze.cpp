#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/reference_check.hpp"

#include <fmt/format.h>

#include <optional>
#include <set>
#include <stdexcept>

#include "yieldscale/analysis/estimator.hpp"
#include "yieldscale/analysis/fss_entry.hpp"
#include "yieldscale/analysis/json_util.hpp"
#include "yieldscale/analysis/nu_j.hpp"
#include "yieldscale/analysis/plan.hpp"
#include "yieldscale/analysis/points.hpp"
#include "yieldscale/analysis/rng.hpp"
#include "yieldscale/core/version.hpp"

namespace ys::analysis {

namespace {

std::string observable(const std::vector<PointGroup>& groups) {
  std::set<std::string> geoms;
  for (const auto& g : groups) geoms.insert(g.geometry);
  const bool river = geoms.count("riverbed") > 0;
  if (river && geoms.size() > 1) return "gamma_ms (shear), delta_ms (riverbed)";
  return river ? "delta_ms" : "gamma_ms";
}

// phi_ms pooled over every Sigma at each L (paper Fig. 5b: the curves for different Sigma lie
// on top of one another). No entry when the geometry carries no phi_ms.
std::optional<nlohmann::json> nu_j_entry(const std::string& geometry, int dim,
                                         const std::vector<const PointGroup*>& points,
                                         const AnalysisOptions& opt,
                                         std::vector<std::string>& warnings) {
  std::map<int, std::vector<double>> by_L;
  for (const PointGroup* p : points) {
    for (const auto* f : p->ms_fields) {
      const auto it = f->find("phi_ms");
      if (it != f->end() && std::isfinite(it->second)) by_L[p->trials.L].push_back(it->second);
    }
  }
  if (by_L.empty()) return std::nullopt;
  std::vector<double> L, phi, sem;
  for (const auto& [size, v] : by_L) {
    const MeanSem m = mean_sem(v);
    if (!std::isfinite(m.sem)) continue;
    L.push_back(size);
    phi.push_back(m.mean);
    sem.push_back(m.sem);
  }
  const std::string key = geometry + std::to_string(dim);
  const auto fixed = opt.phi_J.find(key);
  const std::optional<double> phi_J =
      fixed == opt.phi_J.end() ? std::nullopt : std::optional<double>(fixed->second);
  const NuJResult r = fit_nu_j(L, phi, sem, phi_J);
  if (!r.ok) {
    warnings.push_back(fmt::format(
        "nu_J ({}, {}): fit not possible with {} sizes ({}): nu_J is null", geometry, dim, L.size(),
        phi_J ? "phi_J fixed, needs 3 sizes with phi_ms < phi_J" : "phi_J fitted, needs 4"));
  }
  return nlohmann::json{{"geometry", geometry},
                        {"dim", dim},
                        {"phi_J", num(r.phi_J)},
                        {"phi_J_fitted", r.phi_J_fitted},
                        {"nu_J", num(r.nu_J)},
                        {"nu_J_err", num(r.nu_J_err)},
                        {"L", L},
                        {"phi_ms", num_array(phi)},
                        {"phi_ms_sem", num_array(sem)}};
}

}  // namespace

nlohmann::json analyze(const std::vector<TrialRecord>& records, const AnalysisOptions& opt) {
  if (records.empty()) throw std::runtime_error("no trials in " + opt.source);
  const Estimator est = parse_estimator(opt.estimator);
  if (opt.min_trials < 2) throw std::runtime_error("min_trials must be at least 2");
  const std::vector<PointGroup> groups = group_points(records);

  nlohmann::json out = {{"schema", 1},
                        {"analysis_plan", kAnalysisPlanVersion},
                        {"version", version_string()},
                        {"source", opt.source},
                        {"sources", opt.sources},
                        {"mixed_keys", opt.mixed_keys},
                        {"observable", observable(groups)},
                        {"points", nlohmann::json::array()},
                        {"fss", nlohmann::json::array()},
                        {"nu_J", nlohmann::json::array()},
                        {"reference", reference_table()}};
  std::vector<std::string> warnings;
  std::map<std::pair<std::string, int>, std::vector<const PointGroup*>> usable, all;
  std::map<const PointGroup*, double> gof_p;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const PointGroup& g = groups[i];
    out["points"].push_back(point_json(g, opt, derive_seed(opt.seed, i)));
    const auto& p = out["points"].back()["exp_gof"]["p_value"];
    if (p.is_number()) gof_p[&g] = p.get<double>();
    all[{g.geometry, g.dim}].push_back(&g);
    const int n = static_cast<int>(g.trials.gammas.size());
    if (n < opt.min_trials) {
      warnings.push_back(fmt::format("{} has {} trial{}: no standard error, excluded from fits",
                                     point_label(g), n, n == 1 ? "" : "s"));
      continue;
    }
    const MeanSem m = estimate(est, g.trials.gammas, g.trials.censored);
    if (!(m.mean > 0.0) || !(m.sem > 0.0) || !std::isfinite(m.sem)) {
      warnings.push_back(
          fmt::format("{}: no usable {} (mean or standard error missing or zero), "
                      "excluded from fits",
                      point_label(g), opt.estimator));
      continue;
    }
    usable[{g.geometry, g.dim}].push_back(&g);
  }
  std::uint64_t stream = groups.size();
  for (const auto& [key, pts] : all) {
    const auto u = usable.find(key);
    const std::vector<const PointGroup*> none;
    out["fss"].push_back(fss_entry(key.first, key.second, u == usable.end() ? none : u->second,
                                   gof_p, opt, derive_seed(opt.seed, stream++), warnings));
    if (auto nj = nu_j_entry(key.first, key.second, pts, opt, warnings)) {
      out["nu_J"].push_back(*nj);
    }
  }
  out["warnings"] = warnings;
  return out;
}

}  // namespace ys::analysis
