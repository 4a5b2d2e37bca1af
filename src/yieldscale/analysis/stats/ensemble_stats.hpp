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

// The same mean with a standard error that does not assume the values are exponential: the
// robust (sandwich) variance of the censored exponential MLE, sum_i (g_i - d_i mean)^2 / n_ms^2
// (d_i = 1 for an MS value, 0 for a censored one), times N/(N-1) over the N values. Without
// censoring it is the sample standard deviation over sqrt(N): the paper's e_i (App. B), which
// the Fisher error mean/sqrt(n_ms) misstates wherever P(gamma) is not exponential (broader at
// small L, peaked at large L). NaN sem for N < 2. This is the mean_mle estimator's error.
MeanSem exponential_mle_robust(const std::vector<double>& values,
                               const std::vector<bool>& censored);

// Median of the values (mean of the two central ones for even n); NaN when empty or when a
// value is NaN.
double median(std::vector<double> values);

}  // namespace ys::analysis
