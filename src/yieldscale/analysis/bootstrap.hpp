// Bootstrap of the finite-size-scaling fit: resample the trials within every point with
// replacement, recompute each point's mean and error with the same estimator, and refit the
// chosen (X_max, L_min) configuration (selection iterated as in the scan, LM started from the
// best fit). Percentile interval; fixed seed, so the result is reproducible.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "yieldscale/analysis/estimator.hpp"
#include "yieldscale/analysis/fss_scan.hpp"

namespace ys::analysis {

struct PointTrials {
  int L;
  double sigma;
  std::vector<double> gammas;
  std::vector<bool> censored;
};

struct BootstrapResult {
  int n_resamples = 0;  // requested
  int n_ok = 0;         // resamples whose refit converged
  double level = 0.68;
  // [lo, hi] percentile intervals for sigma_c, nu, beta/nu; NaN when fewer than half converged.
  std::array<std::array<double, 2>, 3> interval{{{kNaN, kNaN}, {kNaN, kNaN}, {kNaN, kNaN}}};
};

BootstrapResult bootstrap_fit(const std::vector<PointTrials>& points, Estimator est,
                              const ScanEntry& best, const ScanOptions& opt, int n_resamples,
                              std::uint64_t seed, double level = 0.68);

// Linear-interpolated quantile (q in [0, 1]) of the values; NaN when empty.
double quantile(std::vector<double> v, double q);

}  // namespace ys::analysis
