// Weighted linear least squares (GSL gsl_multifit_wlinear): the coefficients c minimising
// sum_i w_i (y_i - sum_k X_ik c_k)^2 and that minimum (chi2). X is row-major, y.size() rows by
// p columns. Used by the FSS grid start (scaling_fit.cpp) and the fixed-reference check
// (reference_check.cpp). False on a GSL error or a non-finite chi2.
#pragma once
#include <cstddef>
#include <vector>

namespace ys::analysis {

bool weighted_lsq(const std::vector<double>& X, std::size_t p, const std::vector<double>& y,
                  const std::vector<double>& w, std::vector<double>& c, double& chi2);

}  // namespace ys::analysis
