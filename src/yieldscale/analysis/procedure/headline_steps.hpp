// The steps of the headline estimate (headline.cpp runs them in order): the headline as it is
// assembled, and the functions that each add their part of HeadlineEstimate and their warnings.
// Internal to analysis/ (headline.hpp is the interface).
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "yieldscale/analysis/procedure/headline.hpp"

namespace ys::analysis::headline_steps {

inline constexpr const char* kNames[3] = {"Sigma_c", "nu", "beta/nu"};

// The inputs, the headline window, the values and their uncertainties, and the estimate and
// warnings being written.
struct Context {
  const HeadlineInputs& in;
  const std::vector<ScanEntry>& scan;
  const std::vector<ScalingPoint>& pts;
  const ScanEntry& h;
  HeadlineEstimate& out;
  std::vector<Warning>& warnings;
  std::array<double, 3> v{}, fit_err{};
  // Per scan window (then per other fixed point), the spread of its difference from the headline.
  std::vector<std::array<double, 3>> diff_spread{};
  std::array<Uncertainty, 3> u{};
  bool have_boot = false;
  SigmaRange range{};
  std::vector<ScalingPoint> sel{};  // the headline window's points

  void warn(WarningCode code, std::initializer_list<WarningArg> args) const {
    warnings.push_back({code, args});
  }
};

// What would most likely give a headline, from why the windows (or, in the bootstrap, the
// headline window) were not acceptable: the most frequent reason decides.
std::string what_to_add(const std::map<std::string, int>& by_code);

// headline_uncertainty.cpp
std::array<double, 3> systematic_part(Context& x);
void uncertainties(Context& x, const std::array<double, 3>& sys);
void value_statuses(Context& x);

// headline_checks.cpp
void fit_bootstrap_check(Context& x);
void model_light_check(Context& x);
void fit_quality_check(Context& x);
void exponent_checks(Context& x);
void systematic_check(Context& x);
void drift_check(Context& x);
void hh_check(Context& x);
void reference_comparison(Context& x);
void point_checks(Context& x);

// headline_correction.cpp
void correction_check(Context& x);

}  // namespace ys::analysis::headline_steps
