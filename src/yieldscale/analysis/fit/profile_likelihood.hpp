// The profile likelihood of the scaling fit on one fixed point set (issue #32; docs/analysis-plan.md
// step 4): for every (Sigma_c, nu, beta/nu) node of a grid the cubic's four coefficients are
// solved exactly by weighted linear least squares (the generalised chi2 with the points'
// correlation), so chi2_min(Sigma_c), chi2_min(nu), chi2_min(beta/nu) and the two contours
// (Sigma_c, nu) and (Sigma_c, beta/nu) are profiles over every other parameter. Delta chi2 is
// divided by s = max(1, chi2_fit/dof), the scale factor the fit errors use (lm_fit.hpp), and
// the intervals are where Delta chi2/s <= 1 (68 %) and <= 3.84 (95 %). Unlike the
// Levenberg-Marquardt curvature error it stays honest where chi2 is flat or has two valleys,
// which is what the degeneracy of Sigma_c and beta/nu at small sizes looks like.
#pragma once
#include <array>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct ProfileOptions {
  int n_sigma_c = 61;                  // over [lo, hi] given to profile_likelihood
  int n_nu = 33;                       // log grid
  double nu_min = 0.3, nu_max = 8.0;   // nu > 0 always
  int n_bn = 49;                       // linear grid
  double bn_min = -1.0, bn_max = 3.0;  // beta/nu
};

// One parameter's profile: Delta chi2/s at each grid value, and its intervals. A bound that the
// grid does not close is the grid's edge with `open_lo`/`open_hi` set (the data do not bound the
// value on that side inside the searched range).
struct Profile1D {
  std::vector<double> x, delta;
  double best = kNaN;
  std::array<double, 2> i68{kNaN, kNaN}, i95{kNaN, kNaN};
  bool open_lo68 = false, open_hi68 = false, open_lo95 = false, open_hi95 = false;
};

struct ProfileResult {
  bool ok = false;  // dof >= 1, >= 2 sizes and a finite chi2 somewhere
  int n_points = 0, dof = 0;
  double chi2_min = kNaN;  // the smaller of the grid's and the given fit's
  double scale = kNaN;     // max(1, chi2_min/dof)
  Profile1D sigma_c, nu, beta_over_nu;
  // Delta chi2/s on the (Sigma_c, nu) grid (row = Sigma_c) and the (Sigma_c, beta/nu) grid.
  std::vector<double> grid_sigma_c, grid_nu, grid_bn;
  std::vector<double> delta_sc_nu, delta_sc_bn;
};

// The profile over `pts` with Sigma_c on [sc_lo, sc_hi]; `fit_chi2` (the window's own fit, may
// be NaN) lowers chi2_min when the grid misses the minimum.
ProfileResult profile_likelihood(const std::vector<ScalingPoint>& pts, double sc_lo, double sc_hi,
                                 double fit_chi2, const ProfileOptions& opt = {});

// Where a profile crosses `level` on each side of its minimum (linear interpolation); the
// grid's edge, flagged open, where it does not.
struct Crossing {
  double lo = kNaN, hi = kNaN;
  bool open_lo = false, open_hi = false;
};
Crossing profile_crossing(const std::vector<double>& x, const std::vector<double>& delta,
                          double level);

// p's 68 % (delta <= 1) and 95 % (delta <= 3.84) intervals and open sides from its x and delta.
void set_profile_intervals(Profile1D& p);

}  // namespace ys::analysis
