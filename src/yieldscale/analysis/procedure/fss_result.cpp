#include "yieldscale/analysis/procedure/fss_result.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"

namespace ys::analysis {

namespace {

WindowRule rule_from(const AnalysisOptions& opt) {
  WindowRule r;
  r.good_chi2_max = opt.good_chi2_max;
  return r;
}

HHBounds hh_bounds(const SigmaRange& range, const WindowRule& rule) {
  HHBounds b;
  b.lo = {range.lo, rule.nu_min, rule.bn_min};
  b.hi = {range.hi, rule.nu_max, rule.bn_max};
  return b;
}

// The usable points as the fits see them, their trials (for the bootstrap) and flags.
struct FitPoints {
  std::vector<ScalingPoint> pts;
  std::vector<PointTrials> trials;
  std::vector<PointFlags> flags;
  std::set<int> sizes;
};

FitPoints fit_points(const std::vector<const PointGroup*>& points,
                     const std::map<const PointGroup*, double>& gof_p, const AnalysisOptions& opt) {
  const Estimator est = parse_estimator(opt.estimator);
  FitPoints out;
  for (const PointGroup* p : points) {
    ScalingPoint q;
    if (!make_scaling_point(p->trials.L, p->trials.sigma,
                            estimate(est, p->trials.gammas, p->trials.censored), q)) {
      continue;
    }
    if (opt.correlated_points) {
      q.infl = point_influence(est, p->trials.gammas, p->trials.censored, p->trials.trial_ids,
                               opt.correlation_scale, p->trials.packing_set);
    }
    out.pts.push_back(q);
    out.trials.push_back(p->trials);
    PointFlags f;
    const auto& c = p->trials.censored;
    f.censored_fraction = c.empty() ? 0.0
                                    : static_cast<double>(std::count(c.begin(), c.end(), true)) /
                                          static_cast<double>(c.size());
    const auto it = gof_p.find(p);
    if (it != gof_p.end()) f.gof_p = it->second;
    out.flags.push_back(f);
    out.sizes.insert(q.L);
  }
  return out;
}

// The scan, the window each rule picks, and the paper's rule's summary.
void scan_windows(FssResult& r, const std::vector<ScalingPoint>& pts, const ScanOptions& so,
                  const WindowRule& rule, const SigmaRange& range) {
  r.scan = fss_scan(pts, so);
  r.choice = choose_window(r.scan, pts, rule);
  std::vector<bool> runaway(r.scan.size(), false);
  for (std::size_t i = 0; i < r.scan.size(); ++i) {
    runaway[i] = r.scan[i].fit.converged && is_runaway(r.scan[i].fit, range, rule);
  }
  r.summary = summarize_scan(r.scan, so.good_chi2_max, runaway);
}

std::vector<ScalingPoint> window_points(const std::vector<ScalingPoint>& pts, const ScanEntry& e) {
  std::vector<ScalingPoint> sel;
  for (std::size_t i : e.selected) sel.push_back(pts[i]);
  return sel;
}

BootstrapSummary bootstrap_summary(const ProcedureBootstrap& boot, int n_resamples) {
  BootstrapSummary s;
  s.n_resamples = n_resamples;
  s.n_ok = boot.n_ok;
  if (boot.n_resamples > 0 && 2 * boot.n_ok >= boot.n_resamples) {
    s.interval68 = {central(boot.values[0], 0.68), central(boot.values[1], 0.68),
                    central(boot.values[2], 0.68)};
  }
  return s;
}

// The bootstrap errors of the HH minimum: where at least half the resamples gave one.
std::array<double, 3> hh_errors(const ProcedureBootstrap& boot) {
  std::array<double, 3> err{kNaN, kNaN, kNaN};
  for (std::size_t k = 0; k < 3; ++k) {
    if (2 * boot.hh[k].size() >= static_cast<std::size_t>(std::max(1, boot.n_resamples))) {
      err[k] = central(boot.hh[k], 0.68).half;
    }
  }
  return err;
}

// The HH minimum's warnings: not converged, or at the edge of its box.
void hh_warnings(const std::string& label, const HHQuality& q, std::vector<Warning>& ws) {
  const HHResult& hh = q.result;
  const HHBounds& b = q.bounds;
  if (!hh.converged) {
    ws.push_back({WarningCode::hh_not_converged, {label}});
    return;
  }
  if (!hh.at_bound) return;
  ws.push_back({WarningCode::hh_at_bound,
                {label, hh.sigma_c, hh.nu, hh.beta_over_nu, b.lo[0], b.hi[0], b.lo[1], b.hi[1],
                 b.lo[2], b.hi[2]}});
}

// What the data's procedure gives besides the scan: the HH minimum, the bootstrap of the whole
// procedure, the profile likelihood, the model-light Sigma_c, then the headline.
struct Procedure {
  const FitPoints& fp;
  const AnalysisOptions& opt;
  ScanOptions so;
  WindowRule rule;
  SigmaRange range;
  std::optional<std::array<double, 3>> ref;
  std::string label;
  std::uint64_t seed = 0;
};

ProcedureBootstrap run_bootstrap(const Procedure& p, const FssResult& r, double centre,
                                 const ScalingParams& hh_start, const HHBounds& bounds) {
  ProcedureInputs in;
  in.points = p.fp.trials;
  in.est = parse_estimator(p.opt.estimator);
  in.correlated = p.opt.correlated_points;
  in.correlation_scale = p.opt.correlation_scale;
  in.scan_options = p.so;
  in.rule = p.rule;
  in.scan = r.scan;
  in.centre = centre;
  in.headline = r.choice.headline;
  in.hh_start = hh_start;
  in.hh_bounds = bounds;
  return bootstrap_procedure(in, p.opt.bootstrap_resamples, p.seed);
}

// The Gaussian-process Sigma_c against the headline's (or, not determined, the profile's)
// 68 % interval: gp_disagrees when they do not overlap (analysis plan v2).
void gp_check(const std::string& label, FssResult& r) {
  if (!r.gp_scaling || !r.gp_scaling->converged) return;
  const auto& g = r.gp_scaling->sigma_c.i68;
  const ValueEstimate& v = r.headline.values[0];
  std::array<double, 2> h = v.u.i68;
  std::string which = "headline";
  if (!std::isfinite(h[0]) || !std::isfinite(h[1])) {
    if (!v.profile) return;
    h = v.profile->i68;
    which = "profile-likelihood";
  }
  if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(h[0]) || !std::isfinite(h[1]))
    return;
  if (g[1] < h[0] || h[1] < g[0])
    r.warnings.push_back({WarningCode::gp_disagrees, {label, g[0], g[1], which, h[0], h[1]}});
}

void headline_and_checks(const Procedure& p, FssResult& r, double centre) {
  const auto& pts = p.fp.pts;
  const std::optional<std::size_t> hw = r.choice.headline;
  HHQuality& q = r.hh.emplace();
  q.bounds = hh_bounds(p.range, p.rule);
  q.on_headline = hw.has_value();
  const ScalingParams hh_start = hw ? r.scan[*hw].fit.p : grid_start(pts, p.so.grid);
  q.result = minimise_hh(hw ? window_points(pts, r.scan[*hw]) : pts, hh_start, q.bounds);
  const ProcedureBootstrap boot = run_bootstrap(p, r, centre, hh_start, q.bounds);
  r.bootstrap = bootstrap_summary(boot, p.opt.bootstrap_resamples);
  q.err = hh_errors(boot);
  // The profile likelihood on the headline window's points, Sigma_c over the sampled range
  // (issue #32: the headline interval is never narrower than it).
  HeadlineInputs hi;
  ProfileResult profile;
  if (hw) {
    const ScanEntry& h = r.scan[*hw];
    profile = profile_likelihood(window_points(pts, h), p.range.lo, p.range.hi, h.fit.chi2);
    r.profile = profile;
    r.profile_window = {h.x_max, h.L_min};
    GpScalingOptions go;
    go.sigma_c_lo = p.range.lo;
    go.sigma_c_hi = p.range.hi;
    r.gp_scaling = gp_scaling_fit(window_points(pts, h), go);
    for (ScanEntry& e : window_fixed_points(pts, h.x_max, h.L_min, p.so)) {
      if (e.selected != h.selected) hi.other_fixed_points.push_back(std::move(e));
    }
  }
  // The model-light Sigma_c (curvature sign change), with its own paired bootstrap.
  r.model_light =
      curvature_sigma_c(p.fp.trials, parse_estimator(p.opt.estimator), p.opt.bootstrap_resamples,
                        derive_seed(p.seed, 0x6375727675ull));
  hi.profile = &profile;
  hi.curvature = &*r.model_light;
  hi.label = p.label;
  hi.pts = &pts;
  hi.flags = &p.fp.flags;
  hi.scan = &r.scan;
  hi.choice = &r.choice;
  hi.boot = &boot;
  hi.rule = p.rule;
  hi.reference = p.ref;
  hi.hh = &q.result;
  hi.hh_err = q.err;
  hi.bound_dim = r.geometry == "shear" || r.geometry == "periodic_shear" ? r.dim : 0;
  r.headline = estimate_headline(hi, r.warnings);
  hh_warnings(p.label, q, r.warnings);
  gp_check(p.label, r);
}

}  // namespace

