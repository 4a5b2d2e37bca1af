// Finite-size-scaling fit of the per-point means (docs/protocol.md "Ensemble analysis", paper
// App. B): <g>^-1 = L^(-beta/nu) G(x), x = (Sigma - Sigma_c) L^(1/nu), with
// log(<g>^-1 L^(beta/nu)) = a0 + a1 x + a2 x^2 + a3 x^3. (The appendix prints L^(-1/nu) in
// x; the main-text form (1) and docs/analysis-json.md give L^(+1/nu), which is used here.)
// Data y_i = log(<g>_i^-1), error e_i = sem_i/mean_i (propagated to the log). Points of one
// size that carry their trials' influence (`infl`) are fitted with their correlation: every
// chi2 below is then the generalised r^T C^-1 r (point_correlation.hpp); points without it
// are independent, and the fits are bitwise those of a plain weighted chi2.
#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/stats/ensemble_stats.hpp"

namespace ys::analysis {

struct ScalingPoint {
  int L;
  double sigma;
  double y;  // log(1/mean)
  double e;  // sem/mean
  // The trials' influence on y, keyed by packing; null: independent of every other point.
  std::shared_ptr<const PointInfluence> infl = nullptr;
};

// From a per-point mean and its standard error; false when the mean or sem is unusable.
bool make_scaling_point(int L, double sigma, const MeanSem& m, ScalingPoint& out);

struct ScalingParams {
  double sigma_c = kNaN;
  double nu = kNaN;
  double beta_over_nu = kNaN;
  std::array<double, 4> poly{kNaN, kNaN, kNaN, kNaN};
};

inline constexpr int kScalingParams = 7;  // Sigma_c, nu, beta/nu, a0..a3

struct ScalingFit {
  ScalingParams p;
  ScalingParams err;  // one standard deviation, see lm_fit.hpp for the covariance scaling
  // The correlation of (Sigma_c, nu, beta/nu) from the fit's covariance, row-major 3 x 3 (NaN
  // when not fitted): how degenerate the critical values are on these points.
  std::array<double, 9> corr{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  double chi2 = kNaN;
  int n_points = 0;
  int dof = 0;  // n = points - params
  bool converged = false;
};

// The scaled variable x = (Sigma - Sigma_c) L^(1/nu).
double scaled_x(double sigma_c, double nu, int L, double sigma);

// Model value log(<g>^-1) = -beta/nu log L + poly(x).
double scaling_model(const ScalingParams& p, int L, double sigma);

// chi2 = sum u_i^2, u = L_R^-1 ((y - model)/e) (the plain sum ((y_i - model_i)/e_i)^2 for
// independent points).
double scaling_chi2(const std::vector<ScalingPoint>& pts, const ScalingParams& p);

// chi2/n with n = n_points - n_params; NaN when n < 1.
double reduced_chi2(double chi2, int n_points, int n_params);

// For fixed (Sigma_c, nu) the model is linear in (beta/nu, a0..a3): their weighted linear
// least-squares solution and its chi2. False when the normal equations are singular.
bool fit_fixed_sigma_c_nu(const std::vector<ScalingPoint>& pts, double sigma_c, double nu,
                          ScalingParams& out, double& chi2);
// The same with the points' whitening made once (grids and profiles call it many times).
bool fit_fixed_sigma_c_nu(const std::vector<ScalingPoint>& pts, const Whitening& w, double sigma_c,
                          double nu, ScalingParams& out, double& chi2);

// Start values: for fixed (Sigma_c, nu) the model is linear in (beta/nu, a0..a3), so every grid
// node is solved exactly by weighted linear least squares; this is the paper's cubic fit with a
// continuous search over beta/nu. Grid: Sigma_c over [min, max] of the data's Sigma, nu
// log-spaced over [nu_min, nu_max]. Returns the node with the smallest chi2 (NaN if none).
struct GridOptions {
  int n_sigma_c = 31;
  int n_nu = 25;
  double nu_min = 0.6;
  double nu_max = 4.0;
};
ScalingParams grid_start(const std::vector<ScalingPoint>& pts, const GridOptions& g = {});

// Levenberg-Marquardt on all 7 parameters from `start`. Needs >= 8 points (dof >= 1) and >= 2
// sizes; otherwise returns converged = false without fitting. A fit whose nu is not positive
// is reported as not converged.
ScalingFit fit_scaling(const std::vector<ScalingPoint>& pts, const ScalingParams& start);

// Leading correction to scaling (Wegner): <g>^-1 = L^(-beta/nu) G(x) (1 + c L^-omega), i.e.
// log(<g>^-1) = scaling_model + log(1 + c L^-omega), with omega fixed (not fitted) and one extra
// parameter c. omega = 1 is the usual analytic-correction default (docs/analysis-json.md
// "correction_to_scaling"). Where 1 + c L^-omega <= kCorrectionFloor the term is held at
// log(kCorrectionFloor) so that the fit stays finite; such a fit is a runaway.
inline constexpr int kCorrectionParams = kScalingParams + 1;
inline constexpr double kCorrectionOmega = 1.0;
inline constexpr double kCorrectionFloor = 1e-3;

struct CorrectionFit {
  double omega = kNaN;
  double c = kNaN, c_err = kNaN;  // c_err: one standard deviation, scaled as in lm_fit.hpp
  ScalingFit fit;                 // the other 7 parameters; dof = n - 8
};

double correction_model(const ScalingParams& p, double c, double omega, int L, double sigma);

// Levenberg-Marquardt on the 8 parameters from `start` with c = c0 (the headline fit and 0).
// Needs >= 9 points (dof >= 1) and >= 3 sizes (with 2 the correction is degenerate with a0 and
// beta/nu); otherwise converged = false without fitting. Not converged when nu <= 0 or any
// parameter or error is not finite.
CorrectionFit fit_scaling_correction(const std::vector<ScalingPoint>& pts,
                                     const ScalingParams& start, double omega = kCorrectionOmega,
                                     double c0 = 0.0);

}  // namespace ys::analysis
