// Gaussian-process (kernel) Bayesian scaling analysis (issue #32 item 5), in the manner of
// K. Harada, Phys. Rev. E 84, 056704 (2011): the finite-size-scaling form of scaling_fit.hpp,
//   Y_i = y_i + (beta/nu) log L_i = F(x_i),  x_i = (Sigma_i - Sigma_c) L_i^(1/nu),
// with the scaling function F not a cubic but a Gaussian process. No functional form is
// assumed beyond smoothness, so a scaling function that no cubic follows (a saturating tanh,
// a softplus) is not forced into a cubic and does not bias the critical values.
//
// Likelihood. F ~ GP(mu, k) with Harada's squared-exponential kernel
//   k(x, x') = t0^2 exp(-(x - x')^2 / (2 t1^2)),
// and the data's own error covariance added: C = K + D R D, D = diag(e_i), R the correlation
// of the points of one size (the trials' influences, point_correlation.hpp: R_ab = scale *
// influence_correlation, the geometric mean of the two points' scales; points of different
// sizes, or without an influence, independent; a size block whose R is not positive definite is
// taken as independent and counted, as the Whitening of the cubic fit does). The errors are not
// refitted: e_i are the points' standard errors. The log marginal likelihood is
//   ln L = -1/2 (Y - mu)^T C^-1 (Y - mu) - 1/2 ln det C - n/2 ln 2 pi,
// with the constant mean mu profiled exactly (generalised least squares, mu = 1^T C^-1 Y /
// 1^T C^-1 1). This replaces Harada's constant kernel term t2^2 (its t2 -> infinity limit up to
// one ln(1^T C^-1 1) term); a shift of Y is then not a free direction of the hyperparameters.
// Y is a shift of y by (beta/nu) log L (unit Jacobian), so ln L is a density of the data y for
// every beta/nu and the likelihoods at different beta/nu compare directly.
//
// With the nugget option C = K + D R D + tn^2 I, tn fitted (ln tn a sixth coordinate).
//
// Parametrisation. The optimiser works on (Sigma_c, ln nu, beta/nu, ln t0, ln r) with the
// length scale t1 = r * span(x), span the range of the scaled x at the current (Sigma_c, nu):
// r is then scale-free (Harada normalises X for the same reason). Box bounds (options) are
// enforced by a penalty (-ln L = 1e30 outside): Sigma_c in [sigma_c_lo, sigma_c_hi] (default: the data's
// Sigma range), nu in [nu_min, nu_max] (nu > 0), beta/nu in [bn_min, bn_max], r in [r_min,
// r_max], t0 in [t0_min, t0_max].
//
// Maximisation. Internally Sigma_c is scaled to s = (Sigma_c - lo)/(hi - lo), so every
// coordinate is O(1). A deterministic grid over (Sigma_c, nu, beta/nu) (start_* nodes, nu
// log-spaced) is evaluated at two length scales (r = 0.3, 1) with t0 the spread of Y; the
// n_starts best nodes start Nelder-Mead (gsl_multimin nmsimplex2, simplex size 1e-4), each
// restarted once from its end point; the best end point is the maximum. Everything depends
// only on the input and the options.
//
// Intervals. The profile likelihood of ln L in each of Sigma_c, nu and beta/nu: at each node
// the other four parameters are maximised (Nelder-Mead), delta = -2 (ln L_profile - ln L_max).
// The nodes adapt to the data (a fixed grid over nu in [0.3, 6] is far coarser than a precise
// data set's interval): from the maximum a probe at +0.01 (internal coordinates: Sigma_c
// scaled to [0, 1], ln nu, beta/nu) gives the local curvature (a probe that rises by more than
// 9 is repeated at about 2 quadratic standard deviations); each side is then swept outward
// in steps of half the quadratic standard deviation (doubled after 8 nodes), every node
// warm-started from its neighbour's optimum, until delta > profile_stop (6), the searched range's
// edge (the last node is then the edge) or profile_nodes. 68 %: delta <= 1, 95 %: delta <= 3.84,
// read off by profile_crossing (profile_likelihood.hpp); a side the profile does not close is
// the last node's value, flagged open (Profile1D's convention). A profile node above the
// maximum found replaces it (all deltas then refer to it). No scale factor: the errors enter C
// as they are (unlike the cubic's chi2/dof scaling). The sweep stops at the first rise past
// profile_stop, so a second valley farther out is not looked for.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "yieldscale/analysis/fit/profile_likelihood.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct GpScalingOptions {
  // Sigma_c's searched range; NaN (default): the data's [min, max] of Sigma.
  double sigma_c_lo = kNaN, sigma_c_hi = kNaN;
  double nu_min = 0.3, nu_max = 6.0;   // nu > 0 always
  double bn_min = -1.0, bn_max = 3.0;  // beta/nu
  double r_min = 0.03, r_max = 10.0;   // t1 / span(x)
  double t0_min = 1e-3, t0_max = 1e3;  // the GP amplitude (units of y)
  // A fitted white-noise term tn^2 on the diagonal of C (Harada's later kernel, theta0 of
  // BSA's CC2): errors the points' e_i do not carry. Off by default (C = K + D R D exactly).
  bool nugget = false;
  double nugget_min = 1e-4, nugget_max = 1.0;  // tn (units of y), when on
  // Starts of the maximisation: a grid over (Sigma_c, nu, beta/nu) (nu log-spaced).
  int start_sigma_c = 9, start_nu = 7, start_bn = 5;
  int n_starts = 4;
  // The profiles: at most profile_nodes per side, a side ends where delta > profile_stop.
  int profile_nodes = 16;
  double profile_stop = 6.0;
  bool profiles = true;  // false: the maximum only
  int max_iter = 600;    // Nelder-Mead iterations per run
};