FssResult fss_result(const std::string& geometry, int dim,
                     const std::vector<const PointGroup*>& points,
                     const std::map<const PointGroup*, double>& gof_p, const AnalysisOptions& opt,
                     std::uint64_t seed) {
  FssResult r;
  r.geometry = geometry;
  r.dim = dim;
  r.estimator = opt.estimator;
  r.good_chi2_max = opt.good_chi2_max;
  r.bootstrap.n_resamples = opt.bootstrap_resamples;
  const FitPoints fp = fit_points(points, gof_p, opt);
  const auto& pts = fp.pts;
  const std::string label = fmt::format("fss ({}, {})", geometry, dim);
  r.point_correlation =
      point_correlation_summary(pts, opt.correlated_points, opt.correlation_scale);
  const WindowRule rule = rule_from(opt);
  if (fp.sizes.size() < 2 || pts.size() < static_cast<std::size_t>(kScalingParams) + 1) {
    const std::string why = fmt::format(
        "needs at least 2 sizes and {} usable points (dof >= 1), has {} sizes and {} points: no "
        "fit",
        kScalingParams + 1, fp.sizes.size(), pts.size());
    r.warnings.push_back({WarningCode::too_few_sizes, {label, why}});
    r.no_fit_reason = "no headline estimate: the data " + why;
    return r;
  }
  if (static_cast<int>(fp.sizes.size()) < rule.min_sizes) {
    r.warnings.push_back(
        {WarningCode::too_few_sizes,
         {label, fmt::format("only {} sizes; the headline needs windows spanning at least {}, so "
                             "there is none (the scan is still shown)",
                             fp.sizes.size(), rule.min_sizes)}});
  }
  ScanOptions so;
  so.x_max = opt.x_max;
  so.good_chi2_max = opt.good_chi2_max;
  const Procedure p{
      fp, opt, so, rule, sigma_range(pts), reference_critical_values(geometry, dim), label, seed};
  // The paper's critical values held fixed: does our data collapse with them? (widest window)
  const double ref_x_max =
      opt.x_max.empty() ? 0.3 : *std::max_element(opt.x_max.begin(), opt.x_max.end());
  if (p.ref) r.reference_fit = reference_check(pts, *p.ref, ref_x_max);
  const double centre = scan_centre(pts, p.so);
  scan_windows(r, pts, p.so, rule, p.range);
  r.nu_profile = nu_profile_block(pts, r.scan, p.ref, ref_x_max);
  headline_and_checks(p, r, centre);
  return r;
}

}  // namespace ys::analysis
