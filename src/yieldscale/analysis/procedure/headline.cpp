#include "yieldscale/analysis/procedure/headline.hpp"

#include <fmt/format.h>

#include <map>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"
#include "yieldscale/analysis/procedure/headline_steps.hpp"

namespace ys::analysis {

namespace headline_steps {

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

}  // namespace headline_steps

namespace {

using headline_steps::what_to_add;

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

// Why there is no headline, by code, and what to add.
void no_headline(const HeadlineInputs& in, HeadlineEstimate& out, std::vector<Warning>& warnings) {
  const auto& scan = *in.scan;
  const WindowChoice& c = *in.choice;
  const std::string why =
      fmt::format("no headline estimate: none of the {} scan windows is acceptable ({})",
                  scan.size(), scan.empty() ? "no window could be formed" : reason_counts(c.codes));
  std::map<std::string, int> by_code;
  for (Rejection r : c.codes)
    if (r != Rejection::none) ++by_code[rejection_code(r)];
  out.reason = why;
  out.rejections = by_code;
  out.hint = what_to_add(by_code);
  warnings.push_back({WarningCode::no_acceptable_window, {in.label, why, what_to_add(by_code)}});
}

void runaway_check(const HeadlineInputs& in, std::vector<Warning>& warnings) {
  int n_runaway = 0;
  for (Rejection r : in.choice->codes) n_runaway += is_runaway(r) ? 1 : 0;
  if (n_runaway > 0) {
    warnings.push_back({WarningCode::runaway_fits, {in.label, n_runaway, in.scan->size()}});
  }
}

}  // namespace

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

HeadlineEstimate estimate_headline(const HeadlineInputs& in, std::vector<Warning>& warnings) {
  const GslErrorsReturned gsl_errors;  // gsl_cdf_chisq_Q of a bad fit: NaN, not an abort
  const auto& scan = *in.scan;
  const auto& pts = *in.pts;
  const WindowChoice& c = *in.choice;
  HeadlineEstimate out;
  out.n_acceptable_windows = static_cast<int>(c.accepted.size());
  out.n_windows = static_cast<int>(scan.size());
  out.rule = headline_rule_text(in.rule);
  runaway_check(in, warnings);
  if (!c.headline) {
    no_headline(in, out, warnings);
    return out;
  }
  const ScanEntry& h = scan[*c.headline];
  out.window = h;
  out.consistent = c.consistent;
  if (!c.consistent) {
    warnings.push_back({WarningCode::window_not_stable, {in.label, h.x_max, h.L_min}});
  }
  namespace st = headline_steps;
  st::Context x{
      in, scan, pts,   h,  out, warnings, critical_values(h.fit.p), critical_values(h.fit.err),
      {}, {},   false, {}, {}};
  x.range = sigma_range(pts);
  for (std::size_t i : h.selected) x.sel.push_back(pts[i]);
  const auto sys = st::systematic_part(x);
  st::uncertainties(x, sys);
  st::fit_bootstrap_check(x);
  st::model_light_check(x);
  st::value_statuses(x);
  st::fit_quality_check(x);
  st::exponent_checks(x);
  st::systematic_check(x);
  st::drift_check(x);
  st::correction_check(x);
  st::hh_check(x);
  st::reference_comparison(x);
  st::point_checks(x);
  return out;
}

}  // namespace ys::analysis
