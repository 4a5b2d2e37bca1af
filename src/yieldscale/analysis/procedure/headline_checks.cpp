// The headline's checks (docs/analysis-json.md "Warnings"): each compares the estimate with
// something that should agree with it and warns when it does not.
#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "yieldscale/analysis/fit/reference_check.hpp"
#include "yieldscale/analysis/procedure/headline_steps.hpp"

namespace ys::analysis::headline_steps {

namespace {

// "[lo, hi]", with "<" / ">" for an open side, "not determined" without an interval.
std::string interval_text(const std::array<double, 2>& i, const std::array<bool, 2>& open) {
  if (!std::isfinite(i[0]) || !std::isfinite(i[1])) return "not determined";
  return fmt::format("[{}{:.3g}, {:.3g}{}]", open[0] ? "<" : "", i[0], i[1], open[1] ? ">" : "");
}

// The headline's combined error of value k, the fit's where there is none.
double err_or_fit(const Context& x, std::size_t k) {
  return std::isfinite(x.u[k].err) ? x.u[k].err : x.fit_err[k];
}

// The half-width the reader sees: of the 68 % interval (with the profile's), NaN when that is not
// determined or open on a side.
double seen_half(const Uncertainty& q) {
  if (q.open68[0] || q.open68[1]) return kNaN;
  return 0.5 * (q.i68[1] - q.i68[0]);
}

// The window of the headline's X_max with the largest L_min that still spans rule.min_sizes sizes
// (converged, settled, dof >= 1).
std::optional<std::size_t> drift_window_of(const Context& x) {
  std::optional<std::size_t> far;
  for (std::size_t w = 0; w < x.scan.size(); ++w) {
    const ScanEntry& e = x.scan[w];
    if (e.x_max != x.h.x_max || e.L_min <= x.h.L_min || !e.fit.converged || !e.settled ||
        e.fit.dof < 1)
      continue;
    std::set<int> sizes;
    for (std::size_t i : e.selected) sizes.insert(x.pts[i].L);
    if (static_cast<int>(sizes.size()) < x.in.rule.min_sizes) continue;
    if (!far || e.L_min > x.scan[*far].L_min) far = w;
  }
  return far;
}

}  // namespace

// The fit's own error against the bootstrap's: a factor of 2 either way says one of them
// misdescribes the data (issue #32).
void fit_bootstrap_check(Context& x) {
  std::string which;
  for (std::size_t k = 0; k < 3; ++k) {
    const double a = x.fit_err[k], b = x.u[k].stat;
    if (std::isfinite(a) && std::isfinite(b) && a > 0.0 && b > 0.0 &&
        std::max(a / b, b / a) > 2.0) {
      which += fmt::format("{}{} (fit {:.2g}, bootstrap {:.2g})", which.empty() ? "" : ", ",
                           kNames[k], a, b);
    }
  }
  if (!which.empty()) {
    x.warn(WarningCode::fit_bootstrap_disagree, {x.in.label, which});
  }
}

// The model-light Sigma_c against the headline.
void model_light_check(Context& x) {
  if (!x.in.curvature || !std::isfinite(x.in.curvature->sigma_c)) return;
  const auto& cv = *x.in.curvature;
  const double e_c = cv.i68.determined ? cv.i68.half : kNaN;
  const double e_h = err_or_fit(x, 0);
  const double e = std::hypot(e_c, e_h);
  if (std::isfinite(e) && std::abs(cv.sigma_c - x.v[0]) > 2.0 * e) {
    x.warn(WarningCode::model_light_disagrees,
           {x.in.label, cv.L1, cv.L2, cv.L3, cv.sigma_c, e_c, x.v[0], e_h});
  }
}

// The fit's quality and Sigma_c at the sampled range's edge.
void fit_quality_check(Context& x) {
  const ScanEntry& h = x.h;
  const double p_fit = gsl_cdf_chisq_Q(h.fit.chi2, h.fit.dof);
  x.out.window_p_value = p_fit;
  if (p_fit < 0.01) {
    x.warn(WarningCode::poor_fit, {x.in.label, h.fit.chi2, h.fit.dof, p_fit});
  }
  const SigmaRange& range = x.range;
  const double e_sc = err_or_fit(x, 0);
  if (x.v[0] - e_sc <= range.lo || x.v[0] + e_sc >= range.hi) {
    x.warn(WarningCode::sigma_c_at_edge, {x.in.label, x.v[0], e_sc, range.lo, range.hi});
  }
}

// The exponents not determined, and nu against the disorder bound.
void exponent_checks(Context& x) {
  const auto& v = x.v;
  const auto& u = x.u;
  const double e_nu = err_or_fit(x, 1);
  const double h_nu = std::isfinite(seen_half(u[1])) ? seen_half(u[1]) : x.fit_err[1];
  const double e_b = std::isfinite(seen_half(u[2])) ? seen_half(u[2]) : x.fit_err[2];
  if (!(h_nu <= 0.5 * v[1]) || u[1].open68[0] || u[1].open68[1]) {
    x.warn(WarningCode::nu_undetermined, {x.in.label, v[1], interval_text(u[1].i68, u[1].open68)});
  }
  // The Chayes-Chayes-Fisher-Spencer bound: where quenched disorder drives the transition (the
  // packing is the disorder), the finite-size correlation-length exponent obeys nu >= 2/d. A
  // headline nu more than two errors below 2/d is not that exponent: the window measures a
  // crossover (for example the onset of flow of the largest sizes), or sizes short of the
  // asymptotic regime. Only where the sizes are d-dimensional (bound_dim > 0).
  if (x.in.bound_dim > 0 && std::isfinite(e_nu)) {
    const double bound = 2.0 / x.in.bound_dim;
    if (v[1] + 2.0 * e_nu < bound) {
      x.warn(WarningCode::nu_below_bound, {x.in.label, v[1], e_nu, bound});
    }
  }
  if (!(e_b <= 0.5 * std::max(std::abs(v[2]), 0.5)) || u[2].open68[0] || u[2].open68[1]) {
    x.warn(WarningCode::beta_over_nu_undetermined, {x.in.label, v[2], e_b});
  }
}

// The acceptable windows disagreeing beyond statistics.
void systematic_check(Context& x) {
  if (!x.have_boot) return;
  std::string which;
  for (std::size_t k = 0; k < 3; ++k) {
    if (x.u[k].sys > 2.0 * x.u[k].stat) {
      which += fmt::format("{}{} (sys {:.2g} > stat {:.2g})", which.empty() ? "" : ", ", kNames[k],
                           x.u[k].sys, x.u[k].stat);
    }
  }
  if (!which.empty()) {
    x.warn(WarningCode::systematic_dominates, {x.in.label, which});
  }
}

// Corrections to scaling: the headline against the window of the same X_max with the largest
// L_min that still spans rule.min_sizes sizes. The difference's spread is its standard deviation
// over the bootstrap of the whole procedure (both windows fitted on the same resamples, so their
// correlation is in it); a shift beyond kDriftSigmas of it in any critical value says the
// smallest sizes pull the estimate.
void drift_check(Context& x) {
  if (!x.have_boot) return;
  constexpr double kDriftSigmas = 2.5;
  const std::optional<std::size_t> far = drift_window_of(x);
  if (!far) return;
  const ScanEntry& f = x.scan[*far];
  const auto vf = critical_values(f.fit.p);
  std::string which;
  for (std::size_t k = 0; k < 3; ++k) {
    const double sd = x.diff_spread[*far][k];
    if (std::isfinite(sd) && sd > 0.0 && std::abs(vf[k] - x.v[k]) > kDriftSigmas * sd) {
      which += fmt::format("{}{} {:.4g} -> {:.4g} ({:.1f} sd)", which.empty() ? "" : ", ",
                           kNames[k], x.v[k], vf[k], std::abs(vf[k] - x.v[k]) / sd);
    }
  }
  x.out.drift_window = WindowId{f.x_max, f.L_min};
  if (!which.empty()) {
    x.warn(WarningCode::finite_size_drift, {x.in.label, x.h.L_min, f.L_min, x.h.x_max, which});
  }
}

// Houdayer-Hartmann, which does not assume a polynomial g.
void hh_check(Context& x) {
  const HeadlineInputs& in = x.in;
  if (!in.hh || !in.hh->converged) return;
  const std::array<double, 3> hv{in.hh->sigma_c, in.hh->nu, in.hh->beta_over_nu};
  std::string which;
  for (std::size_t k = 0; k < 2; ++k) {
    const double e = std::hypot(err_or_fit(x, k), in.hh_err[k]);
    if (std::isfinite(e) && std::abs(hv[k] - x.v[k]) > 2.0 * e) {
      which +=
          fmt::format("{}{} {:.4g} vs {:.4g}", which.empty() ? "" : ", ", kNames[k], hv[k], x.v[k]);
    }
  }
  if (!which.empty()) {
    x.warn(WarningCode::hh_disagrees, {in.label, which});
  }
}

// The paper's values on the same points.
void reference_comparison(Context& x) {
  const HeadlineInputs& in = x.in;
  if (!in.reference) return;
  const auto ref = fixed_values_fit(x.sel, *in.reference);
  if (!ref) return;
  const ScanEntry& h = x.h;
  ReferenceComparison rc;
  rc.scale = std::max(1.0, h.fit.chi2 / h.fit.dof);
  rc.delta_chi2 = (ref->chi2 - h.fit.chi2) / rc.scale;
  rc.p_value = gsl_cdf_chisq_Q(std::max(rc.delta_chi2, 0.0), 3.0);
  rc.chi2_fixed = ref->chi2;
  rc.chi2_fit = h.fit.chi2;
  rc.reference = *in.reference;
  x.out.reference_comparison = rc;
  if (rc.p_value > 0.05) {
    x.warn(WarningCode::paper_values_indistinguishable,
           {in.label, rc.reference[0], rc.reference[1], rc.reference[2], x.sel.size(),
            rc.delta_chi2, rc.p_value});
  }
}

// The points of the headline window: mostly censored, or failing the exponential test.
void point_checks(Context& x) {
  const HeadlineInputs& in = x.in;
  if (!in.flags) return;
  const ScanEntry& h = x.h;
  std::string censored;
  int n_censored = 0, n_gof = 0, n_tested = 0;
  for (std::size_t i : h.selected) {
    const PointFlags& f = (*in.flags)[i];
    if (f.censored_fraction > 0.5) {
      censored += fmt::format("{}L={} Sigma={:.4g} ({:.0f} %)", censored.empty() ? "" : ", ",
                              x.pts[i].L, x.pts[i].sigma, 100.0 * f.censored_fraction);
      ++n_censored;
    }
    if (std::isfinite(f.gof_p)) {
      ++n_tested;
      n_gof += f.gof_p < 0.01 ? 1 : 0;
    }
  }
  if (n_censored > 0) {
    x.warn(WarningCode::censoring_dominated, {in.label, n_censored, h.selected.size(), censored});
  }
  if (n_gof >= 2 && n_gof > 0.05 * n_tested) {
    x.warn(WarningCode::exponential_test_failed, {in.label, n_gof, n_tested, 0.01 * n_tested});
  }
}

}  // namespace ys::analysis::headline_steps
