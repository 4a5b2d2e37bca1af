#include "yieldscale/analysis/procedure/warning.hpp"

#include <fmt/args.h>
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace ys::analysis {

namespace {

struct CodeInfo {
  WarningCode code;
  const char* name;
  bool model;
  const char* sentence;  // fmt format of the warning's args
};

using W = WarningCode;

// Every warning's code, model flag and sentence (docs/analysis-json.md "Warnings"), in the order
// of WarningCode.
constexpr CodeInfo kCodes[] = {
    {W::too_few_sizes, "too_few_sizes", true, "{}: {}"},
    {W::no_acceptable_window, "no_acceptable_window", true, "{}: {}; to get one, {}"},
    {W::window_not_stable, "window_not_stable", true,
     "{}: no acceptable window agrees with its acceptable neighbours; the headline is the "
     "one with the most dof (X_max = {}, L_min = {}) and depends on the window"},
    {W::poor_fit, "poor_fit", true,
     "{}: the scaling form does not describe the headline window within the errors "
     "(chi2 = {:.1f} for {} dof, p = {:.2g}); the errors are scaled by sqrt(chi2/n) but "
     "the cubic g may be the wrong shape"},
    {W::sigma_c_at_edge, "sigma_c_at_edge", true,
     "{}: Sigma_c = {:.4g} +- {:.2g} reaches the edge of the sampled Sigma range "
     "[{:.4g}, {:.4g}]: sample beyond it before trusting Sigma_c"},
    {W::systematic_dominates, "systematic_dominates", true,
     "{}: the acceptable windows disagree by more than twice what statistics allows for "
     "{}: the scaling form may not hold over the sampled range"},
    {W::finite_size_drift, "finite_size_drift", true,
     "{}: dropping the smallest sizes (L_min = {} -> {}, X_max = {}) moves {}: "
     "corrections to scaling pull the headline, which may be biased"},
    {W::correction_to_scaling, "correction_to_scaling", true,
     "{}: a leading correction to scaling (1 + c L^-{:g}, c = {:.3g} +- {:.2g}) on the "
     "headline window {}; the corrected fit gives Sigma_c = {:.4g} +- {:.2g}, nu = "
     "{:.3g} +- {:.2g}, beta/nu = {:.3g} +- {:.2g}: the headline may be biased by "
     "corrections to scaling"},
    {W::hh_disagrees, "hh_disagrees", true,
     "{}: the Houdayer-Hartmann collapse (no polynomial assumed) disagrees with the "
     "headline by more than 2 combined errors ({}): the cubic g may be the wrong shape"},
    {W::hh_at_bound, "hh_at_bound", true,
     "{}: the Houdayer-Hartmann minimum (Sigma_c = {:.4g}, nu = {:.3g}, beta/nu = "
     "{:.3g}) lies at the edge of the search box (Sigma_c in the sampled [{:.4g}, "
     "{:.4g}], nu in [{}, {}], beta/nu in [{}, {}]): it is not a minimum inside the data"},
    {W::hh_not_converged, "hh_not_converged", false,
     "{}: Houdayer-Hartmann minimisation did not converge"},
    {W::nu_below_bound, "nu_below_bound", true,
     "{}: nu = {:.3g} +- {:.2g} lies more than two errors below the bound nu >= 2/d = "
     "{:.3g} for transitions in disordered systems (Chayes et al. 1986): the headline "
     "window is not the critical scaling regime"},
    {W::bootstrap_failed, "bootstrap_failed", true, "{}: {}"},
    {W::interval_95_not_determined, "interval_95_not_determined", true,
     "{}: the whole procedure gave a headline in {} of {} bootstrap resamples: fewer "
     "than 95 %, so there is no 95 % interval"},
    {W::fit_bootstrap_disagree, "fit_bootstrap_disagree", true,
     "{}: the fit's error and the bootstrap's differ by more than a factor of 2 for {}: "
     "the interval takes the wider of the two descriptions"},
    {W::model_light_disagrees, "model_light_disagrees", true,
     "{}: the model-light Sigma_c (curvature sign change of L = {}, {}, {}) = {:.4g} +- "
     "{:.2g} disagrees with the headline {:.4g} +- {:.2g} by more than two combined "
     "errors"},
    {W::gp_disagrees, "gp_disagrees", false,
     "{}: the Gaussian-process scaling analysis (no cubic) puts Sigma_c in [{:.4g}, {:.4g}] "
     "(68 %), which does not overlap the {} 68 % interval [{:.4g}, {:.4g}]"},
    {W::nu_undetermined, "nu_undetermined", false,
     "{}: nu = {:.3g}, 68 % interval {}: the data do not determine nu (open, or "
     "half-width above half its value)"},
    {W::beta_over_nu_undetermined, "beta_over_nu_undetermined", false,
     "{}: beta/nu = {:.3g} +- {:.2g}: the data do not determine beta/nu"},
    {W::runaway_fits, "runaway_fits", false,
     "{}: {} of {} scan windows ran away (Sigma_c outside the sampled range or nu, "
     "beta/nu outside the physical range); they enter no estimate"},
    {W::paper_values_indistinguishable, "paper_values_indistinguishable", false,
     "{}: the data do not distinguish the paper's values (Sigma_c = {}, nu = {}, "
     "beta/nu = {}) from the headline fit: on the same {} points delta chi2 = {:.2f} "
     "for 3 parameters (p = {:.2g})"},
    {W::censoring_dominated, "censoring_dominated", false,
     "{}: {} of the {} points of the headline window are mostly censored (more than "
     "half the trials hit gamma_max): {}; their means rest on few events and on the "
     "exponential form"},
    {W::exponential_test_failed, "exponential_test_failed", false,
     "{}: {} of the {} tested points of the headline window fail the exponential test "
     "at p < 0.01 (about {:.1f} expected by chance): the mean_mle estimator assumes "
     "exponential strains"},
    {W::point_too_few_trials, "point_too_few_trials", false,
     "{} has {} trial{}: no standard error, excluded from fits"},
    {W::point_not_usable, "point_not_usable", false,
     "{}: no usable {} (mean or standard error missing or zero), excluded from fits"},
    {W::nu_j_not_fitted, "nu_j_not_fitted", false,
     "nu_J ({}, {}): fit not possible with {} sizes ({}): nu_J is null"},
};

constexpr bool in_order() {
  for (std::size_t i = 0; i < std::size(kCodes); ++i) {
    if (static_cast<std::size_t>(kCodes[i].code) != i) return false;
  }
  return std::size(kCodes) == static_cast<std::size_t>(W::nu_j_not_fitted) + 1;
}
static_assert(in_order(), "kCodes lists every WarningCode in order");

const CodeInfo& info(WarningCode c) { return kCodes[static_cast<std::size_t>(c)]; }

}  // namespace

const char* warning_code_name(WarningCode c) { return info(c).name; }

bool warning_is_model(WarningCode c) { return info(c).model; }

std::string Warning::message() const {
  fmt::dynamic_format_arg_store<fmt::format_context> store;
  for (const WarningArg& a : args) {
    std::visit([&store](const auto& x) { store.push_back(x); }, a.v);
  }
  return fmt::vformat(info(code).sentence, store);
}

int Diagnostics::count(WarningCode code) const {
  return static_cast<int>(std::count_if(warnings.begin(), warnings.end(),
                                        [code](const Warning& w) { return w.code == code; }));
}

}  // namespace ys::analysis
