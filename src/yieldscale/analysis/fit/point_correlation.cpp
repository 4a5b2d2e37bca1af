#include "yieldscale/analysis/fit/point_correlation.hpp"

#include <gsl/gsl_linalg.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "yieldscale/analysis/fit/scaling_fit.hpp"
#include "yieldscale/analysis/numerics/gsl_errors.hpp"

namespace ys::analysis {

std::shared_ptr<const PointInfluence> point_influence(Estimator est,
                                                      const std::vector<double>& values,
                                                      const std::vector<bool>& censored,
                                                      const std::vector<int>& keys, double scale,
                                                      int set) {
  const std::size_t n = values.size();
  if (n < 2 || keys.size() != n || censored.size() != n) return nullptr;
  double sum = 0.0;
  int n_ms = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += values[i];
    if (!censored[i]) ++n_ms;
  }
  if (!(sum > 0.0) || !std::isfinite(sum) || n_ms == 0) return nullptr;
  const bool mle = est == Estimator::mean_mle;
  const double m = mle ? sum / n_ms : sum / static_cast<double>(n);
  std::map<int, double> by_key;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = mle ? (censored[i] ? 0.0 : 1.0) : 1.0;
    by_key[keys[i]] += (values[i] - d * m) / sum;
  }
  auto out = std::make_shared<PointInfluence>();
  out->scale = scale;
  out->set = set;
  for (const auto& [k, v] : by_key) {
    out->keys.push_back(k);
    out->psi.push_back(v);
  }
  return out;
}

double influence_correlation(const PointInfluence& a, const PointInfluence& b) {
  if (a.set != b.set) return 0.0;
  double saa = 0.0, sbb = 0.0, sab = 0.0;
  for (double v : a.psi) saa += v * v;
  for (double v : b.psi) sbb += v * v;
  std::size_t i = 0, j = 0;
  while (i < a.keys.size() && j < b.keys.size()) {
    if (a.keys[i] < b.keys[j]) {
      ++i;
    } else if (b.keys[j] < a.keys[i]) {
      ++j;
    } else {
      sab += a.psi[i++] * b.psi[j++];
    }
  }
  const double den = std::sqrt(saa * sbb);
  return den > 0.0 ? sab / den : 0.0;
}

std::vector<double> size_correlation(const std::vector<ScalingPoint>& pts,
                                     const std::vector<std::size_t>& idx, bool& any) {
  const std::size_t m = idx.size();
  std::vector<double> r(m * m, 0.0);
  any = false;
  for (std::size_t a = 0; a < m; ++a) {
    r[a * m + a] = 1.0;
    for (std::size_t b = 0; b < a; ++b) {
      const PointInfluence& ia = *pts[idx[a]].infl;
      const PointInfluence& ib = *pts[idx[b]].infl;
      const double s = ia.scale == ib.scale ? ia.scale : std::sqrt(ia.scale * ib.scale);
      const double x = s * influence_correlation(ia, ib);
      any = any || x != 0.0;
      r[a * m + b] = r[b * m + a] = x;
    }
  }
  return r;
}

Whitening::Whitening(const std::vector<ScalingPoint>& pts) {
  std::map<int, std::vector<std::size_t>> by_size;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].infl) by_size[pts[i].L].push_back(i);
  const GslErrorsReturned gsl_errors;
  for (auto& [L, idx] : by_size) {
    const std::size_t m = idx.size();
    if (m < 2) continue;
    bool correlated = false;
    std::vector<double> rv = size_correlation(pts, idx, correlated);
    gsl_matrix_view rm = gsl_matrix_view_array(rv.data(), m, m);
    gsl_matrix* R = &rm.matrix;
    if (correlated) {
      if (gsl_linalg_cholesky_decomp1(R) == GSL_SUCCESS) {
        Block blk;
        blk.idx = idx;
        blk.l.assign(m * m, 0.0);
        for (std::size_t a = 0; a < m; ++a)
          for (std::size_t b = 0; b <= a; ++b) blk.l[a * m + b] = gsl_matrix_get(R, a, b);
        blocks_.push_back(std::move(blk));
      } else {
        ++n_not_pd_;
      }
    }
  }
}

void Whitening::apply(std::vector<double>& u) const {
  for (const Block& blk : blocks_) {
    const std::size_t m = blk.idx.size();
    for (std::size_t a = 0; a < m; ++a) {
      double v = u[blk.idx[a]];
      for (std::size_t b = 0; b < a; ++b) v -= blk.l[a * m + b] * u[blk.idx[b]];
      u[blk.idx[a]] = v / blk.l[a * m + a];
    }
  }
}

void Whitening::apply_columns(std::vector<double>& J, std::size_t p) const {
  for (const Block& blk : blocks_) {
    const std::size_t m = blk.idx.size();
    for (std::size_t k = 0; k < p; ++k) {
      for (std::size_t a = 0; a < m; ++a) {
        double v = J[blk.idx[a] * p + k];
        for (std::size_t b = 0; b < a; ++b) v -= blk.l[a * m + b] * J[blk.idx[b] * p + k];
        J[blk.idx[a] * p + k] = v / blk.l[a * m + a];
      }
    }
  }
}

void Whitening::whiten_lsq(std::vector<double>& X, std::size_t p, std::vector<double>& y,
                           std::vector<double>& w, const std::vector<double>& e) const {
  if (identity()) return;
  for (std::size_t i = 0; i < y.size(); ++i) {
    for (std::size_t k = 0; k < p; ++k) X[i * p + k] /= e[i];
    y[i] /= e[i];
    w[i] = 1.0;
  }
  apply_columns(X, p);
  apply(y);
}

PointCorrelationSummary point_correlation_summary(const std::vector<ScalingPoint>& pts, bool used,
                                                  double scale) {
  PointCorrelationSummary out;
  out.used = used;
  out.scale = used ? scale : 0.0;
  if (!used) return out;
  out.not_positive_definite = Whitening(pts).not_positive_definite();
  std::map<int, std::vector<const ScalingPoint*>> by_size;
  for (const ScalingPoint& q : pts)
    if (q.infl) by_size[q.L].push_back(&q);
  for (auto& [L, v] : by_size) {
    std::sort(v.begin(), v.end(),
              [](const ScalingPoint* a, const ScalingPoint* b) { return a->sigma < b->sigma; });
    PointCorrelationSize& s = out.sizes.emplace_back();
    s.L = L;
    for (std::size_t i = 0; i < v.size(); ++i) {
      s.sigma.push_back(v[i]->sigma);
      if (i + 1 < v.size())
        s.rho_next.push_back(influence_correlation(*v[i]->infl, *v[i + 1]->infl));
    }
  }
  return out;
}

}  // namespace ys::analysis
