// Houdayer-Hartmann quality of a data collapse (Houdayer & Hartmann, PRB 70, 014418 (2004);
// the same measure as autoScale.py and pyfssa), an independent check of the LM fit that does
// not assume a polynomial scaling function. Scaled data: x = (Sigma - Sigma_c) L^(1/nu),
// Y = y + (beta/nu) log L (= log(<g>^-1 L^(beta/nu)), as in the fit), error e.
// For each point i, the two points of every other size that bracket x_i define a weighted
// straight-line master curve (Y_i, dY_i^2 from the line's covariance);
// S = (1/N) sum_i (y_i - Y_i)^2 / (e_i^2 + dY_i^2) over the N points that have neighbours.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

// +infinity when no point has neighbours in another size.
double hh_quality(const std::vector<ScalingPoint>& pts, double sigma_c, double nu,
                  double beta_over_nu);

struct HHResult {
  double sigma_c = kNaN, nu = kNaN, beta_over_nu = kNaN, S = kNaN;
  double sigma_c_err = kNaN, nu_err = kNaN, beta_over_nu_err = kNaN;
  bool converged = false;
  bool at_bound = false;  // the minimum lies within 1 % of the box's width of one of its walls
};

// The search box (Sigma_c, nu, beta/nu): S is +infinity outside it, so the minimiser stays
// within the data's Sigma range and physical exponents. Unbounded by default.
struct HHBounds {
  std::array<double, 3> lo{-INFINITY, 0.0, -INFINITY};
  std::array<double, 3> hi{INFINITY, INFINITY, INFINITY};
};

// Nelder-Mead (gsl_multimin_fminimizer_nmsimplex2) from `start` (initial steps 5% of each
// value, at least 0.05 for beta/nu). Errors as in Houdayer-Hartmann: the half-width of the
// region where S rises by 1 above its minimum, from the quadratic approximation
// S = S_min + (1/2) d^T H d, i.e. err_k = sqrt(2 (H^-1)_kk); H by central differences.
// Errors are NaN when H is not positive definite.
// `with_errors` = false skips the Hessian (bootstrap resamples).
HHResult minimise_hh(const std::vector<ScalingPoint>& pts, const ScalingParams& start,
                     const HHBounds& bounds = {}, bool with_errors = true);

}  // namespace ys::analysis
