// The analysis' warnings as codes (docs/analysis-json.md "Warnings"): what a reader must see
// about an estimate or a point. Counts and the report's logic use the code, never the text; the
// text is the sentence analysis.json carries.
#pragma once
#include <string>
#include <vector>

namespace ys::analysis {

enum class WarningCode {
  // fss[].warnings (written with their code)
  too_few_sizes,
  no_acceptable_window,
  window_not_stable,
  poor_fit,
  sigma_c_at_edge,
  systematic_dominates,
  finite_size_drift,
  correction_to_scaling,
  hh_disagrees,
  hh_at_bound,
  hh_not_converged,
  nu_below_bound,
  bootstrap_failed,
  interval_95_not_determined,
  fit_bootstrap_disagree,
  model_light_disagrees,
  nu_undetermined,
  beta_over_nu_undetermined,
  runaway_fits,
  paper_values_indistinguishable,
  censoring_dominated,
  exponential_test_failed,
  // Only in the top-level "warnings" sentences: a point left out of the fits, nu_J not fitted.
  point_too_few_trials,
  point_not_usable,
  nu_j_not_fitted,
};

// "sigma_c_at_edge", ... (analysis.json "code").
const char* warning_code_name(WarningCode c);
// True when the warning says the estimate may not describe the data (analysis.json "model").
bool warning_is_model(WarningCode c);

struct Warning {
  WarningCode code;
  std::string text;  // one sentence for a reader, from the values that raised it

  const std::string& message() const { return text; }
  const char* code_name() const { return warning_code_name(code); }
  bool model() const { return warning_is_model(code); }
};

// Every warning of an analysis in the order they arose (the top-level "warnings").
struct Diagnostics {
  std::vector<Warning> warnings;

  void add(WarningCode code, std::string text) { warnings.push_back({code, std::move(text)}); }
  void append(const std::vector<Warning>& w) {
    warnings.insert(warnings.end(), w.begin(), w.end());
  }
  int count(WarningCode code) const;
};

}  // namespace ys::analysis