struct GpScalingParams {
  double sigma_c = kNaN, nu = kNaN, beta_over_nu = kNaN;
  double t0 = kNaN, t1 = kNaN;  // kernel amplitude and length scale (units of x)
  double mu = kNaN;             // the profiled constant mean of F
  double nugget = 0.0;          // tn (0 when the option is off)
};

struct GpScalingResult {
  bool converged = false;  // >= 2 sizes, >= 6 points, a finite maximum, the simplex converged
  int n_points = 0, n_sizes = 0;
  int not_positive_definite = 0;  // size blocks of R taken as independent
  bool correlated = false;        // some off-diagonal R used
  GpScalingParams ml;             // the maximum-likelihood values
  double log_likelihood = kNaN;   // ln L at ml
  // Which bounds the maximum sits on (within 1e-6 of the range): a hyperparameter on its bound
  // means the kernel wants more freedom than the options allow.
  bool at_bound_sigma_c = false, at_bound_nu = false, at_bound_bn = false;
  bool at_bound_t0 = false, at_bound_t1 = false, at_bound_nugget = false;
  std::array<double, 2> sigma_c_range{kNaN, kNaN};
  Profile1D sigma_c, nu, beta_over_nu;  // delta = -2 Delta ln L; empty when !profiles
  int n_evaluations = 0;                // likelihood evaluations in all
};

// ln L of the points for the given parameters (t0, t1 > 0; mu is profiled and returned in
// *mu_out when non-null); -infinity when C is not positive definite.
double gp_log_likelihood(const std::vector<ScalingPoint>& pts, const GpScalingParams& p,
                         double* mu_out = nullptr);

// The GP scaling analysis of `pts` (see above). Needs >= 2 sizes and >= 6 points; otherwise
// returns converged = false without fitting.
GpScalingResult gp_scaling_fit(const std::vector<ScalingPoint>& pts,
                               const GpScalingOptions& opt = {});

// The posterior mean of F at x (and its standard deviation in *sd when non-null) at the
// parameters p (for collapse plots and tests).
double gp_scaling_predict(const std::vector<ScalingPoint>& pts, const GpScalingParams& p, double x,
                          double* sd = nullptr);

// The "gp_scaling" block for analysis.json (gp_scaling_json.cpp): the maximum, the
// hyperparameters, the three profiles and their intervals; a number not computed is null.
nlohmann::json gp_scaling_json(const GpScalingResult& r);

}  // namespace ys::analysis
