#include "yieldscale/analysis/fss_entry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "yieldscale/analysis/bootstrap.hpp"
#include "yieldscale/analysis/collapse_quality.hpp"
#include "yieldscale/analysis/curvature_sigma_c.hpp"
#include "yieldscale/analysis/estimator.hpp"
#include "yieldscale/analysis/headline.hpp"
#include "yieldscale/analysis/json_util.hpp"
#include "yieldscale/analysis/nu_profile.hpp"
#include "yieldscale/analysis/point_correlation.hpp"
#include "yieldscale/analysis/profile_likelihood.hpp"
#include "yieldscale/analysis/reference_check.hpp"
#include "yieldscale/analysis/rng.hpp"
#include "yieldscale/analysis/window_rule.hpp"

namespace ys::analysis {

namespace {

const char* kRule =
    "the paper's rule (App. B): mean and half the scatter over good fits (chi2/n < {}) plus the "
    "mean one-standard-deviation error; runaway fits left out. Not the headline estimate";

nlohmann::json null_summary(const AnalysisOptions& opt) {
  return {{"sigma_c", nullptr},
          {"sigma_c_err", nullptr},
          {"nu", nullptr},
          {"nu_err", nullptr},
          {"beta_over_nu", nullptr},
          {"beta_over_nu_err", nullptr},
          {"n_good_fits", 0},
          {"n_runaway_excluded", 0},
          {"rule", fmt::format(fmt::runtime(kRule), opt.good_chi2_max)}};
}

nlohmann::json interval(const Spread& s) {
  if (!std::isfinite(s.lo) || !std::isfinite(s.hi)) return nullptr;
  return {s.lo, s.hi};
}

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

}  // namespace

nlohmann::json scan_entry_json(const ScanEntry& e) {
  const bool ok = e.fit.converged;
  const ScalingFit& f = e.fit;
  auto v = [ok](double x) { return ok ? num(x) : nlohmann::json(nullptr); };
  nlohmann::json poly = nullptr;
  if (ok) poly = num_array({f.p.poly.begin(), f.p.poly.end()});
  return {{"x_max", e.x_max},
          {"L_min", e.L_min},
          {"n_points", static_cast<int>(e.selected.size())},
          {"n_params", kScalingParams},
          {"dof", static_cast<int>(e.selected.size()) - kScalingParams},
          {"sigma_c", v(f.p.sigma_c)},
          {"sigma_c_err", v(f.err.sigma_c)},
          {"nu", v(f.p.nu)},
          {"nu_err", v(f.err.nu)},
          {"beta_over_nu", v(f.p.beta_over_nu)},
          {"beta_over_nu_err", v(f.err.beta_over_nu)},
          {"chi2", v(f.chi2)},
          {"chi2_per_n", v(reduced_chi2(f.chi2, f.n_points, kScalingParams))},
          {"poly", poly},
          {"converged", ok},
          {"settled", ok && e.stable},
          {"settled_by_intersection", ok && e.settled_by_intersection},
          {"started_at", v(e.started_at)},
          {"good", e.good}};
}

nlohmann::json fss_entry(const std::string& geometry, int dim,
                         const std::vector<const PointGroup*>& points,
                         const std::map<const PointGroup*, double>& gof_p,
                         const AnalysisOptions& opt, std::uint64_t seed,
                         std::vector<std::string>& warnings) {
  const Estimator est = parse_estimator(opt.estimator);
  const std::string label = fmt::format("fss ({}, {})", geometry, dim);
  std::vector<ScalingPoint> pts;
  std::vector<PointTrials> trials;
  std::vector<PointFlags> flags;
  std::set<int> sizes;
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
    pts.push_back(q);
    trials.push_back(p->trials);
    PointFlags f;
    const auto& c = p->trials.censored;
    f.censored_fraction = c.empty() ? 0.0
                                    : static_cast<double>(std::count(c.begin(), c.end(), true)) /
                                          static_cast<double>(c.size());
    const auto it = gof_p.find(p);
    if (it != gof_p.end()) f.gof_p = it->second;
    flags.push_back(f);
    sizes.insert(q.L);
  }
  const WindowRule rule = rule_from(opt);
  nlohmann::json out = {{"geometry", geometry},
                        {"dim", dim},
                        {"estimator", opt.estimator},
                        {"point_correlation",
                         point_correlation_json(pts, opt.correlated_points, opt.correlation_scale)},
                        {"headline", nullptr},
                        {"profile", nullptr},
                        {"model_light", nullptr},
                        {"scan", nlohmann::json::array()},
                        {"best", nullptr},
                        {"reference_fit", nullptr},
                        {"nu_profile", nullptr},
                        {"summary", null_summary(opt)},
                        {"warnings", nlohmann::json::array()}};
  out["bootstrap"] = {{"n_resamples", opt.bootstrap_resamples},
                      {"n_ok", 0},
                      {"procedure", "whole (scan and window choice rerun on every resample)"},
                      {"sigma_c", nullptr},
                      {"nu", nullptr},
                      {"beta_over_nu", nullptr},
                      {"level", 0.68}};
  out["hh_quality"] = {{"sigma_c", nullptr},
                       {"nu", nullptr},
                       {"beta_over_nu", nullptr},
                       {"S", nullptr},
                       {"sigma_c_err", nullptr},
                       {"nu_err", nullptr},
                       {"beta_over_nu_err", nullptr},
                       {"at_bound", false},
                       {"window", nullptr}};
  std::vector<Warning> ws;
  auto finish = [&]() {
    for (const Warning& w : ws) {
      out["warnings"].push_back({{"code", w.code}, {"message", w.message}, {"model", w.model}});
      warnings.push_back(w.message);
    }
    return out;
  };
  if (sizes.size() < 2 || pts.size() < static_cast<std::size_t>(kScalingParams) + 1) {
    const std::string why = fmt::format(
        "needs at least 2 sizes and {} usable points (dof >= 1), has {} sizes and {} points: no "
        "fit",
        kScalingParams + 1, sizes.size(), pts.size());
    ws.push_back({"too_few_sizes", label + ": " + why, true});
    out["headline"] = {{"reason", "no headline estimate: the data " + why}};
    return finish();
  }
  if (static_cast<int>(sizes.size()) < rule.min_sizes) {
    ws.push_back({"too_few_sizes",
                  fmt::format("{}: only {} sizes; the headline needs windows spanning at least {}, "
                              "so there is none (the scan is still shown)",
                              label, sizes.size(), rule.min_sizes),
                  true});
  }

