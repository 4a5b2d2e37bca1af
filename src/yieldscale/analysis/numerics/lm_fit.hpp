// Weighted nonlinear least squares by Levenberg-Marquardt (GSL gsl_multifit_nlinear, trust
// region with the LM step, central-difference Jacobian). The caller supplies the weighted
// residuals r_i = (y_i - model_i)/e_i, so chi2 = sum r_i^2 (paper App. B).
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

namespace ys::analysis {

using ResidualFn = std::function<void(const std::vector<double>& p, std::vector<double>& r)>;
// dr_i/dp_k into J[i * p.size() + k] (row-major n x p).
using JacobianFn = std::function<void(const std::vector<double>& p, std::vector<double>& J)>;

struct LmResult {
  std::vector<double> p;    // best-fit parameters
  std::vector<double> err;  // one-standard-deviation errors, see lm_fit
  // The parameters' correlation matrix C_ab / sqrt(C_aa C_bb), row-major p x p (NaN when not
  // fitted); the scale factor cancels.
  std::vector<double> corr;
  double chi2 = 0.0;
  bool converged = false;  // GSL reported convergence and every number is finite
};

// Fits n residuals with p0.size() parameters; needs n > p0.size().
// Errors: err_k = sqrt(C_kk * max(1, chi2/dof)), C = (J^T J)^-1. The e_i are measured standard
// errors, so C alone is the one-standard-deviation covariance when the model fits (chi2/n ~ 1);
// when chi2/n > 1 the errors are inflated by sqrt(chi2/n) (the PDG scale factor) so that a
// poor fit never claims more precision than its scatter supports; they are never shrunk.
// Without `jacobian` the Jacobian is taken by central differences.
LmResult lm_fit(std::size_t n, const std::vector<double>& p0, const ResidualFn& residuals,
                int max_iterations = 500, const JacobianFn& jacobian = nullptr);

}  // namespace ys::analysis
