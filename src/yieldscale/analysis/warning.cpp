#include "yieldscale/analysis/warning.hpp"

#include <algorithm>

namespace ys::analysis {

const char* warning_code_name(WarningCode c) {
  switch (c) {
    case WarningCode::too_few_sizes:
      return "too_few_sizes";
    case WarningCode::no_acceptable_window:
      return "no_acceptable_window";
    case WarningCode::window_not_stable:
      return "window_not_stable";
    case WarningCode::poor_fit:
      return "poor_fit";
    case WarningCode::sigma_c_at_edge:
      return "sigma_c_at_edge";
    case WarningCode::systematic_dominates:
      return "systematic_dominates";
    case WarningCode::finite_size_drift:
      return "finite_size_drift";
    case WarningCode::correction_to_scaling:
      return "correction_to_scaling";
    case WarningCode::hh_disagrees:
      return "hh_disagrees";
    case WarningCode::hh_at_bound:
      return "hh_at_bound";
    case WarningCode::hh_not_converged:
      return "hh_not_converged";
    case WarningCode::nu_below_bound:
      return "nu_below_bound";
    case WarningCode::bootstrap_failed:
      return "bootstrap_failed";
    case WarningCode::interval_95_not_determined:
      return "interval_95_not_determined";
    case WarningCode::fit_bootstrap_disagree:
      return "fit_bootstrap_disagree";
    case WarningCode::model_light_disagrees:
      return "model_light_disagrees";
    case WarningCode::nu_undetermined:
      return "nu_undetermined";
    case WarningCode::beta_over_nu_undetermined:
      return "beta_over_nu_undetermined";
    case WarningCode::runaway_fits:
      return "runaway_fits";
    case WarningCode::paper_values_indistinguishable:
      return "paper_values_indistinguishable";
    case WarningCode::censoring_dominated:
      return "censoring_dominated";
    case WarningCode::exponential_test_failed:
      return "exponential_test_failed";
    case WarningCode::point_too_few_trials:
      return "point_too_few_trials";
    case WarningCode::point_not_usable:
      return "point_not_usable";
    case WarningCode::nu_j_not_fitted:
      return "nu_j_not_fitted";
  }
  return "";
}

bool warning_is_model(WarningCode c) {
  switch (c) {
    case WarningCode::hh_not_converged:
    case WarningCode::nu_undetermined:
    case WarningCode::beta_over_nu_undetermined:
    case WarningCode::runaway_fits:
    case WarningCode::paper_values_indistinguishable:
    case WarningCode::censoring_dominated:
    case WarningCode::exponential_test_failed:
    case WarningCode::point_too_few_trials:
    case WarningCode::point_not_usable:
    case WarningCode::nu_j_not_fitted:
      return false;
    default:
      return true;
  }
}

int Diagnostics::count(WarningCode code) const {
  return static_cast<int>(std::count_if(warnings.begin(), warnings.end(),
                                        [code](const Warning& w) { return w.code == code; }));
}

}  // namespace ys::analysis