  // The paper's critical values held fixed: does our data collapse with them? (widest window)
  const auto ref = reference_critical_values(geometry, dim);
  const double ref_x_max =
      opt.x_max.empty() ? 0.3 : *std::max_element(opt.x_max.begin(), opt.x_max.end());
  if (ref) out["reference_fit"] = to_json(reference_check(pts, *ref, ref_x_max));

  ScanOptions so;
  so.x_max = opt.x_max;
  so.good_chi2_max = opt.good_chi2_max;
  const double centre = scan_centre(pts, so);
  std::vector<ScanEntry> scan = fss_scan(pts, so);
  const WindowChoice choice = choose_window(scan, pts, rule);
  const SigmaRange range = sigma_range(pts);
  std::vector<bool> runaway(scan.size(), false);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    runaway[i] = scan[i].fit.converged && is_runaway(scan[i].fit, range, rule);
  }
  const ScanSummary sum = summarize_scan(scan, opt.good_chi2_max, runaway);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    nlohmann::json j = scan_entry_json(scan[i]);
    j["acceptable"] = choice.reasons[i].empty();
    j["rejected"] =
        choice.reasons[i].empty() ? nlohmann::json(nullptr) : nlohmann::json(choice.reasons[i]);
    j["rejected_code"] = choice.codes[i] == Rejection::none
                             ? nlohmann::json(nullptr)
                             : nlohmann::json(rejection_code(choice.codes[i]));
    j["headline"] = choice.headline && *choice.headline == i;
    out["scan"].push_back(j);
  }
  if (sum.n_good > 0) {
    nlohmann::json& s = out["summary"];
    s["sigma_c"] = num(sum.sigma_c.value);
    s["sigma_c_err"] = num(sum.sigma_c.err);
    s["nu"] = num(sum.nu.value);
    s["nu_err"] = num(sum.nu.err);
    s["beta_over_nu"] = num(sum.beta_over_nu.value);
    s["beta_over_nu_err"] = num(sum.beta_over_nu.err);
  }
  out["nu_profile"] = nu_profile_block(pts, scan, ref, ref_x_max);
  out["summary"]["n_good_fits"] = sum.n_good;
  out["summary"]["n_runaway_excluded"] = sum.n_runaway;

  // Houdayer-Hartmann on the headline window (all points without one), inside the data's range.
  const HHBounds bounds = hh_bounds(range, rule);
  std::vector<ScalingPoint> hh_pts;
  ScalingParams hh_start = grid_start(pts, so.grid);
  if (choice.headline) {
    for (std::size_t i : scan[*choice.headline].selected) hh_pts.push_back(pts[i]);
    hh_start = scan[*choice.headline].fit.p;
    out["best"] = scan_entry_json(scan[*choice.headline]);
  } else {
    hh_pts = pts;
  }
  const HHResult hh = minimise_hh(hh_pts, hh_start, bounds);

  // The bootstrap of the whole procedure.
  ProcedureInputs in;
  in.points = trials;
  in.est = est;
  in.correlated = opt.correlated_points;
  in.correlation_scale = opt.correlation_scale;
  in.scan_options = so;
  in.rule = rule;
  in.scan = scan;
  in.centre = centre;
  in.headline = choice.headline;
  in.hh_start = hh_start;
  in.hh_bounds = bounds;
  const ProcedureBootstrap boot = bootstrap_procedure(in, opt.bootstrap_resamples, seed);
  out["bootstrap"]["n_ok"] = boot.n_ok;
  if (boot.n_resamples > 0 && 2 * boot.n_ok >= boot.n_resamples) {
    out["bootstrap"]["sigma_c"] = interval(central(boot.values[0], 0.68));
    out["bootstrap"]["nu"] = interval(central(boot.values[1], 0.68));
    out["bootstrap"]["beta_over_nu"] = interval(central(boot.values[2], 0.68));
  }

  std::array<double, 3> hh_err{kNaN, kNaN, kNaN};
  for (std::size_t k = 0; k < 3; ++k) {
    if (2 * boot.hh[k].size() >= static_cast<std::size_t>(std::max(1, boot.n_resamples))) {
      hh_err[k] = central(boot.hh[k], 0.68).half;
    }
  }
  // The profile likelihood on the headline window's points, Sigma_c over the sampled range
  // (issue #32: the headline interval is never narrower than it).
  ProfileResult profile;
  if (choice.headline) {
    std::vector<ScalingPoint> sel;
    for (std::size_t i : scan[*choice.headline].selected) sel.push_back(pts[i]);
    profile = profile_likelihood(sel, range.lo, range.hi, scan[*choice.headline].fit.chi2);
    out["profile"] = profile_json(profile);
    if (profile.ok) {
      out["profile"]["window"] = {{"x_max", scan[*choice.headline].x_max},
                                  {"L_min", scan[*choice.headline].L_min}};
    }
  }
  // The model-light Sigma_c (curvature sign change), with its own paired bootstrap.
  const CurvatureEstimate curvature =
      curvature_sigma_c(trials, est, opt.bootstrap_resamples, derive_seed(seed, 0x6375727675ull));
  out["model_light"] = curvature_json(curvature);

  HeadlineInputs hi;
  if (choice.headline) {
    const ScanEntry& h = scan[*choice.headline];
    for (ScanEntry& e : window_fixed_points(pts, h.x_max, h.L_min, so)) {
      if (e.selected != h.selected) hi.other_fixed_points.push_back(std::move(e));
    }
  }
  hi.profile = &profile;
  hi.curvature = &curvature;
  hi.label = label;
  hi.pts = &pts;
  hi.flags = &flags;
  hi.scan = &scan;
  hi.choice = &choice;
  hi.boot = &boot;
  hi.rule = rule;
  hi.reference = ref;
  hi.hh = &hh;
  hi.hh_err = hh_err;
  hi.bound_dim = geometry == "shear" || geometry == "periodic_shear" ? dim : 0;
  out["headline"] = headline_json(hi, ws);

  out["hh_quality"]["window"] = choice.headline ? "headline" : "all points";
  out["hh_quality"]["bounds"] = {{"sigma_c", {bounds.lo[0], bounds.hi[0]}},
                                 {"nu", {bounds.lo[1], bounds.hi[1]}},
                                 {"beta_over_nu", {bounds.lo[2], bounds.hi[2]}}};
  if (!hh.converged) {
    ws.push_back(
        {"hh_not_converged", label + ": Houdayer-Hartmann minimisation did not converge", false});
    return finish();
  }
  out["hh_quality"]["sigma_c"] = num(hh.sigma_c);
  out["hh_quality"]["nu"] = num(hh.nu);
  out["hh_quality"]["beta_over_nu"] = num(hh.beta_over_nu);
  out["hh_quality"]["S"] = num(hh.S);
  out["hh_quality"]["sigma_c_err"] = num(hh_err[0]);
  out["hh_quality"]["nu_err"] = num(hh_err[1]);
  out["hh_quality"]["beta_over_nu_err"] = num(hh_err[2]);
  out["hh_quality"]["sigma_c_err_curvature"] = num(hh.sigma_c_err);
  out["hh_quality"]["nu_err_curvature"] = num(hh.nu_err);
  out["hh_quality"]["beta_over_nu_err_curvature"] = num(hh.beta_over_nu_err);
  out["hh_quality"]["at_bound"] = hh.at_bound;
  if (hh.at_bound) {
    ws.push_back(
        {"hh_at_bound",
         fmt::format("{}: the Houdayer-Hartmann minimum (Sigma_c = {:.4g}, nu = {:.3g}, "
                     "beta/nu = {:.3g}) lies at the edge of the search box (Sigma_c in the "
                     "sampled [{:.4g}, {:.4g}], nu in [{}, {}], beta/nu in [{}, {}]): it is "
                     "not a minimum inside the data",
                     label, hh.sigma_c, hh.nu, hh.beta_over_nu, bounds.lo[0], bounds.hi[0],
                     bounds.lo[1], bounds.hi[1], bounds.lo[2], bounds.hi[2]),
         true});
  }
  return finish();
}

}  // namespace ys::analysis
