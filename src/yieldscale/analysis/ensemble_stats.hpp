// Per-point ensemble statistics (docs/protocol.md "Ensemble analysis"; censoring rule in
// "Mechanically stable (MS) criterion": censored trials are kept and treated honestly).
#pragma once
#include <limits>
#include <vector>

namespace ys::analysis {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MeanSem {
  double mean = kNaN;
  double sem = kNaN;  // standard error of the mean; NaN when it cannot be estimated
  int n = 0;          // number of values the estimate rests on
};

// Plain mean and standard error std/sqrt(n) (sample std, n-1). sem is NaN for n < 2.
MeanSem mean_sem(const std::vector<double>& values);

// Exponential maximum-likelihood mean with right censoring: sum of all values (censored ones
// at the strain they reached) divided by the number of uncensored values n_ms; its standard
// error is mean/sqrt(n_ms) (inverse Fisher information). n = n_ms. NaN when n_ms = 0.
MeanSem exponential_mle(const std::vector<double>& values, const std::vector<bool>& censored);

// Median of the values (mean of the two central ones for even n); NaN when empty.
double median(std::vector<double> values);

}  // namespace ys::analysis
