// The headline's uncertainties (docs/analysis-plan.md steps 3-8): the statistical part from the
// bootstrap of the whole procedure, the systematic part from the spread of the acceptable
// windows, the intervals widened to the profile likelihood, and each value's status.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "yieldscale/analysis/procedure/headline.hpp"
#include "yieldscale/analysis/procedure/headline_steps.hpp"

namespace ys::analysis {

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

double std_dev(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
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

// The statistical spread of each window's difference from the headline: its standard deviation
// over the bootstrap (at least 20 resamples with both windows fitted), else NaN (then from the
// fit errors).
std::vector<std::array<double, 3>> window_diff_spread(const HeadlineInputs& in, std::size_t n) {
  std::vector<std::array<double, 3>> spread(n, {kNaN, kNaN, kNaN});
  if (in.boot && in.boot->window_diffs.size() == n) {
    for (std::size_t w = 0; w < n; ++w) {
      for (std::size_t k = 0; k < 3; ++k) {
        const auto& d = in.boot->window_diffs[w][k];
        if (d.size() >= 20) spread[w][k] = std_dev(d);
      }
    }
  }
  return spread;
}

}  // namespace

void widen_to_profile(Uncertainty& u, const Profile1D& p, double lower_bound) {
  widen_one(u.i68, u.open68, u.boot68, p.i68, p.open_lo68, p.open_hi68, lower_bound);
  widen_one(u.i95, u.open95, u.boot95, p.i95, p.open_lo95, p.open_hi95, lower_bound);
}

namespace headline_steps {

// The systematic part: the spread of the other acceptable windows and of the headline window's
// other acceptable fixed points beyond statistics (window_rule.hpp systematic_spread); sets
// `other_fixed_points`.
std::array<double, 3> systematic_part(Context& x) {
  const HeadlineInputs& in = x.in;
  x.diff_spread = window_diff_spread(in, x.scan.size());
  // The headline window's other acceptable fixed points join the acceptable windows (their
  // spread from the fit errors).
  std::vector<ScanEntry> with_fixed = x.scan;
  WindowChoice c_fixed = *in.choice;
  for (const ScanEntry& e : in.other_fixed_points) {
    const std::string why = rejection(e, x.pts, sigma_range(x.pts), in.rule);
    x.out.other_fixed_points.push_back({e, why});
    if (!why.empty()) continue;
    with_fixed.push_back(e);
    c_fixed.accepted.push_back(with_fixed.size() - 1);
  }
  x.diff_spread.resize(with_fixed.size(), {kNaN, kNaN, kNaN});
  return systematic_spread(with_fixed, c_fixed, x.diff_spread);
}

// The statistical part and the intervals of the three values (docs/analysis-plan.md step 4),
// the bootstrap's counts, and the reason when there is no interval.
void uncertainties(Context& x, const std::array<double, 3>& sys) {
  const HeadlineInputs& in = x.in;
  // No selection in the uncertainty (issue #32): every resample counts, those that gave no
  // headline as lying outside every interval (combine_uncertainty's n_total).
  x.have_boot = in.boot && in.boot->n_resamples > 0;
  const int n_total = x.have_boot ? in.boot->n_resamples : 0;
  const Profile1D* prof[3] = {nullptr, nullptr, nullptr};
  if (in.profile && in.profile->ok) {
    prof[0] = &in.profile->sigma_c;
    prof[1] = &in.profile->nu;
    prof[2] = &in.profile->beta_over_nu;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    x.u[k] = combine_uncertainty(x.v[k], x.have_boot ? in.boot->values[k] : std::vector<double>{},
                                 sys[k], n_total);
    if (prof[k]) widen_to_profile(x.u[k], *prof[k], k == 1 ? 0.0 : -INFINITY);
    ValueEstimate& ve = x.out.values[k];
    ve.u = x.u[k];
    ve.fit_err = x.fit_err[k];
    if (prof[k]) ve.profile = *prof[k];
  }
  if (in.boot) {
    x.out.bootstrap = HeadlineBootstrap{in.boot->n_resamples, in.boot->n_ok, in.boot->n_same_window,
                                        in.boot->failures};
  }
  if (!x.have_boot) {
    x.out.reason =
        "bootstrap switched off (--bootstrap 0): no statistical uncertainty, no interval";
    x.warn(WarningCode::bootstrap_failed, {in.label, *x.out.reason});
  } else if (!std::isfinite(x.u[0].i68[0])) {
    x.out.reason = fmt::format(
        "the whole procedure gave a headline in only {} of {} bootstrap resamples; the others "
        "count as outside every interval, so no 68 % interval holds its coverage: Sigma_c is "
        "not determined (the profile likelihood on the headline window is shown beside it); "
        "to determine it, {}",
        in.boot->n_ok, in.boot->n_resamples, what_to_add(in.boot->failures));
    x.out.hint = what_to_add(in.boot->failures);
    x.warn(WarningCode::bootstrap_failed, {in.label, *x.out.reason});
  } else if (!std::isfinite(x.u[0].i95[0])) {
    x.warn(WarningCode::interval_95_not_determined,
           {in.label, in.boot->n_ok, in.boot->n_resamples});
  }
}

// Each value's status and the fit's parameter correlation.
void value_statuses(Context& x) {
  for (std::size_t k = 0; k < 3; ++k) x.out.values[k].status = value_status(x.u[k], x.v[k], k);
  x.out.parameter_correlation = x.h.fit.corr;
}

}  // namespace headline_steps

}  // namespace ys::analysis
