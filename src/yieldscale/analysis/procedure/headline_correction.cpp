// The headline window refitted once with a leading correction to scaling (docs/analysis-json.md
// "correction_to_scaling"), and its warning.
#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>

#include "yieldscale/analysis/procedure/headline.hpp"
#include "yieldscale/analysis/procedure/headline_steps.hpp"

namespace ys::analysis {

namespace {

// The 1-dof chi2 95 % point: the correction_to_scaling significance threshold.
constexpr double kCorrectionDeltaChi2 = 3.841458820694124;

}  // namespace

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

namespace headline_steps {

namespace {

// The converged corrected fit's numbers; "" or the moves it makes (the warning's words).
std::string corrected_values(const Context& x, const CorrectionFit& cf, CorrectionResult& r) {
  const auto vc = critical_values(cf.fit.p);
  const auto ec = critical_values(cf.fit.err);
  r.c = cf.c;
  r.c_err = cf.c_err;
  r.chi2 = cf.fit.chi2;
  r.scale = std::max(1.0, cf.fit.chi2 / cf.fit.dof);
  r.delta_chi2 = std::max(0.0, x.h.fit.chi2 - cf.fit.chi2) / r.scale;
  r.p_value = gsl_cdf_chisq_Q(r.delta_chi2, 1.0);
  r.significant = r.delta_chi2 > kCorrectionDeltaChi2;
  std::string moved;
  for (std::size_t k = 0; k < 3; ++k) {
    const double shift = vc[k] - x.v[k];
    const double e_head = std::isfinite(x.u[k].err) ? x.u[k].err : x.fit_err[k];
    const double sd = std::sqrt(std::max(0.0, ec[k] * ec[k] - x.fit_err[k] * x.fit_err[k]));
    const bool resolved = std::abs(shift) > 2.0 * sd;
    r.values[k] = {vc[k], ec[k], shift, sd};
    if (std::isfinite(e_head) && std::abs(shift) > e_head && resolved) {
      moved += fmt::format("{}{} by {:.2g} (headline error {:.2g})", moved.empty() ? "" : ", ",
                           kNames[k], shift, e_head);
    }
  }
  r.moves = !moved.empty();
  return moved;
}

}  // namespace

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
void correction_check(Context& x) {
  const CorrectionFit cf = fit_scaling_correction(x.sel, x.h.fit.p, kCorrectionOmega);
  CorrectionResult& r = x.out.correction.emplace();
  r.omega = cf.omega;
  r.dof = cf.fit.dof;
  r.reason = correction_rejection(cf, x.sel, x.range, x.in.rule);
  r.converged = r.reason.empty();
  if (!r.converged) return;
  const std::string moved = corrected_values(x, cf, r);
  if (!r.significant && moved.empty()) return;
  std::string why = r.significant ? fmt::format(
                                        "is significant (delta chi2 = {:.1f} for 1 "
                                        "parameter, p = {:.2g})",
                                        r.delta_chi2, r.p_value)
                                  : std::string();
  if (!moved.empty()) why += fmt::format("{}moves {}", why.empty() ? "" : " and ", moved);
  const auto& cv = r.values;
  x.warn(WarningCode::correction_to_scaling,
         {x.in.label, cf.omega, cf.c, cf.c_err, why, cv[0].value, cv[0].err, cv[1].value, cv[1].err,
          cv[2].value, cv[2].err});
}

}  // namespace headline_steps

}  // namespace ys::analysis
