#include "yieldscale/analysis/fss_entry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "yieldscale/analysis/bootstrap.hpp"
#include "yieldscale/analysis/collapse_quality.hpp"
#include "yieldscale/analysis/reference_check.hpp"
#include "yieldscale/analysis/estimator.hpp"
#include "yieldscale/analysis/json_util.hpp"

namespace ys::analysis {

namespace {

const char* kRule =
    "scatter over good fits (chi2/n < {}) plus one standard deviation, as in the paper";

nlohmann::json null_summary(const AnalysisOptions& opt) {
  return {{"sigma_c", nullptr},      {"sigma_c_err", nullptr},
          {"nu", nullptr},           {"nu_err", nullptr},
          {"beta_over_nu", nullptr}, {"beta_over_nu_err", nullptr},
          {"n_good_fits", 0},        {"rule", fmt::format(fmt::runtime(kRule), opt.good_chi2_max)}};
}

nlohmann::json interval(const std::array<double, 2>& v) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return nullptr;
  return {v[0], v[1]};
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
          {"good", e.good}};
}

nlohmann::json fss_entry(const std::string& geometry, int dim,
                         const std::vector<const PointGroup*>& points, const AnalysisOptions& opt,
                         std::uint64_t seed, std::vector<std::string>& warnings) {
  const Estimator est = parse_estimator(opt.estimator);
  const std::string label = fmt::format("fss ({}, {})", geometry, dim);
  std::vector<ScalingPoint> pts;
  std::vector<PointTrials> trials;
  std::set<int> sizes;
  for (const PointGroup* p : points) {
    ScalingPoint q;
    if (!make_scaling_point(p->trials.L, p->trials.sigma,
                            estimate(est, p->trials.gammas, p->trials.censored), q)) {
      continue;
    }
    pts.push_back(q);
    trials.push_back(p->trials);
    sizes.insert(q.L);
  }
  nlohmann::json out = {{"geometry", geometry},
                        {"dim", dim},
                        {"estimator", opt.estimator},
                        {"scan", nlohmann::json::array()},
                        {"best", nullptr},
                        {"reference_fit", nullptr},
                        {"summary", null_summary(opt)}};
  out["bootstrap"] = {{"n_resamples", opt.bootstrap_resamples},
                      {"sigma_c", nullptr},
                      {"nu", nullptr},
                      {"beta_over_nu", nullptr},
                      {"level", 0.68}};
  out["hh_quality"] = {
      {"sigma_c", nullptr},     {"nu", nullptr},     {"beta_over_nu", nullptr},    {"S", nullptr},
      {"sigma_c_err", nullptr}, {"nu_err", nullptr}, {"beta_over_nu_err", nullptr}};
  if (sizes.size() < 2 || pts.size() < static_cast<std::size_t>(kScalingParams) + 1) {
    warnings.push_back(fmt::format(
        "{}: needs at least 2 sizes and {} usable points (dof >= 1), has {} sizes and {} "
        "points: no fit",
        label, kScalingParams + 1, sizes.size(), pts.size()));
    return out;
  }

  // The paper's critical values held fixed: does our data collapse with them? (widest window)
  if (const auto ref = reference_critical_values(geometry, dim)) {
    const double xm = opt.x_max.empty() ? 0.3 : *std::max_element(opt.x_max.begin(), opt.x_max.end());
    out["reference_fit"] = to_json(reference_check(pts, *ref, xm));
  }

  ScanOptions so;
  so.x_max = opt.x_max;
  so.good_chi2_max = opt.good_chi2_max;
  std::vector<ScanEntry> scan = fss_scan(pts, so);
  const ScanSummary sum = summarize_scan(scan, opt.good_chi2_max);
  for (const ScanEntry& e : scan) {
    out["scan"].push_back(scan_entry_json(e));
    if (e.fit.converged && !e.stable) {
      warnings.push_back(
          fmt::format("{} X_max={} L_min={}: point selection did not settle in {} "
                      "iterations; the last fit is reported",
                      label, e.x_max, e.L_min, so.max_iterations));
    }
  }
  if (!sum.best) {
    warnings.push_back(
        fmt::format("{}: no good fit (converged, dof >= 1, chi2/n < {}) in the "
                    "scan: summary is null",
                    label, opt.good_chi2_max));
    return out;
  }
  const ScanEntry& best = scan[*sum.best];
  out["best"] = scan_entry_json(best);
  nlohmann::json& s = out["summary"];
  s["sigma_c"] = num(sum.sigma_c.value);
  s["sigma_c_err"] = num(sum.sigma_c.err);
  s["nu"] = num(sum.nu.value);
  s["nu_err"] = num(sum.nu.err);
  s["beta_over_nu"] = num(sum.beta_over_nu.value);
  s["beta_over_nu_err"] = num(sum.beta_over_nu.err);
  s["n_good_fits"] = sum.n_good;

  const BootstrapResult bs = bootstrap_fit(trials, est, best, so, opt.bootstrap_resamples, seed);
  out["bootstrap"]["sigma_c"] = interval(bs.interval[0]);
  out["bootstrap"]["nu"] = interval(bs.interval[1]);
  out["bootstrap"]["beta_over_nu"] = interval(bs.interval[2]);
  if (out["bootstrap"]["sigma_c"].is_null()) {
    warnings.push_back(
        fmt::format("{}: bootstrap refits converged in {} of {} resamples (less "
                    "than half): intervals are null",
                    label, bs.n_ok, bs.n_resamples));
  }

  std::vector<ScalingPoint> sel;
  for (std::size_t i : best.selected) sel.push_back(pts[i]);
  const HHResult hh = minimise_hh(sel, best.fit.p);
  if (!hh.converged) {
    warnings.push_back(fmt::format("{}: Houdayer-Hartmann minimisation did not converge", label));
    return out;
  }
  out["hh_quality"] = {{"sigma_c", num(hh.sigma_c)},
                       {"nu", num(hh.nu)},
                       {"beta_over_nu", num(hh.beta_over_nu)},
                       {"S", num(hh.S)},
                       {"sigma_c_err", num(hh.sigma_c_err)},
                       {"nu_err", num(hh.nu_err)},
                       {"beta_over_nu_err", num(hh.beta_over_nu_err)}};
  return out;
}

}  // namespace ys::analysis
