// A check of the data against the paper's critical values (App. B): with (Sigma_c, nu, beta/nu)
// fixed at the reference, only the cubic g is fitted (weighted linear least squares), over the
// points with X = |Sigma - Sigma_c|/Sigma_c <= x_max. chi2/n then says whether our ensemble
// collapses with the paper's exponents, also where the data are too small to fit them.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct ReferenceCheck {
  ScalingParams p;  // the reference values and the fitted cubic
  double chi2 = 0.0;
  int n_points = 0;
  int dof = 0;  // n_points - 4
  double x_max = 0.0;
};

// docs/protocol.md "Reference values": {"shear2": {"sigma_c": [value, uncertainty], ...}, ...}.
// The paper's critical values with their errors, per geometry + dim ("shear2"): Sigma_c, nu,
// beta/nu, each {value, error} (analysis.json "reference").
struct ReferenceValues {
  std::string key;
  std::array<std::array<double, 2>, 3> values;
};
const std::vector<ReferenceValues>& reference_values();

// The reference (Sigma_c, nu, beta/nu) values for a geometry ("shear", "riverbed") and dim.
std::optional<std::array<double, 3>> reference_critical_values(const std::string& geometry,
                                                               int dim);

// Empty when fewer than 5 points lie in the window (dof < 1).
std::optional<ReferenceCheck> reference_check(const std::vector<ScalingPoint>& pts,
                                              const std::array<double, 3>& ref, double x_max);

// The same fit on exactly the given points (the headline window's), for the delta-chi2
// comparison of the headline with the paper's values; empty when fewer than 5 points.
std::optional<ReferenceCheck> fixed_values_fit(const std::vector<ScalingPoint>& pts,
                                               const std::array<double, 3>& ref);

}  // namespace ys::analysis
