// The profile of chi2 in nu: what a window's data say about nu, with Sigma_c, beta/nu and the
// cubic free (docs/analysis-json.md "nu_profile"). For each nu of a log grid, chi2 is minimised
// over Sigma_c on a grid inside the window's sampled Sigma range (a window is centred on its
// Sigma_c, so Sigma_c cannot leave it), each node solved exactly by weighted linear least squares
// (fit_fixed_sigma_c_nu). The curve Delta chi2(nu) / s, s = max(1, chi2_min/dof) (the scale
// factor the fit errors use, lm_fit.hpp), <= 1 gives the one-standard-deviation range of nu
// and says whether a given nu (the paper's) is excluded, where the Levenberg-Marquardt fit
// gives one local minimum and a curvature error that a flat or two-valleyed chi2 makes
// meaningless.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "yieldscale/analysis/fit/fss_scan.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct NuProfileOptions {
  double nu_min = 0.25;
  double nu_max = 8.0;
  int n_nu = 71;  // log grid: 5 % steps
  int n_sigma_c = 201;
};

// The log grid of nu the profile is computed on.
std::vector<double> nu_grid(const NuProfileOptions& opt = {});

struct NuProfile {
  std::vector<double> nu;            // the grid
  std::vector<double> chi2;          // min over Sigma_c at each nu (NaN where no fit)
  std::vector<double> sigma_c;       // the minimising Sigma_c
  std::vector<double> beta_over_nu;  // and beta/nu there
  double sigma_c_lo = kNaN, sigma_c_hi = kNaN;
  int n_points = 0;
  int dof = 0;  // n_points - 7
  double chi2_min = kNaN;
  double nu_best = kNaN;
  double scale = kNaN;  // max(1, chi2_min/dof)
  // Where Delta chi2/scale crosses 1 (log-linear interpolation); NaN when it does not cross
  // inside the grid (the range is open on that side).
  double nu_lo = kNaN, nu_hi = kNaN;
  // The profiled Sigma_c at nu_best, and where it sits: -1 at the lower edge of the window's
  // Sigma range, +1 at the upper, 0 inside. At an edge the window's chi2 wants Sigma_c outside
  // its own points (the window is not centred on its Sigma_c) and the profile is conditional on
  // that bound.
  double sigma_c_best = kNaN;
  int sigma_c_edge = 0;
  bool ok = false;  // dof >= 1, >= 2 sizes, a finite chi2 somewhere
};

// The profile over the given points (dof >= 1 and >= 2 sizes, else ok = false) with Sigma_c in
// [min, max] of their Sigma.
NuProfile nu_profile(const std::vector<ScalingPoint>& pts, const NuProfileOptions& opt = {});

// Delta chi2/scale at one nu (Sigma_c profiled on the same grid), with the minimising Sigma_c
// and its edge flag as in NuProfile; delta NaN when !prof.ok.
struct NuProfileAt {
  double delta = kNaN;
  double sigma_c = kNaN;
  int sigma_c_edge = 0;
};
NuProfileAt nu_profile_at(const std::vector<ScalingPoint>& pts, const NuProfile& prof, double nu,
                          const NuProfileOptions& opt = {});

// One profile of the "nu_profile" block: the windows that selected its points, the profile, and
// Delta chi2/scale at the reference nu (NaN without a reference).
struct NuProfileWindow {
  std::vector<WindowId> selected_by;
  NuProfile profile;
  NuProfileAt at_reference;
};

struct NuProfileBlock {
  std::vector<double> grid;                         // nu_grid
  std::optional<std::array<double, 3>> reference;   // the paper's (Sigma_c, nu, beta/nu)
  std::vector<NuProfileWindow> windows;             // one per distinct point set, in scan order
  std::optional<NuProfileWindow> reference_window;  // the points of reference_fit
  double reference_x_max = kNaN;                    // the reference window's X_max
};

// The "nu_profile" block of an fss entry (nu_profile_block.cpp): the grid, and one profile per
// distinct point set of the scan's windows with dof >= 1 (each listing the windows that selected
// it), plus, when `ref` (Sigma_c, nu, beta/nu) is given, the profile of the reference window
// (|Sigma - ref Sigma_c|/ref Sigma_c <= ref_x_max, every size: the points of reference_fit);
// each with Delta chi2/scale at ref nu.
NuProfileBlock nu_profile_block(const std::vector<ScalingPoint>& pts,
                                const std::vector<ScanEntry>& scan,
                                const std::optional<std::array<double, 3>>& ref, double ref_x_max,
                                const NuProfileOptions& opt = {});

}  // namespace ys::analysis
