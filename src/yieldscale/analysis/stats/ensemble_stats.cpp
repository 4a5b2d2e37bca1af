#include "yieldscale/analysis/stats/ensemble_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ys::analysis {

MeanSem mean_sem(const std::vector<double>& values) {
  MeanSem r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n < 2) return r;
  double ss = 0.0;
  for (double v : values) ss += (v - r.mean) * (v - r.mean);
  r.sem = std::sqrt(ss / (r.n - 1)) / std::sqrt(static_cast<double>(r.n));
  return r;
}

MeanSem exponential_mle(const std::vector<double>& values, const std::vector<bool>& censored) {
  if (values.size() != censored.size()) {
    throw std::invalid_argument("exponential_mle: values and censored flags differ in length");
  }
  MeanSem r;
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (!censored[i]) ++r.n;
  }
  if (r.n == 0) return r;
  r.mean = sum / r.n;
  r.sem = r.mean / std::sqrt(static_cast<double>(r.n));
  return r;
}

MeanSem exponential_mle_robust(const std::vector<double>& values,
                               const std::vector<bool>& censored) {
  MeanSem r = exponential_mle(values, censored);
  const std::size_t N = values.size();
  if (r.n == 0 || N < 2) {
    r.sem = kNaN;
    return r;
  }
  double ss = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double u = values[i] - (censored[i] ? 0.0 : r.mean);
    ss += u * u;
  }
  const double n_ms = static_cast<double>(r.n);
  r.sem = std::sqrt(ss / (n_ms * n_ms) * static_cast<double>(N) / static_cast<double>(N - 1));
  return r;
}

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  // NaN breaks std::sort's strict weak order (undefined behaviour): the median of values with a
  // NaN is NaN.
  for (double v : values)
    if (std::isnan(v)) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace ys::analysis
