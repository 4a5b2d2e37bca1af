#include "yieldscale/analysis/headline.hpp"

#include <optional>
#include <set>

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "yieldscale/analysis/fss_entry.hpp"
#include "yieldscale/analysis/gsl_errors.hpp"
#include "yieldscale/analysis/json_util.hpp"
#include "yieldscale/analysis/profile_likelihood.hpp"
#include "yieldscale/analysis/reference_check.hpp"

namespace ys::analysis {

namespace {

constexpr const char* kNames[3] = {"Sigma_c", "nu", "beta/nu"};
constexpr const char* kKeys[3] = {"sigma_c", "nu", "beta_over_nu"};
// The 1-dof chi2 95 % point: the correction_to_scaling significance threshold.
constexpr double kCorrectionDeltaChi2 = 3.841458820694124;

nlohmann::json pair_json(const std::array<double, 2>& v) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return nullptr;
  return {v[0], v[1]};
}

nlohmann::json uncertainty_json(const Uncertainty& u) {
  return {{"value", num(u.value)},
          {"stat", num(u.stat)},
          {"sys", num(u.sys)},
          {"err", num(u.err)},
          {"interval_68", pair_json(u.i68)},
          {"interval_95", pair_json(u.i95)},
          {"open_68", {u.open68[0], u.open68[1]}},
          {"open_95", {u.open95[0], u.open95[1]}},
          {"determined", std::isfinite(u.i68[0]) && !u.open68[0] && !u.open68[1]},
          {"bootstrap_interval_68", pair_json(u.boot68)},
          {"bootstrap_interval_95", pair_json(u.boot95)}};
}

// "have too few dof" -> "has too few dof" (one window).
std::string singular(const std::string& phrase) {
  for (const auto& [pl, sg] : {std::pair<const char*, const char*>{"have ", "has "},
                               {"are ", "is "},
                               {"span ", "spans "}}) {
    if (phrase.rfind(pl, 0) == 0) return sg + phrase.substr(std::string(pl).size());
  }
  return phrase;
}

// "3 did not converge, 2 ran away, ..." from the rejection codes.
std::string reason_counts(const std::vector<Rejection>& codes) {
  std::map<std::string, int> n;
  for (Rejection r : codes)
    if (r != Rejection::none) ++n[rejection_phrase(r)];
  std::string out;
  for (const auto& [k, c] : n) {
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", c, c == 1 ? singular(k) : k);
  }
  return out;
}

// What would most likely give a headline, from why the windows (or, in the bootstrap, the
// headline window) were not acceptable: the most frequent reason decides.
std::string what_to_add(const std::map<std::string, int>& by_code) {
  std::string top;
  int n = 0;
  for (const auto& [code, c] : by_code) {
    if (c > n) {
      top = code;
      n = c;
    }
  }
  if (top == "not_fitted" || top == "too_few_dof") {
    return "add stresses near the estimate (more points inside |Sigma - Sigma_c| <= X_max "
           "Sigma_c) or another size";
  }
  if (top == "too_few_sizes") return "add a size (the rule needs windows spanning 3 sizes)";
  if (top == "not_settled") {
    return "add stresses near Sigma_c (a point on the window's edge moves Sigma_c back and forth)";
  }
  if (top == "chi2_too_large") {
    return "add trials per point or larger sizes (the scaling form does not describe the points "
           "within their errors)";
  }
  if (top.rfind("runaway", 0) == 0) {
    return "add stresses on both sides of the estimate and trials per point (the fits run away)";
  }
  if (top == "not_converged" || top == "errors_not_finite") {
    return "add trials per point (the fits do not converge)";
  }
  return "add trials per point";
}

double std_dev(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// "[lo, hi]", with "<" / ">" for an open side, "not determined" without an interval.
std::string interval_text(const std::array<double, 2>& i, const std::array<bool, 2>& open) {
  if (!std::isfinite(i[0]) || !std::isfinite(i[1])) return "not determined";
  return fmt::format("[{}{:.3g}, {:.3g}{}]", open[0] ? "<" : "", i[0], i[1], open[1] ? ">" : "");
}

// docs/analysis-plan.md step 5: "measured", "interval" (closed but wider than the exponent's
// threshold), "bounded" (open on one side) or "not determined".
std::string value_status(const Uncertainty& u, double v, std::size_t k) {
  if (!std::isfinite(u.i68[0]) || !std::isfinite(u.i68[1])) return "not determined";
  if (u.open68[0] && u.open68[1]) return "not determined";
  if (u.open68[0] || u.open68[1]) return "bounded";
  const double half = 0.5 * (u.i68[1] - u.i68[0]);
  if (k == 1 && !(half <= 0.5 * v)) return "interval";
  if (k == 2 && !(half <= 0.5 * std::max(std::abs(v), 0.5))) return "interval";
  return "measured";
}

void warn(std::vector<Warning>& w, const std::string& code, bool model, std::string msg) {
  w.push_back({code, std::move(msg), model});
}

}  // namespace

Uncertainty combine_uncertainty(double value, const std::vector<double>& boot, double sys,
                                int n_total) {
  Uncertainty u;
  u.value = value;
  u.sys = sys;
  const int n = n_total < 0 ? static_cast<int>(boot.size()) : n_total;
  const SelectionFree s68 = selection_free_interval(boot, n, 0.68);
  const SelectionFree s95 = selection_free_interval(boot, n, 0.95);
  u.stat = s68.half;
  u.stat95 = s95.half;
  if (s68.determined) u.boot68 = {s68.lo, s68.hi};
  if (s95.determined) u.boot95 = {s95.lo, s95.hi};
  if (!std::isfinite(sys)) return u;
  if (std::isfinite(u.stat)) {
    u.err = std::hypot(u.stat, sys);
    u.i68 = {value - u.err, value + u.err};
  }
  if (std::isfinite(u.stat95)) {
    const double e95 = std::hypot(u.stat95, 1.96 * sys);
    u.i95 = {value - e95, value + e95};
  }
  return u;
}

namespace {

void widen_one(std::array<double, 2>& i, std::array<bool, 2>& open,
               const std::array<double, 2>& boot, const std::array<double, 2>& prof,
               bool prof_open_lo, bool prof_open_hi, double lower_bound) {
  if (!std::isfinite(i[0]) || !std::isfinite(i[1])) return;  // not determined stays so
  for (const auto& o : {boot, prof}) {
    if (std::isfinite(o[0])) i[0] = std::min(i[0], o[0]);
    if (std::isfinite(o[1])) i[1] = std::max(i[1], o[1]);
  }
  open[0] = open[0] || prof_open_lo;
  open[1] = open[1] || prof_open_hi;
  if (i[0] <= lower_bound) {
    i[0] = lower_bound;
    open[0] = true;
  }
}

}  // namespace

void widen_to_profile(Uncertainty& u, const Profile1D& p, double lower_bound) {
  widen_one(u.i68, u.open68, u.boot68, p.i68, p.open_lo68, p.open_hi68, lower_bound);
  widen_one(u.i95, u.open95, u.boot95, p.i95, p.open_lo95, p.open_hi95, lower_bound);
}

std::string correction_rejection(const CorrectionFit& cf, const std::vector<ScalingPoint>& sel,
                                 const SigmaRange& range, const WindowRule& rule) {
  if (!cf.fit.converged || !std::isfinite(cf.c) || !std::isfinite(cf.c_err) || !(cf.c_err > 0.0)) {
    return "the corrected fit did not converge";
  }
  if (is_runaway(cf.fit, range, rule)) {
    return "runaway: the corrected fit's Sigma_c, nu or beta/nu is outside the window rule's "
           "ranges";
  }
  // A correction must stay smaller than the leading term at every fitted size. Beyond it the fit
  // has left the correction regime: for |c| -> infinity log(1 + c L^-omega) -> log|c| - omega
  // log L, which is a0 and beta/nu shifted by omega, the degenerate direction of the 8-parameter
  // fit, not a correction.
  int l_min = sel.empty() ? 1 : sel[0].L;
  for (const auto& q : sel) l_min = std::min(l_min, q.L);
  const double size = std::abs(cf.c) * std::pow(static_cast<double>(std::max(l_min, 1)), -cf.omega);
  if (!(size <= kCorrectionMaxSize)) {
    return fmt::format(
        "runaway: |c| L_min^-omega = {:.3g} > {:g} at L_min = {} (c = {:.3g}): the correction "
        "would exceed the leading term",
        size, kCorrectionMaxSize, l_min, cf.c);
  }
  return "";
}

std::string headline_rule_text(const WindowRule& r) {
  return fmt::format(
      "acceptable windows: converged fit with finite errors, a point selection that is a fixed "
      "point, >= {} "
      "sizes, dof >= {}, chi2/n < {}, Sigma_c inside the sampled Sigma range, {} <= nu <= {}, "
      "{} <= beta/nu <= {}; headline: the acceptable window with the most dof (then larger "
      "X_max, smaller L_min) among those agreeing with every acceptable neighbouring window "
      "within {} standard errors; stat: bootstrap over trials of the whole procedure, resamples "
      "without a headline counted outside every interval; sys: spread over the acceptable "
      "windows and fixed points beyond statistics; intervals never narrower than the profile "
      "likelihood (docs/analysis-plan.md)",
      r.min_sizes, r.min_dof, r.good_chi2_max, r.nu_min, r.nu_max, r.bn_min, r.bn_max,
      r.agree_sigmas);
}

namespace {

// The headline of one (geometry, dim) as it is assembled: the inputs, the headline window, the
// values and their uncertainties, and the block and warnings being written. Each step below
// reads it and adds its part of analysis.json "headline" and its warnings, in this order.
struct HeadlineContext {
  const HeadlineInputs& in;
  const std::vector<ScanEntry>& scan;
  const std::vector<ScalingPoint>& pts;
  const ScanEntry& h;
  nlohmann::json& out;
  std::vector<Warning>& warnings;
  std::array<double, 3> v{}, fit_err{};
  // Per scan window (then per other fixed point), the spread of its difference from the headline.
  std::vector<std::array<double, 3>> diff_spread{};
  std::array<Uncertainty, 3> u{};
  bool have_boot = false;
  SigmaRange range{};
  std::vector<ScalingPoint> sel{};  // the headline window's points
};

// Why there is no headline, by code, and what to add.
void no_headline(const HeadlineInputs& in, nlohmann::json& out, std::vector<Warning>& warnings) {
  const auto& scan = *in.scan;
  const WindowChoice& c = *in.choice;
  const std::string& label = in.label;
  const std::string why =
      fmt::format("no headline estimate: none of the {} scan windows is acceptable ({})",
                  scan.size(), scan.empty() ? "no window could be formed" : reason_counts(c.codes));
  std::map<std::string, int> by_code;
  for (Rejection r : c.codes)
    if (r != Rejection::none) ++by_code[rejection_code(r)];
  out["reason"] = why;
  out["rejections"] = by_code;
  out["hint"] = what_to_add(by_code);
  warn(warnings, "no_acceptable_window", true,
       fmt::format("{}: {}; to get one, {}", label, why, what_to_add(by_code)));
}

// The systematic part: the spread of the other acceptable windows and of the headline window's
// other acceptable fixed points beyond statistics (window_rule.hpp systematic_spread); writes
// "other_fixed_points".
std::array<double, 3> systematic_part(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const auto& scan = x.scan;
  const auto& pts = x.pts;
  const WindowChoice& c = *in.choice;
  nlohmann::json& out = x.out;
  // The statistical spread of each window's difference from the headline: its standard
  // deviation over the bootstrap (at least 20 resamples with both windows fitted), else from the
  // fit errors.
  auto& diff_spread = x.diff_spread;
  diff_spread.assign(scan.size(), {kNaN, kNaN, kNaN});
  if (in.boot && in.boot->window_diffs.size() == scan.size()) {
    for (std::size_t w = 0; w < scan.size(); ++w) {
      for (std::size_t k = 0; k < 3; ++k) {
        const auto& d = in.boot->window_diffs[w][k];
        if (d.size() >= 20) diff_spread[w][k] = std_dev(d);
      }
    }
  }
  // The headline window's other acceptable fixed points join the acceptable windows (their
  // spread from the fit errors).
  std::vector<ScanEntry> with_fixed = scan;
  WindowChoice c_fixed = c;
  nlohmann::json fixed_json = nlohmann::json::array();
  for (const ScanEntry& e : in.other_fixed_points) {
    const std::string why = rejection(e, pts, sigma_range(pts), in.rule);
    nlohmann::json j = scan_entry_json(e);
    j["acceptable"] = why.empty();
    j["rejected"] = why.empty() ? nlohmann::json(nullptr) : nlohmann::json(why);
    fixed_json.push_back(j);
    if (!why.empty()) continue;
    with_fixed.push_back(e);
    c_fixed.accepted.push_back(with_fixed.size() - 1);
  }
  out["other_fixed_points"] = fixed_json;
  diff_spread.resize(with_fixed.size(), {kNaN, kNaN, kNaN});
  return systematic_spread(with_fixed, c_fixed, diff_spread);
}

// The statistical part and the intervals of the three values (docs/analysis-plan.md step 4):
// "sigma_c", "nu", "beta_over_nu", "bootstrap", and the reason when there is no interval.
void uncertainties(HeadlineContext& x, const std::array<double, 3>& sys) {
  const HeadlineInputs& in = x.in;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& fit_err = x.fit_err;
  auto& u = x.u;
  // No selection in the uncertainty (issue #32): every resample counts, those that gave no
  // headline as lying outside every interval (combine_uncertainty's n_total).
  x.have_boot = in.boot && in.boot->n_resamples > 0;
  const bool have_boot = x.have_boot;
  const int n_total = have_boot ? in.boot->n_resamples : 0;
  const Profile1D* prof[3] = {nullptr, nullptr, nullptr};
  if (in.profile && in.profile->ok) {
    prof[0] = &in.profile->sigma_c;
    prof[1] = &in.profile->nu;
    prof[2] = &in.profile->beta_over_nu;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    u[k] = combine_uncertainty(v[k], have_boot ? in.boot->values[k] : std::vector<double>{}, sys[k],
                               n_total);
    if (prof[k]) widen_to_profile(u[k], *prof[k], k == 1 ? 0.0 : -INFINITY);
    out[kKeys[k]] = uncertainty_json(u[k]);
    out[kKeys[k]]["fit_err"] = num(fit_err[k]);
    if (prof[k]) {
      out[kKeys[k]]["profile_interval_68"] = pair_json(prof[k]->i68);
      out[kKeys[k]]["profile_interval_95"] = pair_json(prof[k]->i95);
      out[kKeys[k]]["profile_open_68"] = {prof[k]->open_lo68, prof[k]->open_hi68};
      out[kKeys[k]]["profile_open_95"] = {prof[k]->open_lo95, prof[k]->open_hi95};
    }
  }
  if (in.boot) {
    out["bootstrap"] = {
        {"n_resamples", in.boot->n_resamples},
        {"n_ok", in.boot->n_ok},
        {"failed_counted_outside", true},
        {"failures", in.boot->failures},
        {"same_window_fraction",
         in.boot->n_ok > 0 ? num(static_cast<double>(in.boot->n_same_window) / in.boot->n_ok)
                           : nlohmann::json(nullptr)}};
  }
  if (!have_boot) {
    out["reason"] = std::string(
        "bootstrap switched off (--bootstrap 0): no statistical uncertainty, no interval");
    warn(warnings, "bootstrap_failed", true, label + ": " + out["reason"].get<std::string>());
  } else if (!std::isfinite(u[0].i68[0])) {
    out["reason"] = fmt::format(
        "the whole procedure gave a headline in only {} of {} bootstrap resamples; the others "
        "count as outside every interval, so no 68 % interval holds its coverage: Sigma_c is "
        "not determined (the profile likelihood on the headline window is shown beside it); "
        "to determine it, {}",
        in.boot->n_ok, in.boot->n_resamples, what_to_add(in.boot->failures));
    out["hint"] = what_to_add(in.boot->failures);
    warn(warnings, "bootstrap_failed", true, label + ": " + out["reason"].get<std::string>());
  } else if (!std::isfinite(u[0].i95[0])) {
    warn(warnings, "interval_95_not_determined", true,
         fmt::format("{}: the whole procedure gave a headline in {} of {} bootstrap resamples: "
                     "fewer than 95 %, so there is no 95 % interval",
                     label, in.boot->n_ok, in.boot->n_resamples));
  }
}

// The fit's error against the bootstrap's, the model-light Sigma_c against the headline, each
// value's status and the fit's parameter correlation.
void cross_checks(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& fit_err = x.fit_err;
  const auto& u = x.u;
  // The fit's own error against the bootstrap's: a factor of 2 either way says one of them
  // misdescribes the data (issue #32).
  {
    std::string which;
    for (std::size_t k = 0; k < 3; ++k) {
      const double a = fit_err[k], b = u[k].stat;
      if (std::isfinite(a) && std::isfinite(b) && a > 0.0 && b > 0.0 &&
          std::max(a / b, b / a) > 2.0) {
        which += fmt::format("{}{} (fit {:.2g}, bootstrap {:.2g})", which.empty() ? "" : ", ",
                             kNames[k], a, b);
      }
    }
    if (!which.empty()) {
      warn(warnings, "fit_bootstrap_disagree", true,
           fmt::format("{}: the fit's error and the bootstrap's differ by more than a factor of 2 "
                       "for {}: the interval takes the wider of the two descriptions",
                       label, which));
    }
  }
  // The model-light Sigma_c against the headline.
  if (in.curvature && std::isfinite(in.curvature->sigma_c)) {
    const auto& cv = *in.curvature;
    const double e_c = cv.i68.determined ? cv.i68.half : kNaN;
    const double e_h = std::isfinite(u[0].err) ? u[0].err : fit_err[0];
    const double e = std::hypot(e_c, e_h);
    if (std::isfinite(e) && std::abs(cv.sigma_c - v[0]) > 2.0 * e) {
      warn(warnings, "model_light_disagrees", true,
           fmt::format("{}: the model-light Sigma_c (curvature sign change of L = {}, {}, {}) = "
                       "{:.4g} +- {:.2g} disagrees with the headline {:.4g} +- {:.2g} by more "
                       "than two combined errors",
                       label, cv.L1, cv.L2, cv.L3, cv.sigma_c, e_c, v[0], e_h));
    }
  }
  for (std::size_t k = 0; k < 3; ++k) out[kKeys[k]]["status"] = value_status(u[k], v[k], k);
  out["parameter_correlation"] = {{"names", {"sigma_c", "nu", "beta_over_nu"}},
                                  {"matrix", num_array({h.fit.corr.begin(), h.fit.corr.end()})}};
}

// The fit's quality, Sigma_c at the sampled range's edge, the exponents not determined, and
// nu against the disorder bound.
void fit_quality_checks(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& fit_err = x.fit_err;
  const auto& u = x.u;
  // Fit quality of the headline window.
  const double p_fit = gsl_cdf_chisq_Q(h.fit.chi2, h.fit.dof);
  out["window"]["p_value"] = num(p_fit);
  if (p_fit < 0.01) {
    warn(warnings, "poor_fit", true,
         fmt::format("{}: the scaling form does not describe the headline window within the errors "
                     "(chi2 = {:.1f} for {} dof, p = {:.2g}); the errors are scaled by "
                     "sqrt(chi2/n) but the cubic g may be the wrong shape",
                     label, h.fit.chi2, h.fit.dof, p_fit));
  }
  // Sigma_c at the edge of the sampled range.
  const SigmaRange& range = x.range;
  const double e_sc = std::isfinite(u[0].err) ? u[0].err : fit_err[0];
  if (v[0] - e_sc <= range.lo || v[0] + e_sc >= range.hi) {
    warn(warnings, "sigma_c_at_edge", true,
         fmt::format("{}: Sigma_c = {:.4g} +- {:.2g} reaches the edge of the sampled Sigma range "
                     "[{:.4g}, {:.4g}]: sample beyond it before trusting Sigma_c",
                     label, v[0], e_sc, range.lo, range.hi));
  }
  // Exponents not determined.
  const double e_nu = std::isfinite(u[1].err) ? u[1].err : fit_err[1];
  // The half-width the reader sees: of the 68 % interval (with the profile's), NaN when that is
  // not determined or open on a side.
  auto seen_half = [](const Uncertainty& q) {
    if (q.open68[0] || q.open68[1]) return kNaN;
    return 0.5 * (q.i68[1] - q.i68[0]);
  };
  const double h_nu = std::isfinite(seen_half(u[1])) ? seen_half(u[1]) : fit_err[1];
  const double e_b = std::isfinite(seen_half(u[2])) ? seen_half(u[2]) : fit_err[2];
  if (!(h_nu <= 0.5 * v[1]) || u[1].open68[0] || u[1].open68[1]) {
    warn(warnings, "nu_undetermined", false,
         fmt::format("{}: nu = {:.3g}, 68 % interval {}: the data do not determine nu (open, or "
                     "half-width above half its value)",
                     label, v[1], interval_text(u[1].i68, u[1].open68)));
  }
  // The Chayes-Chayes-Fisher-Spencer bound: where quenched disorder drives the transition (the
  // packing is the disorder), the finite-size correlation-length exponent obeys nu >= 2/d. A
  // headline nu more than two errors below 2/d is not that exponent: the window measures a
  // crossover (for example the onset of flow of the largest sizes), or sizes short of the
  // asymptotic regime. Only where the sizes are d-dimensional (bound_dim > 0).
  if (in.bound_dim > 0 && std::isfinite(e_nu)) {
    const double bound = 2.0 / in.bound_dim;
    if (v[1] + 2.0 * e_nu < bound) {
      warn(warnings, "nu_below_bound", true,
           fmt::format("{}: nu = {:.3g} +- {:.2g} lies more than two errors below the bound "
                       "nu >= 2/d = {:.3g} for transitions in disordered systems (Chayes et al. "
                       "1986): the headline window is not the critical scaling regime",
                       label, v[1], e_nu, bound));
    }
  }
  if (!(e_b <= 0.5 * std::max(std::abs(v[2]), 0.5)) || u[2].open68[0] || u[2].open68[1]) {
    warn(warnings, "beta_over_nu_undetermined", false,
         fmt::format("{}: beta/nu = {:.3g} +- {:.2g}: the data do not determine beta/nu", label,
                     v[2], e_b));
  }
}

// The acceptable windows disagreeing beyond statistics.
void systematic_check(HeadlineContext& x) {
  const std::string& label = x.in.label;
  std::vector<Warning>& warnings = x.warnings;
  const auto& u = x.u;
  const bool have_boot = x.have_boot;
  // Window dependence beyond statistics.
  if (have_boot) {
    std::string which;
    for (std::size_t k = 0; k < 3; ++k) {
      if (u[k].sys > 2.0 * u[k].stat) {
        which += fmt::format("{}{} (sys {:.2g} > stat {:.2g})", which.empty() ? "" : ", ",
                             kNames[k], u[k].sys, u[k].stat);
      }
    }
    if (!which.empty()) {
      warn(warnings, "systematic_dominates", true,
           fmt::format("{}: the acceptable windows disagree by more than twice what statistics "
                       "allows for {}: the scaling form may not hold over the sampled range",
                       label, which));
    }
  }
}

// The drift when the smallest sizes are dropped.
void drift_check(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const auto& scan = x.scan;
  const auto& pts = x.pts;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& diff_spread = x.diff_spread;
  const bool have_boot = x.have_boot;
  // Corrections to scaling: the headline against the window of the same X_max with the largest
  // L_min that still spans rule.min_sizes sizes (converged, settled, dof >= 1). The difference's
  // spread is its standard deviation over the bootstrap of the whole procedure (both windows
  // fitted on the same resamples, so their correlation is in it); a shift beyond
  // kDriftSigmas of it in any critical value says the smallest sizes pull the estimate.
  if (have_boot) {
    constexpr double kDriftSigmas = 2.5;
    std::optional<std::size_t> far;
    for (std::size_t w = 0; w < scan.size(); ++w) {
      const ScanEntry& e = scan[w];
      if (e.x_max != h.x_max || e.L_min <= h.L_min || !e.fit.converged || !e.stable ||
          e.fit.dof < 1)
        continue;
      std::set<int> sizes;
      for (std::size_t i : e.selected) sizes.insert(pts[i].L);
      if (static_cast<int>(sizes.size()) < in.rule.min_sizes) continue;
      if (!far || e.L_min > scan[*far].L_min) far = w;
    }
    if (far) {
      const auto vf = critical_values(scan[*far].fit.p);
      std::string which;
      for (std::size_t k = 0; k < 3; ++k) {
        const double sd = diff_spread[*far][k];
        if (std::isfinite(sd) && sd > 0.0 && std::abs(vf[k] - v[k]) > kDriftSigmas * sd) {
          which += fmt::format("{}{} {:.4g} -> {:.4g} ({:.1f} sd)", which.empty() ? "" : ", ",
                               kNames[k], v[k], vf[k], std::abs(vf[k] - v[k]) / sd);
        }
      }
      out["drift_window"] = {{"x_max", scan[*far].x_max}, {"L_min", scan[*far].L_min}};
      if (!which.empty()) {
        warn(warnings, "finite_size_drift", true,
             fmt::format("{}: dropping the smallest sizes (L_min = {} -> {}, X_max = {}) moves {}: "
                         "corrections to scaling pull the headline, which may be biased",
                         label, h.L_min, scan[*far].L_min, h.x_max, which));
      }
    }
  }
}

// A leading correction to scaling on the headline window's points (not in the bootstrap: once
// on the headline window). The corrected fit adds log(1 + c L^-omega), omega fixed, and starts
// from the headline fit with c = 0. The warning fires when
//  (a) the correction is significant: the likelihood-ratio statistic of the nested fits,
//      delta chi2 = (chi2_headline - chi2_corrected) / max(1, chi2_corrected/dof), exceeds the
//      1-dof 95 % point 3.84 (the scale as for reference_comparison: a poor fit's scatter is not
//      evidence for c); or
//  (b) it moves a critical value by more than the headline's combined error while the move is
//      resolved: |shift| > 2 sqrt(e_corr^2 - e_head^2) with the two fits' errors on the same
//      points (the variance of the difference of nested fits). Without that condition (b) would
//      fire on most exact-model data sets, where the corrected fit is unbiased but much less
//      precise than the headline.
// A corrected fit that did not converge or ran away (the window rule's runaway ranges) gives
// converged = false and no warning.
void correction_check(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& fit_err = x.fit_err;
  const auto& u = x.u;
  const auto& sel = x.sel;
  const SigmaRange& range = x.range;
  {
    const CorrectionFit cf = fit_scaling_correction(sel, h.fit.p, kCorrectionOmega);
    const std::string why_not = correction_rejection(cf, sel, range, in.rule);
    const bool ok = why_not.empty();
    nlohmann::json cj = {
        {"omega", num(cf.omega)},
        {"c", nullptr},
        {"c_err", nullptr},
        {"chi2", nullptr},
        {"dof", cf.fit.dof},
        {"scale", nullptr},
        {"delta_chi2", nullptr},
        {"p_value", nullptr},
        {"sigma_c", nullptr},
        {"nu", nullptr},
        {"beta_over_nu", nullptr},
        {"significant", false},
        {"moves", false},
        {"converged", ok},
        {"reason", why_not.empty() ? nlohmann::json(nullptr) : nlohmann::json(why_not)}};
    if (ok) {
      const auto vc = critical_values(cf.fit.p);
      const auto ec = critical_values(cf.fit.err);
      const double scale = std::max(1.0, cf.fit.chi2 / cf.fit.dof);
      const double d = std::max(0.0, h.fit.chi2 - cf.fit.chi2) / scale;
      const double p = gsl_cdf_chisq_Q(d, 1.0);
      const bool significant = d > kCorrectionDeltaChi2;
      cj["c"] = num(cf.c);
      cj["c_err"] = num(cf.c_err);
      cj["chi2"] = num(cf.fit.chi2);
      cj["scale"] = scale;
      cj["delta_chi2"] = num(d);
      cj["p_value"] = num(p);
      cj["significant"] = significant;
      std::string moved;
      for (std::size_t k = 0; k < 3; ++k) {
        const double shift = vc[k] - v[k];
        const double e_head = std::isfinite(u[k].err) ? u[k].err : fit_err[k];
        const double sd = std::sqrt(std::max(0.0, ec[k] * ec[k] - fit_err[k] * fit_err[k]));
        const bool resolved = std::abs(shift) > 2.0 * sd;
        cj[kKeys[k]] = {{"value", num(vc[k])},
                        {"err", num(ec[k])},
                        {"shift", num(shift)},
                        {"shift_sd", num(sd)}};
        if (std::isfinite(e_head) && std::abs(shift) > e_head && resolved) {
          moved += fmt::format("{}{} by {:.2g} (headline error {:.2g})", moved.empty() ? "" : ", ",
                               kNames[k], shift, e_head);
        }
      }
      cj["moves"] = !moved.empty();
      if (significant || !moved.empty()) {
        std::string why = significant ? fmt::format(
                                            "is significant (delta chi2 = {:.1f} for 1 "
                                            "parameter, p = {:.2g})",
                                            d, p)
                                      : std::string();
        if (!moved.empty()) {
          why += fmt::format("{}moves {}", why.empty() ? "" : " and ", moved);
        }
        warn(warnings, "correction_to_scaling", true,
             fmt::format(
                 "{}: a leading correction to scaling (1 + c L^-{:g}, c = {:.3g} +- {:.2g}) "
                 "on the headline window {}; the corrected fit gives Sigma_c = {:.4g} +- "
                 "{:.2g}, nu = {:.3g} +- {:.2g}, beta/nu = {:.3g} +- {:.2g}: the headline "
                 "may be biased by corrections to scaling",
                 label, cf.omega, cf.c, cf.c_err, why, vc[0], ec[0], vc[1], ec[1], vc[2], ec[2]));
      }
    }
    out["correction_to_scaling"] = cj;
  }
}

void hh_check(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const std::string& label = in.label;
  std::vector<Warning>& warnings = x.warnings;
  const auto& v = x.v;
  const auto& fit_err = x.fit_err;
  const auto& u = x.u;
  // Houdayer-Hartmann, which does not assume a polynomial g.
  if (in.hh && in.hh->converged) {
    const std::array<double, 3> hv{in.hh->sigma_c, in.hh->nu, in.hh->beta_over_nu};
    std::string which;
    for (std::size_t k = 0; k < 2; ++k) {
      const double e = std::hypot(std::isfinite(u[k].err) ? u[k].err : fit_err[k], in.hh_err[k]);
      if (std::isfinite(e) && std::abs(hv[k] - v[k]) > 2.0 * e) {
        which +=
            fmt::format("{}{} {:.4g} vs {:.4g}", which.empty() ? "" : ", ", kNames[k], hv[k], v[k]);
      }
    }
    if (!which.empty()) {
      warn(warnings, "hh_disagrees", true,
           fmt::format(
               "{}: the Houdayer-Hartmann collapse (no polynomial assumed) disagrees with the "
               "headline by more than 2 combined errors ({}): the cubic g may be the wrong "
               "shape",
               label, which));
    }
  }
}

void reference_check_block(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  nlohmann::json& out = x.out;
  std::vector<Warning>& warnings = x.warnings;
  const auto& sel = x.sel;
  // The paper's values on the same points.
  if (in.reference) {
    if (const auto ref = fixed_values_fit(sel, *in.reference)) {
      const double scale = std::max(1.0, h.fit.chi2 / h.fit.dof);
      const double d = (ref->chi2 - h.fit.chi2) / scale;
      const double p = gsl_cdf_chisq_Q(std::max(d, 0.0), 3.0);
      out["reference_comparison"] = {{"chi2_fixed", num(ref->chi2)},
                                     {"chi2_fit", num(h.fit.chi2)},
                                     {"scale", scale},
                                     {"delta_chi2", num(d)},
                                     {"dof", 3},
                                     {"p_value", num(p)},
                                     {"sigma_c", (*in.reference)[0]},
                                     {"nu", (*in.reference)[1]},
                                     {"beta_over_nu", (*in.reference)[2]}};
      if (p > 0.05) {
        warn(warnings, "paper_values_indistinguishable", false,
             fmt::format(
                 "{}: the data do not distinguish the paper's values (Sigma_c = {}, nu = {}, "
                 "beta/nu = {}) from the headline fit: on the same {} points delta chi2 = "
                 "{:.2f} for 3 parameters (p = {:.2g})",
                 label, (*in.reference)[0], (*in.reference)[1], (*in.reference)[2], sel.size(), d,
                 p));
      }
    }
  }
}

void point_checks(HeadlineContext& x) {
  const HeadlineInputs& in = x.in;
  const auto& pts = x.pts;
  const ScanEntry& h = x.h;
  const std::string& label = in.label;
  std::vector<Warning>& warnings = x.warnings;
  // The points of the headline window.
  if (in.flags) {
    std::vector<std::string> censored;
    int n_gof = 0, n_tested = 0;
    for (std::size_t i : h.selected) {
      const PointFlags& f = (*in.flags)[i];
      if (f.censored_fraction > 0.5) {
        censored.push_back(fmt::format("L={} Sigma={:.4g} ({:.0f} %)", pts[i].L, pts[i].sigma,
                                       100.0 * f.censored_fraction));
      }
      if (std::isfinite(f.gof_p)) {
        ++n_tested;
        n_gof += f.gof_p < 0.01 ? 1 : 0;
      }
    }
    if (!censored.empty()) {
      std::string list;
      for (const auto& s : censored) list += (list.empty() ? "" : ", ") + s;
      warn(warnings, "censoring_dominated", false,
           fmt::format("{}: {} of the {} points of the headline window are mostly censored "
                       "(more than half the trials hit gamma_max): {}; their means rest on few "
                       "events and on the exponential form",
                       label, censored.size(), h.selected.size(), list));
    }
    if (n_gof >= 2 && n_gof > 0.05 * n_tested) {
      warn(warnings, "exponential_test_failed", false,
           fmt::format("{}: {} of the {} tested points of the headline window fail the exponential "
                       "test at p < 0.01 (about {:.1f} expected by chance): the mean_mle estimator "
                       "assumes exponential strains",
                       label, n_gof, n_tested, 0.01 * n_tested));
    }
  }
}

}  // namespace

nlohmann::json headline_json(const HeadlineInputs& in, std::vector<Warning>& warnings) {
  const GslErrorsReturned gsl_errors;  // gsl_cdf_chisq_Q of a bad fit: NaN, not an abort
  const auto& scan = *in.scan;
  const auto& pts = *in.pts;
  const WindowChoice& c = *in.choice;
  const std::string& label = in.label;
  nlohmann::json out = {{"sigma_c", nullptr},
                        {"nu", nullptr},
                        {"beta_over_nu", nullptr},
                        {"window", nullptr},
                        {"consistent", false},
                        {"n_acceptable_windows", static_cast<int>(c.accepted.size())},
                        {"n_windows", static_cast<int>(scan.size())},
                        {"bootstrap", nullptr},
                        {"reference_comparison", nullptr},
                        {"rule", headline_rule_text(in.rule)},
                        {"correction_to_scaling", nullptr},
                        {"reason", nullptr},
                        {"hint", nullptr}};
  int n_runaway = 0;
  for (Rejection r : c.codes) n_runaway += is_runaway(r) ? 1 : 0;
  if (n_runaway > 0) {
    warn(warnings, "runaway_fits", false,
         fmt::format("{}: {} of {} scan windows ran away (Sigma_c outside the sampled range or nu, "
                     "beta/nu outside the physical range); they enter no estimate",
                     label, n_runaway, scan.size()));
  }
  if (!c.headline) {
    no_headline(in, out, warnings);
    return out;
  }
  const ScanEntry& h = scan[*c.headline];
  out["window"] = scan_entry_json(h);
  out["consistent"] = c.consistent;
  if (!c.consistent) {
    warn(warnings, "window_not_stable", true,
         fmt::format("{}: no acceptable window agrees with its acceptable neighbours; the headline "
                     "is the one with the most dof (X_max = {}, L_min = {}) and depends on the "
                     "window",
                     label, h.x_max, h.L_min));
  }
  const auto v = critical_values(h.fit.p);
  const auto fit_err = critical_values(h.fit.err);
  HeadlineContext x{in, scan, pts, h, out, warnings, v, fit_err, {}, {}, false, {}, {}};
  x.range = sigma_range(pts);
  for (std::size_t i : h.selected) x.sel.push_back(pts[i]);
  const auto sys = systematic_part(x);
  uncertainties(x, sys);
  cross_checks(x);
  fit_quality_checks(x);
  systematic_check(x);
  drift_check(x);
  correction_check(x);
  hh_check(x);
  reference_check_block(x);
  point_checks(x);
  return out;
}

}  // namespace ys::analysis
