#include "yieldscale/analysis/procedure/curvature_sigma_c.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "yieldscale/analysis/numerics/rng.hpp"

namespace ys::analysis {

namespace {

// ln <g> per (L, Sigma); points without a usable positive mean are left out.
std::map<int, std::map<double, double>> log_means(const std::vector<PointTrials>& points,
                                                  Estimator est) {
  std::map<int, std::map<double, double>> out;
  for (const PointTrials& p : points) {
    if (p.gammas.size() < 2) continue;
    const MeanSem m = estimate(est, p.gammas, p.censored);
    if (m.mean > 0.0 && std::isfinite(m.mean)) out[p.L][p.sigma] = std::log(m.mean);
  }
  return out;
}

double first_sign_change(const std::vector<double>& s, const std::vector<double>& k) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (k[i] < 0.0 && k[i + 1] >= 0.0)
      return s[i] + (s[i + 1] - s[i]) * (-k[i]) / (k[i + 1] - k[i]);
  }
  return kNaN;
}

std::vector<CurvatureTriple> triples_of(const std::map<int, std::map<double, double>>& lm) {
  std::vector<int> sizes;
  for (const auto& [L, m] : lm) sizes.push_back(L);
  std::vector<CurvatureTriple> out;
  for (std::size_t a = 0; a + 2 < sizes.size(); ++a) {
    CurvatureTriple t{sizes[a], sizes[a + 1], sizes[a + 2], {}, {}, kNaN};
    const auto &m1 = lm.at(t.L1), &m2 = lm.at(t.L2), &m3 = lm.at(t.L3);
    const double l1 = std::log(t.L1), l2 = std::log(t.L2), l3 = std::log(t.L3);
    for (const auto& [sigma, g1] : m1) {
      const auto i2 = m2.find(sigma), i3 = m3.find(sigma);
      if (i2 == m2.end() || i3 == m3.end()) continue;
      const double s12 = (i2->second - g1) / (l2 - l1);
      const double s23 = (i3->second - i2->second) / (l3 - l2);
      t.sigma.push_back(sigma);
      t.kappa.push_back(s23 - s12);
    }
    if (t.sigma.size() < 3) continue;
    t.sigma_c = first_sign_change(t.sigma, t.kappa);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

std::vector<CurvatureTriple> curvature_triples(const std::vector<PointTrials>& points,
                                               Estimator est) {
  return triples_of(log_means(points, est));
}

CurvatureEstimate curvature_sigma_c(const std::vector<PointTrials>& points, Estimator est,
                                    int n_resamples, std::uint64_t seed) {
  CurvatureEstimate c;
  c.triples = curvature_triples(points, est);
  if (c.triples.empty()) return c;
  const CurvatureTriple& last = c.triples.back();
  c.sigma_c = last.sigma_c;
  c.L1 = last.L1;
  c.L2 = last.L2;
  c.L3 = last.L3;
  std::vector<double> boot;
  std::vector<PointTrials> drawn;
  for (int b = 0; b < n_resamples; ++b) {
    ResampleRng rng(derive_seed(seed, static_cast<std::uint64_t>(b)));
    resample_paired(points, rng, drawn);
    const auto ts = curvature_triples(drawn, est);
    // The same triple as the data's; a resample that lost it gives no value.
    for (const auto& t : ts) {
      if (t.L1 == c.L1 && t.L2 == c.L2 && t.L3 == c.L3 && std::isfinite(t.sigma_c)) {
        boot.push_back(t.sigma_c);
      }
    }
  }
  if (n_resamples > 0) {
    c.i68 = selection_free_interval(boot, n_resamples, 0.68);
    c.i95 = selection_free_interval(boot, n_resamples, 0.95);
    c.i68.n_total = c.i95.n_total = n_resamples;
  }
  return c;
}

}  // namespace ys::analysis
