#include "yieldscale/analysis/stats/exponential_gof.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/stats/ensemble_stats.hpp"
#include "yieldscale/analysis/stats/kaplan_meier.hpp"

namespace ys::analysis {

double ks_exponential(const std::vector<double>& values, const std::vector<bool>& censored,
                      double mean) {
  const KaplanMeier km = kaplan_meier(values, censored);
  auto cdf = [mean](double t) { return -std::expm1(-t / mean); };
  double d = 0.0;
  // At each step compare the model with the KM CDF just before and at the step.
  for (std::size_t k = 1; k < km.t.size(); ++k) {
    const double f = cdf(km.t[k]);
    d = std::max({d, std::abs(f - (1.0 - km.S[k - 1])), std::abs(f - (1.0 - km.S[k]))});
  }
  return d;
}

GofResult exponential_gof(const std::vector<double>& values, const std::vector<bool>& censored,
                          int n_resamples, std::uint64_t seed) {
  const MeanSem mle = exponential_mle(values, censored);
  if (values.size() < 2 || !std::isfinite(mle.mean)) return {kNaN, kNaN};
  const double d = ks_exponential(values, censored, mle.mean);

  double cap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (censored[i]) cap = std::min(cap, values[i]);
  }
  ResampleRng rng(seed);
  std::vector<double> sample(values.size());
  std::vector<bool> cens(values.size());
  int exceed = 0;
  int done = 0;
  for (int b = 0; b < n_resamples; ++b) {
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const double g = rng.exponential(mle.mean);
      cens[i] = g >= cap;
      sample[i] = std::min(g, cap);
    }
    const MeanSem m = exponential_mle(sample, cens);
    if (!std::isfinite(m.mean)) continue;  // all censored: not comparable with the data
    ++done;
    if (ks_exponential(sample, cens, m.mean) >= d) ++exceed;
  }
  if (done == 0) return {d, kNaN};
  return {d, (1.0 + exceed) / (1.0 + done)};
}

}  // namespace ys::analysis
