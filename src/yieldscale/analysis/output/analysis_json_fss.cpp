// analysis.json "fss[]": one (geometry, dim)'s scan, summary, bootstrap, profiles and
// Houdayer-Hartmann quality (the headline block: analysis_json_headline.cpp).
#include <fmt/format.h>

#include "yieldscale/analysis/output/analysis_json.hpp"
#include "yieldscale/analysis/output/json_util.hpp"

namespace ys::analysis {

namespace {

const char* kRule =
    "the paper's rule (App. B): mean and half the scatter over good fits (chi2/n < {}) plus the "
    "mean one-standard-deviation error; runaway fits left out. Not the headline estimate";

nlohmann::json summary_json(const FssResult& f) {
  const ScanSummary& sum = f.summary;
  const bool any = sum.n_good > 0;
  auto v = [any](double x) { return any ? num(x) : nlohmann::json(nullptr); };
  return {{"sigma_c", v(sum.sigma_c.value)},
          {"sigma_c_err", v(sum.sigma_c.err)},
          {"nu", v(sum.nu.value)},
          {"nu_err", v(sum.nu.err)},
          {"beta_over_nu", v(sum.beta_over_nu.value)},
          {"beta_over_nu_err", v(sum.beta_over_nu.err)},
          {"n_good_fits", sum.n_good},
          {"n_runaway_excluded", sum.n_runaway},
          {"rule", fmt::format(fmt::runtime(kRule), f.good_chi2_max)}};
}

nlohmann::json interval(const Spread& s) {
  if (!std::isfinite(s.lo) || !std::isfinite(s.hi)) return nullptr;
  return {s.lo, s.hi};
}

nlohmann::json bootstrap_json(const BootstrapSummary& b) {
  nlohmann::json out = {{"n_resamples", b.n_resamples},
                        {"n_ok", b.n_ok},
                        {"procedure", "whole (scan and window choice rerun on every resample)"},
                        {"sigma_c", nullptr},
                        {"nu", nullptr},
                        {"beta_over_nu", nullptr},
                        {"level", 0.68}};
  if (b.interval68) {
    out["sigma_c"] = interval((*b.interval68)[0]);
    out["nu"] = interval((*b.interval68)[1]);
    out["beta_over_nu"] = interval((*b.interval68)[2]);
  }
  return out;
}

nlohmann::json hh_json(const std::optional<HHQuality>& q) {
  nlohmann::json out = {{"sigma_c", nullptr},
                        {"nu", nullptr},
                        {"beta_over_nu", nullptr},
                        {"S", nullptr},
                        {"sigma_c_err", nullptr},
                        {"nu_err", nullptr},
                        {"beta_over_nu_err", nullptr},
                        {"at_bound", false},
                        {"window", nullptr}};
  if (!q) return out;
  const HHBounds& b = q->bounds;
  out["window"] = q->on_headline ? "headline" : "all points";
  out["bounds"] = {{"sigma_c", {b.lo[0], b.hi[0]}},
                   {"nu", {b.lo[1], b.hi[1]}},
                   {"beta_over_nu", {b.lo[2], b.hi[2]}}};
  const HHResult& hh = q->result;
  if (!hh.converged) return out;
  out["sigma_c"] = num(hh.sigma_c);
  out["nu"] = num(hh.nu);
  out["beta_over_nu"] = num(hh.beta_over_nu);
  out["S"] = num(hh.S);
  out["sigma_c_err"] = num(q->err[0]);
  out["nu_err"] = num(q->err[1]);
  out["beta_over_nu_err"] = num(q->err[2]);
  out["sigma_c_err_curvature"] = num(hh.sigma_c_err);
  out["nu_err_curvature"] = num(hh.nu_err);
  out["beta_over_nu_err_curvature"] = num(hh.beta_over_nu_err);
  out["at_bound"] = hh.at_bound;
  return out;
}

nlohmann::json scan_json(const FssResult& f) {
  nlohmann::json out = nlohmann::json::array();
  const WindowChoice& c = f.choice;
  for (std::size_t i = 0; i < f.scan.size(); ++i) {
    nlohmann::json j = to_json(f.scan[i]);
    j["acceptable"] = c.reasons[i].empty();
    j["rejected"] = c.reasons[i].empty() ? nlohmann::json(nullptr) : nlohmann::json(c.reasons[i]);
    j["rejected_code"] = c.codes[i] == Rejection::none ? nlohmann::json(nullptr)
                                                       : nlohmann::json(rejection_code(c.codes[i]));
    j["headline"] = c.headline && *c.headline == i;
    out.push_back(j);
  }
  return out;
}

nlohmann::json warnings_json(const std::vector<Warning>& ws) {
  nlohmann::json out = nlohmann::json::array();
  for (const Warning& w : ws) {
    out.push_back({{"code", w.code_name()}, {"message", w.message()}, {"model", w.model()}});
  }
  return out;
}

}  // namespace

nlohmann::json to_json(const ScanEntry& e) {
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
          {"settled", ok && e.settled},
          {"settled_by_intersection", ok && e.settled_by_intersection},
          {"started_at", v(e.started_at)},
          {"good", e.good}};
}

nlohmann::json to_json(const FssResult& f) {
  nlohmann::json out = {{"geometry", f.geometry},
                        {"dim", f.dim},
                        {"estimator", f.estimator},
                        {"point_correlation", to_json(f.point_correlation)},
                        {"headline", nullptr},
                        {"profile", nullptr},
                        {"model_light", nullptr},
                        {"gp_scaling", nullptr},
                        {"scan", scan_json(f)},
                        {"best", nullptr},
                        {"reference_fit", to_json(f.reference_fit)},
                        {"nu_profile", nullptr},
                        {"summary", summary_json(f)},
                        {"bootstrap", bootstrap_json(f.bootstrap)},
                        {"hh_quality", hh_json(f.hh)},
                        {"warnings", warnings_json(f.warnings)}};
  if (f.no_fit_reason) {
    out["headline"] = {{"reason", *f.no_fit_reason}};
    return out;
  }
  out["headline"] = to_json(f.headline);
  if (f.nu_profile) out["nu_profile"] = to_json(*f.nu_profile);
  if (f.model_light) out["model_light"] = to_json(*f.model_light);
  if (f.gp_scaling) {
    out["gp_scaling"] = gp_scaling_json(*f.gp_scaling);
    out["gp_scaling"]["points"] = fmt::format("the headline window (X_max = {}, L >= {})",
                                              f.profile_window.x_max, f.profile_window.L_min);
  }
  if (f.choice.headline) out["best"] = to_json(f.scan[*f.choice.headline]);
  if (f.profile) {
    out["profile"] = to_json(*f.profile);
    if (f.profile->ok) {
      out["profile"]["window"] = {{"x_max", f.profile_window.x_max},
                                  {"L_min", f.profile_window.L_min}};
    }
  }
  return out;
}

}  // namespace ys::analysis
