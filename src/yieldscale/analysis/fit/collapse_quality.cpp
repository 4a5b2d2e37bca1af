#include "yieldscale/analysis/fit/collapse_quality.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multimin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"

namespace ys::analysis {

namespace {

struct Scaled {
  double x, y, e;
};

using Curves = std::map<int, std::vector<Scaled>>;  // per size, sorted by x

Curves scale(const std::vector<ScalingPoint>& pts, double sigma_c, double nu, double b) {
  Curves c;
  for (const auto& q : pts) {
    const double lnL = std::log(static_cast<double>(q.L));
    c[q.L].push_back({(q.sigma - sigma_c) * std::exp(lnL / nu), q.y + b * lnL, q.e});
  }
  for (auto& [L, v] : c) {
    std::sort(v.begin(), v.end(), [](const Scaled& a, const Scaled& b2) { return a.x < b2.x; });
  }
  return c;
}

struct Problem {
  const std::vector<ScalingPoint>* pts;
  HHBounds bounds;
};

double objective(const gsl_vector* v, void* data) {
  const auto* pr = static_cast<const Problem*>(data);
  for (std::size_t k = 0; k < 3; ++k) {
    const double x = gsl_vector_get(v, k);
    if (!(x >= pr->bounds.lo[k] && x <= pr->bounds.hi[k])) return GSL_POSINF;
  }
  const double s =
      hh_quality(*pr->pts, gsl_vector_get(v, 0), gsl_vector_get(v, 1), gsl_vector_get(v, 2));
  return std::isfinite(s) && gsl_vector_get(v, 1) > 0.0 ? s : GSL_POSINF;
}

}  // namespace

double hh_quality(const std::vector<ScalingPoint>& pts, double sigma_c, double nu,
                  double beta_over_nu) {
  const Curves curves = scale(pts, sigma_c, nu, beta_over_nu);
  double sum = 0.0;
  int n = 0;
  for (const auto& [L, own] : curves) {
    for (const Scaled& p : own) {
      // Weighted sums over the bracketing neighbours from every other size.
      double k = 0, kx = 0, ky = 0, kxx = 0, kxy = 0;
      int used = 0;
      for (const auto& [L2, other] : curves) {
        if (L2 == L) continue;
        for (std::size_t j = 0; j + 1 < other.size(); ++j) {
          if (other[j].x <= p.x && p.x <= other[j + 1].x) {
            for (const Scaled* q : {&other[j], &other[j + 1]}) {
              const double w = 1.0 / (q->e * q->e);
              k += w;
              kx += w * q->x;
              ky += w * q->y;
              kxx += w * q->x * q->x;
              kxy += w * q->x * q->y;
            }
            ++used;
            break;
          }
        }
      }
      if (used == 0) continue;
      const double delta = k * kxx - kx * kx;
      if (!(delta > 0.0)) continue;
      const double m = (k * kxy - kx * ky) / delta;
      const double b = (kxx * ky - kx * kxy) / delta;
      const double Y = b + m * p.x;
      const double dY2 = (kxx - 2.0 * kx * p.x + k * p.x * p.x) / delta;
      sum += (p.y - Y) * (p.y - Y) / (p.e * p.e + dY2);
      ++n;
    }
  }
  return n > 0 ? sum / n : INFINITY;
}

namespace {

// The errors from the Hessian of S at the minimum p (r.S), by central differences. Steps: grown
// from 0.1% of each value until S rises by >= 0.05 along the axis, so the differences see the
// bowl of S rather than the kinks of the interpolation.
void curvature_errors(const std::vector<ScalingPoint>& pts, const std::array<double, 3>& p,
                      HHResult& r) {
  auto S = [&](std::array<double, 3> q) { return hh_quality(pts, q[0], q[1], q[2]); };
  std::array<double, 3> h{};
  for (std::size_t k = 0; k < 3; ++k) {
    h[k] = 1e-3 * std::max(std::abs(p[k]), 0.1);
    for (int it = 0; it < 20; ++it) {
      std::array<double, 3> up = p, down = p;
      up[k] += h[k];
      down[k] -= h[k];
      if (std::min(S(up), S(down)) - r.S >= 0.05) break;
      h[k] *= 2.0;
    }
  }
  gsl_matrix* H = gsl_matrix_alloc(3, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i; j < 3; ++j) {
      auto at = [&](double si, double sj) {
        std::array<double, 3> q = p;
        q[i] += si * h[i];
        q[j] += sj * h[j];
        return S(q);
      };
      const double d = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4.0 * h[i] * h[j]);
      gsl_matrix_set(H, i, j, d);
      gsl_matrix_set(H, j, i, d);
    }
  }
  if (gsl_linalg_cholesky_decomp1(H) == GSL_SUCCESS &&
      gsl_linalg_cholesky_invert(H) == GSL_SUCCESS) {
    r.sigma_c_err = std::sqrt(2.0 * gsl_matrix_get(H, 0, 0));
    r.nu_err = std::sqrt(2.0 * gsl_matrix_get(H, 1, 1));
    r.beta_over_nu_err = std::sqrt(2.0 * gsl_matrix_get(H, 2, 2));
  }
  gsl_matrix_free(H);
}

}  // namespace

HHResult minimise_hh(const std::vector<ScalingPoint>& pts, const ScalingParams& start,
                     const HHBounds& bounds, bool with_errors) {
  HHResult r;
  if (!std::isfinite(start.sigma_c) || !(start.nu > 0.0)) return r;
  const GslErrorsReturned gsl_errors;
  Problem pr{&pts, bounds};
  gsl_multimin_function f{objective, 3, &pr};
  gsl_vector* x = gsl_vector_alloc(3);
  gsl_vector* step = gsl_vector_alloc(3);
  std::array<double, 3> p0{start.sigma_c, start.nu, start.beta_over_nu};
  for (std::size_t k = 0; k < 3; ++k) {
    // A start outside the box is moved just inside it.
    const double w = bounds.hi[k] - bounds.lo[k];
    const double margin = std::isfinite(w) ? 0.01 * w : 0.0;
    p0[k] = std::clamp(p0[k], bounds.lo[k] + margin, bounds.hi[k] - margin);
    gsl_vector_set(x, k, p0[k]);
    gsl_vector_set(step, k, std::max(0.05 * std::abs(p0[k]), k == 2 ? 0.05 : 1e-3));
  }
  gsl_multimin_fminimizer* s = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3);
  gsl_multimin_fminimizer_set(s, &f, x, step);
  int status = GSL_CONTINUE;
  for (int it = 0; it < 2000 && status == GSL_CONTINUE; ++it) {
    if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS) break;
    status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-7);
  }
  std::array<double, 3> p{};
  for (std::size_t k = 0; k < 3; ++k) p[k] = gsl_vector_get(s->x, k);
  r.sigma_c = p[0];
  r.nu = p[1];
  r.beta_over_nu = p[2];
  r.S = s->fval;
  r.converged = status == GSL_SUCCESS && std::isfinite(r.S);
  for (std::size_t k = 0; k < 3; ++k) {
    const double w = bounds.hi[k] - bounds.lo[k];
    if (std::isfinite(w) && (p[k] - bounds.lo[k] < 0.01 * w || bounds.hi[k] - p[k] < 0.01 * w)) {
      r.at_bound = true;
    }
  }
  gsl_multimin_fminimizer_free(s);
  gsl_vector_free(step);
  gsl_vector_free(x);
  if (!r.converged || !with_errors) return r;

  curvature_errors(pts, p, r);
  return r;
}

}  // namespace ys::analysis
