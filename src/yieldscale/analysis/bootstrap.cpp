#include "yieldscale/analysis/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "yieldscale/analysis/rng.hpp"

namespace ys::analysis {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

BootstrapResult bootstrap_fit(const std::vector<PointTrials>& points, Estimator est,
                              const ScanEntry& best, const ScanOptions& opt, int n_resamples,
                              std::uint64_t seed, double level) {
  BootstrapResult res;
  res.n_resamples = n_resamples;
  res.level = level;
  if (!best.fit.converged) return res;
  Rng rng(seed);
  std::array<std::vector<double>, 3> values;
  std::vector<double> g;
  std::vector<bool> c;
  for (int b = 0; b < n_resamples; ++b) {
    std::vector<ScalingPoint> pts;
    bool ok = true;
    for (const PointTrials& p : points) {
      const std::size_t n = p.gammas.size();
      g.resize(n);
      c.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = rng.index(n);
        g[i] = p.gammas[j];
        c[i] = p.censored[j];
      }
      ScalingPoint q;
      ok = ok && make_scaling_point(p.L, p.sigma, estimate(est, g, c), q);
      pts.push_back(q);
    }
    if (!ok) continue;  // a resampled point without a usable mean: the resample fails
    const ScanEntry e =
        fit_configuration(pts, best.x_max, best.L_min, best.fit.p.sigma_c, opt, best.fit.p);
    if (!e.fit.converged) continue;
    ++res.n_ok;
    values[0].push_back(e.fit.p.sigma_c);
    values[1].push_back(e.fit.p.nu);
    values[2].push_back(e.fit.p.beta_over_nu);
  }
  if (2 * res.n_ok < n_resamples || res.n_ok == 0) return res;
  const double lo = 0.5 * (1.0 - level), hi = 0.5 * (1.0 + level);
  for (std::size_t k = 0; k < 3; ++k)
    res.interval[k] = {quantile(values[k], lo), quantile(values[k], hi)};
  return res;
}

}  // namespace ys::analysis
