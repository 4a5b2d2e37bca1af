// Scan of the fit window (paper App. B; docs/protocol.md "Ensemble analysis"): X_max over
// X = |Sigma - Sigma_c|/Sigma_c and L_min over the sizes; summary over the good fits.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct ScanOptions {
  std::vector<double> x_max{0.1, 0.15, 0.2, 0.3};
  double good_chi2_max = 2.5;  // "good" fit: converged, dof >= 1, chi2/n below this
  int max_iterations = 5;      // selection/fit iterations per configuration
  GridOptions grid{};
};

// A scan window: its X_max and L_min.
struct WindowId {
  double x_max = kNaN;
  int L_min = 0;
};

struct ScanEntry {
  double x_max = kNaN;
  int L_min = 0;
  ScalingFit fit;
  bool good = false;
  bool settled = false;                  // the selected set stopped changing within max_iterations
  bool settled_by_intersection = false;  // it oscillated; the common points settled (below)
  std::vector<std::size_t> selected;     // indices into the points given to the scan
  // The Sigma_c the selection started from when it was not the scan's centre (fss_scan's
  // fixed-point search); NaN when it was.
  double started_at = kNaN;
};

// Points with L >= L_min and |Sigma - Sigma_c|/Sigma_c <= x_max (boundary included).
std::vector<std::size_t> select_points(const std::vector<ScalingPoint>& pts, double sigma_c,
                                       double x_max, int L_min);

bool is_good(const ScalingFit& f, double good_chi2_max);

// One (X_max, L_min) configuration: select at the current Sigma_c estimate, fit, reselect at
// the new Sigma_c, until the selection is stable or max_iterations fits were made. A selection
// that returns to an earlier set (a point on the window's edge moving Sigma_c back and forth)
// is settled on the points common to the sets of the cycle when their own fit keeps every one
// of them inside its window; otherwise it did not settle. Each fit
// starts from `start` when given (bootstrap refits), otherwise from grid_start.
ScanEntry fit_configuration(const std::vector<ScalingPoint>& pts, double x_max, int L_min,
                            double sigma_c0, const ScanOptions& opt,
                            const std::optional<ScalingParams>& start = std::nullopt);

// Every X_max in opt.x_max and every L_min that leaves at least 2 sizes. The initial Sigma_c
// of every configuration comes from one fit to all the points (the best-determined estimate).
// A configuration that this centre leaves without a self-consistent fit (converged, settled,
// dof >= 1, Sigma_c inside the sampled range) starts again from every sampled Sigma, nearest
// the centre first, and keeps the self-consistent fit with the most dof, then the lowest chi2:
// over a wide Sigma range the cubic-log model fitted to all points can put the centre at the
// range's edge (seen on results/repro-2d), where no window has enough points.
std::vector<ScanEntry> fss_scan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt);

// Every fixed point of one window (issue #32): the configuration iterated from each sampled Sigma
// (each distinct starting selection once); the settled fits with distinct point sets, in the
// order of their starting Sigma. Distinct fixed points of one window are a systematic
// uncertainty of it, not a choice (headline.hpp).
std::vector<ScanEntry> window_fixed_points(const std::vector<ScalingPoint>& pts, double x_max,
                                           int L_min, const ScanOptions& opt);

// The initial Sigma_c of fss_scan: the fit to all points, or the grid start's when that fit
// failed or left the sampled Sigma range.
double scan_centre(const std::vector<ScalingPoint>& pts, const ScanOptions& opt);

// The same windows as `like` on new data (a bootstrap resample): each configuration starts from
// `like`'s converged fit of it (its Sigma_c and parameters), else from `centre` and grid_start.
std::vector<ScanEntry> rescan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt,
                              const std::vector<ScanEntry>& like, double centre);

struct ValueErr {
  double value = kNaN;
  double err = kNaN;
};

struct ScanSummary {
  ValueErr sigma_c, nu, beta_over_nu;
  int n_good = 0;
  int n_runaway = 0;  // good by chi2/n but run away: left out of the summary
};

// The paper's rule (App. B). Marks entries good (is_good), then, over the good fits that did not
// run away (`runaway`, when given, says which; see window_rule.hpp): value = their mean;
// uncertainty = half the range (max - min)/2 plus the mean one-sigma fit error, as the paper
// quotes "the scatter in results plus the typical width of the error bars". The headline
// estimate (window_rule.hpp, headline.hpp) is not this summary.
ScanSummary summarize_scan(std::vector<ScanEntry>& entries, double good_chi2_max,
                           const std::vector<bool>& runaway = {});

}  // namespace ys::analysis
