// The analysis' warnings as codes (docs/analysis-json.md "Warnings"): what a reader must see
// about an estimate or a point. A warning is its code and the values that raised it; its
// sentence is built from them (warning.cpp holds every sentence). Counts and the report's logic
// use the code, never the text.
#pragma once
#include <cstddef>
#include <initializer_list>
#include <string>
#include <variant>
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
  gp_disagrees,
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

// One value a warning's sentence is built from: an integer, a real or a text (a label, a list
// of the values concerned, a reason).
struct WarningArg {
  std::variant<long long, double, std::string> v;
  WarningArg(int x) : v(static_cast<long long>(x)) {}
  WarningArg(long x) : v(static_cast<long long>(x)) {}
  WarningArg(unsigned long x) : v(static_cast<long long>(x)) {}
  WarningArg(double x) : v(x) {}
  WarningArg(std::string x) : v(std::move(x)) {}
  WarningArg(const char* x) : v(std::string(x)) {}
};

struct Warning {
  WarningCode code;
  // The values, in the order the code's sentence takes them (warning.cpp); the first is the
  // label of what the warning is about ("fss (shear, 2)", "point (shear, 2, 6, 0.14)").
  std::vector<WarningArg> args;

  std::string message() const;  // the sentence analysis.json carries
  const char* code_name() const { return warning_code_name(code); }
  bool model() const { return warning_is_model(code); }
};

// Every warning of an analysis in the order they arose (the top-level "warnings").
struct Diagnostics {
  std::vector<Warning> warnings;

  void add(WarningCode code, std::initializer_list<WarningArg> args) {
    warnings.push_back({code, args});
  }
  void append(const std::vector<Warning>& w) {
    warnings.insert(warnings.end(), w.begin(), w.end());
  }
  int count(WarningCode code) const;
};

}  // namespace ys::analysis
