#include "yieldscale/analysis/analyze.hpp"

#include <fmt/format.h>

#include <optional>
#include <set>
#include <stdexcept>

#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/output/analysis_json.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"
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
std::optional<NuJEntry> nu_j_entry(const std::string& geometry, int dim,
                                   const std::vector<const PointGroup*>& points,
                                   const AnalysisOptions& opt, Diagnostics& diag) {
  std::map<int, std::vector<double>> by_L;
  for (const PointGroup* p : points) {
    for (const auto* f : p->ms_fields) {
      const auto it = f->find("phi_ms");
      if (it != f->end() && std::isfinite(it->second)) by_L[p->trials.L].push_back(it->second);
    }
  }
  if (by_L.empty()) return std::nullopt;
  NuJEntry e;
  e.geometry = geometry;
  e.dim = dim;
  for (const auto& [size, v] : by_L) {
    const MeanSem m = mean_sem(v);
    if (!std::isfinite(m.sem)) continue;
    e.L.push_back(size);
    e.phi_ms.push_back(m.mean);
    e.phi_ms_sem.push_back(m.sem);
  }
  const std::string key = geometry + std::to_string(dim);
  const auto fixed = opt.phi_J.find(key);
  const std::optional<double> phi_J =
      fixed == opt.phi_J.end() ? std::nullopt : std::optional<double>(fixed->second);
  e.fit = fit_nu_j(e.L, e.phi_ms, e.phi_ms_sem, phi_J);
  if (!e.fit.ok) {
    diag.add(WarningCode::nu_j_not_fitted,
             {geometry, dim, e.L.size(),
              phi_J ? "phi_J fixed, needs 3 sizes with phi_ms < phi_J" : "phi_J fitted, needs 4"});
  }
  return e;
}

// Whether a point enters the fits: enough trials, a usable mean and standard error.
bool usable_point(const PointGroup& g, const AnalysisOptions& opt, Estimator est,
                  Diagnostics& diag) {
  const int n = static_cast<int>(g.trials.gammas.size());
  if (n < opt.min_trials) {
    diag.add(WarningCode::point_too_few_trials, {point_label(g), n, n == 1 ? "" : "s"});
    return false;
  }
  const MeanSem m = estimate(est, g.trials.gammas, g.trials.censored);
  if (!(m.mean > 0.0) || !(m.sem > 0.0) || !std::isfinite(m.sem)) {
    diag.add(WarningCode::point_not_usable, {point_label(g), opt.estimator});
    return false;
  }
  return true;
}

}  // namespace

AnalysisResult run_analysis(const std::vector<TrialRecord>& records, const AnalysisOptions& opt) {
  if (records.empty()) throw std::runtime_error("no trials in " + opt.source);
  const Estimator est = parse_estimator(opt.estimator);
  if (opt.min_trials < 2) throw std::runtime_error("min_trials must be at least 2");
  const std::vector<PointGroup> groups = group_points(records);

  AnalysisResult out;
  out.version = version_string();
  out.source = opt.source;
  out.sources = opt.sources;
  out.mixed_keys = opt.mixed_keys;
  out.observable = observable(groups);
  std::map<std::pair<std::string, int>, std::vector<const PointGroup*>> usable, all;
  std::map<const PointGroup*, double> gof_p;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const PointGroup& g = groups[i];
    out.points.push_back(point_stats(g, opt, derive_seed(opt.seed, i)));
    const double p = out.points.back().gof.p_value;
    if (std::isfinite(p)) gof_p[&g] = p;
    all[{g.geometry, g.dim}].push_back(&g);
    if (usable_point(g, opt, est, out.diagnostics)) usable[{g.geometry, g.dim}].push_back(&g);
  }
  std::uint64_t stream = groups.size();
  for (const auto& [key, pts] : all) {
    const auto u = usable.find(key);
    const std::vector<const PointGroup*> none;
    out.fss.push_back(fss_result(key.first, key.second, u == usable.end() ? none : u->second, gof_p,
                                 opt, derive_seed(opt.seed, stream++)));
    out.diagnostics.append(out.fss.back().warnings);
    if (auto nj = nu_j_entry(key.first, key.second, pts, opt, out.diagnostics)) {
      out.nu_J.push_back(std::move(*nj));
    }
  }
  return out;
}

nlohmann::json analyze(const std::vector<TrialRecord>& records, const AnalysisOptions& opt) {
  return to_json(run_analysis(records, opt));
}

}  // namespace ys::analysis
