// Scan of the fit window (paper App. B; docs/protocol.md "Ensemble analysis"): X_max over
// X = |Sigma - Sigma_c|/Sigma_c and L_min over the sizes; summary over the good fits.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "yieldscale/analysis/scaling_fit.hpp"

namespace ys::analysis {

struct ScanOptions {
  std::vector<double> x_max{0.1, 0.15, 0.2, 0.3};
  double good_chi2_max = 2.5;  // "good" fit: converged, dof >= 1, chi2/n below this
  int max_iterations = 5;      // selection/fit iterations per configuration
  GridOptions grid{};
};

struct ScanEntry {
  double x_max = kNaN;
  int L_min = 0;
  ScalingFit fit;
  bool good = false;
  bool stable = false;                // the selected set stopped changing within max_iterations
  std::vector<std::size_t> selected;  // indices into the points given to the scan
};

// Points with L >= L_min and |Sigma - Sigma_c|/Sigma_c <= x_max (boundary included).
std::vector<std::size_t> select_points(const std::vector<ScalingPoint>& pts, double sigma_c,
                                       double x_max, int L_min);

bool is_good(const ScalingFit& f, double good_chi2_max);

// One (X_max, L_min) configuration: select at the current Sigma_c estimate, fit, reselect at
// the new Sigma_c, until the selection is stable or max_iterations fits were made. Each fit
// starts from `start` when given (bootstrap refits), otherwise from grid_start.
ScanEntry fit_configuration(const std::vector<ScalingPoint>& pts, double x_max, int L_min,
                            double sigma_c0, const ScanOptions& opt,
                            const std::optional<ScalingParams>& start = std::nullopt);

// Every X_max in opt.x_max and every L_min that leaves at least 2 sizes. The initial Sigma_c
// of every configuration comes from one fit to all the points (the best-determined estimate).
std::vector<ScanEntry> fss_scan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt);

struct ValueErr {
  double value = kNaN;
  double err = kNaN;
};

struct ScanSummary {
  ValueErr sigma_c, nu, beta_over_nu;
  int n_good = 0;
  std::optional<std::size_t> best;  // index of the good fit with the smallest |chi2/n - 1|
};

// Marks entries good (is_good), then: value = mean over good fits; uncertainty = half the
// range (max - min)/2 over good fits plus the mean one-sigma fit error, as the paper quotes
// "the scatter in results plus the typical width of the error bars".
ScanSummary summarize_scan(std::vector<ScanEntry>& entries, double good_chi2_max);

}  // namespace ys::analysis
