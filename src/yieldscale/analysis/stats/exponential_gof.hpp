// Check of the exponential form P(g) = <g>^-1 exp(-g/<g>) (docs/protocol.md "Ensemble analysis").
// Statistic: Kolmogorov-Smirnov distance between the Kaplan-Meier CDF (the empirical CDF when
// nothing is censored) and the exponential CDF with the censored MLE mean, over the observed
// range. The mean is estimated from the data, so the p-value comes from a parametric bootstrap
// (Lilliefors correction): samples of the same size drawn from that exponential, censored at
// the smallest censored value of the data (if any), with the mean re-estimated on each.
#pragma once
#include <cstdint>
#include <vector>

namespace ys::analysis {

struct GofResult {
  double statistic;  // NaN when the data cannot be tested (fewer than 2 values, no MS trial)
  double p_value;    // (1 + #{D_b >= D}) / (1 + B)
};

double ks_exponential(const std::vector<double>& values, const std::vector<bool>& censored,
                      double mean);

GofResult exponential_gof(const std::vector<double>& values, const std::vector<bool>& censored,
                          int n_resamples, std::uint64_t seed);

}  // namespace ys::analysis
