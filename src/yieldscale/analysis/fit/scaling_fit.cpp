#include "yieldscale/analysis/fit/scaling_fit.hpp"

#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"
#include "yieldscale/analysis/numerics/lm_fit.hpp"
#include "yieldscale/analysis/numerics/weighted_lsq.hpp"

namespace ys::analysis {

namespace {

double poly(const std::array<double, 4>& a, double x) {
  return a[0] + x * (a[1] + x * (a[2] + x * a[3]));
}

std::size_t n_sizes(const std::vector<ScalingPoint>& pts) {
  std::set<int> sizes;
  for (const auto& q : pts) sizes.insert(q.L);
  return sizes.size();
}

}  // namespace

bool fit_fixed_sigma_c_nu(const std::vector<ScalingPoint>& pts, double sigma_c, double nu,
                          ScalingParams& out, double& chi2) {
  return fit_fixed_sigma_c_nu(pts, Whitening(pts), sigma_c, nu, out, chi2);
}

// Weighted linear fit of y_i against (-log L, 1, x, x^2, x^3) for fixed (Sigma_c, nu); with
// correlated points, the rows scaled by 1/e_i and whitened, at unit weights.
bool fit_fixed_sigma_c_nu(const std::vector<ScalingPoint>& pts, const Whitening& wh, double sigma_c,
                          double nu, ScalingParams& out, double& chi2) {
  const std::size_t n = pts.size();
  std::vector<double> X(n * 5), y(n), w(n), c;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = scaled_x(sigma_c, nu, pts[i].L, pts[i].sigma);
    double* row = &X[i * 5];
    row[0] = -std::log(static_cast<double>(pts[i].L));
    row[1] = 1.0;
    row[2] = x;
    row[3] = x * x;
    row[4] = x * x * x;
    y[i] = pts[i].y;
    w[i] = 1.0 / (pts[i].e * pts[i].e);
  }
  if (!wh.identity()) {
    std::vector<double> e(n);
    for (std::size_t i = 0; i < n; ++i) e[i] = pts[i].e;
    wh.whiten_lsq(X, 5, y, w, e);
  }
  const bool ok = weighted_lsq(X, 5, y, w, c, chi2);
  out.sigma_c = sigma_c;
  out.nu = nu;
  out.beta_over_nu = c[0];
  for (std::size_t k = 0; k < 4; ++k) out.poly[k] = c[k + 1];
  return ok;
}

namespace {

// One point's row of the analytic Jacobian of r = (y - m)/e for the seven parameters the plain
// and the corrected models share (Sigma_c, nu, beta/nu, the cubic's four coefficients):
// m = -b log L + P(x), x = (Sigma - Sigma_c) L^(1/nu).
void scaling_row(const ScalingParams& p, const ScalingPoint& pt, double* row) {
  const double lnL = std::log(static_cast<double>(pt.L));
  const double Lp = std::exp(lnL / p.nu);
  const double x = (pt.sigma - p.sigma_c) * Lp;
  const double dP = p.poly[1] + x * (2.0 * p.poly[2] + x * 3.0 * p.poly[3]);
  const double s = -1.0 / pt.e;  // dr/dm
  row[0] = s * dP * (-Lp);
  row[1] = s * dP * x * lnL * (-1.0 / (p.nu * p.nu));
  row[2] = s * (-lnL);
  row[3] = s;
  row[4] = s * x;
  row[5] = s * x * x;
  row[6] = s * x * x * x;
}

}  // namespace

bool make_scaling_point(int L, double sigma, const MeanSem& m, ScalingPoint& out) {
  if (!(m.mean > 0.0) || !std::isfinite(m.mean) || !(m.sem > 0.0) || !std::isfinite(m.sem)) {
    return false;
  }
  out = {L, sigma, -std::log(m.mean), m.sem / m.mean};
  return true;
}

double scaled_x(double sigma_c, double nu, int L, double sigma) {
  return (sigma - sigma_c) * std::pow(static_cast<double>(L), 1.0 / nu);
}

double scaling_model(const ScalingParams& p, int L, double sigma) {
  return -p.beta_over_nu * std::log(static_cast<double>(L)) +
         poly(p.poly, scaled_x(p.sigma_c, p.nu, L, sigma));
}

double scaling_chi2(const std::vector<ScalingPoint>& pts, const ScalingParams& p) {
  std::vector<double> u(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    u[i] = (pts[i].y - scaling_model(p, pts[i].L, pts[i].sigma)) / pts[i].e;
  Whitening(pts).apply(u);
  double chi2 = 0.0;
  for (double r : u) chi2 += r * r;
  return chi2;
}

double reduced_chi2(double chi2, int n_points, int n_params) {
  const int dof = n_points - n_params;
  return dof >= 1 ? chi2 / dof : kNaN;
}

ScalingParams grid_start(const std::vector<ScalingPoint>& pts, const GridOptions& g) {
  ScalingParams best;
  if (pts.size() < 6 || n_sizes(pts) < 2) return best;
  const GslErrorsReturned gsl_errors;
  double lo = pts[0].sigma, hi = pts[0].sigma;
  for (const auto& q : pts) {
    lo = std::min(lo, q.sigma);
    hi = std::max(hi, q.sigma);
  }
  double best_chi2 = INFINITY;
  const Whitening wh(pts);
  for (int i = 0; i < g.n_sigma_c; ++i) {
    const double sc = g.n_sigma_c > 1 ? lo + (hi - lo) * i / (g.n_sigma_c - 1) : 0.5 * (lo + hi);
    for (int j = 0; j < g.n_nu; ++j) {
      const double nu = g.nu_min * std::pow(g.nu_max / g.nu_min, j / std::max(1.0, g.n_nu - 1.0));
      ScalingParams p;
      double chi2 = 0.0;
      if (fit_fixed_sigma_c_nu(pts, wh, sc, nu, p, chi2) && chi2 < best_chi2) {
        best_chi2 = chi2;
        best = p;
      }
    }
  }
  return best;
}

ScalingFit fit_scaling(const std::vector<ScalingPoint>& pts, const ScalingParams& start) {
  ScalingFit fit;
  fit.n_points = static_cast<int>(pts.size());
  fit.dof = fit.n_points - kScalingParams;
  if (fit.dof < 1 || n_sizes(pts) < 2 || !std::isfinite(start.sigma_c)) return fit;
  const std::vector<double> p0{start.sigma_c, start.nu,      start.beta_over_nu, start.poly[0],
                               start.poly[1], start.poly[2], start.poly[3]};
  auto unpack = [](const std::vector<double>& v) {
    return ScalingParams{v[0], v[1], v[2], {v[3], v[4], v[5], v[6]}};
  };
  const Whitening wh(pts);
  const ResidualFn residuals = [&](const std::vector<double>& v, std::vector<double>& r) {
    const ScalingParams p = unpack(v);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      r[i] = (pts[i].y - scaling_model(p, pts[i].L, pts[i].sigma)) / pts[i].e;
    }
    wh.apply(r);
  };
  // Analytic Jacobian of r_i = (y_i - m_i)/e_i, m = -b log L + P(x), x = (Sigma - Sigma_c) L^(1/nu)
  // (then whitened, as the residuals).
  const JacobianFn jacobian = [&](const std::vector<double>& v, std::vector<double>& J) {
    const ScalingParams p = unpack(v);
    for (std::size_t i = 0; i < pts.size(); ++i) scaling_row(p, pts[i], &J[i * kScalingParams]);
    wh.apply_columns(J, kScalingParams);
  };
  const LmResult lm = lm_fit(pts.size(), p0, residuals, 500, jacobian);
  fit.p = unpack(lm.p);
  fit.err = unpack(lm.err);
  fit.chi2 = lm.chi2;
  if (lm.corr.size() == static_cast<std::size_t>(kScalingParams * kScalingParams)) {
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) fit.corr[a * 3 + b] = lm.corr[a * kScalingParams + b];
  }
  fit.converged = lm.converged && fit.p.nu > 0.0;
  return fit;
}

double correction_model(const ScalingParams& p, double c, double omega, int L, double sigma) {
  const double q = 1.0 + c * std::pow(static_cast<double>(L), -omega);
  return scaling_model(p, L, sigma) + std::log(std::max(q, kCorrectionFloor));
}

CorrectionFit fit_scaling_correction(const std::vector<ScalingPoint>& pts,
                                     const ScalingParams& start, double omega, double c0) {
  CorrectionFit out;
  out.omega = omega;
  ScalingFit& fit = out.fit;
  fit.n_points = static_cast<int>(pts.size());
  fit.dof = fit.n_points - kCorrectionParams;
  if (fit.dof < 1 || n_sizes(pts) < 3 || !std::isfinite(start.sigma_c) || !std::isfinite(omega)) {
    return out;
  }
  const std::vector<double> p0{start.sigma_c, start.nu,      start.beta_over_nu, start.poly[0],
                               start.poly[1], start.poly[2], start.poly[3],      c0};
  auto unpack = [](const std::vector<double>& v) {
    return ScalingParams{v[0], v[1], v[2], {v[3], v[4], v[5], v[6]}};
  };
  const Whitening wh(pts);
  const ResidualFn residuals = [&](const std::vector<double>& v, std::vector<double>& r) {
    const ScalingParams p = unpack(v);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      r[i] = (pts[i].y - correction_model(p, v[7], omega, pts[i].L, pts[i].sigma)) / pts[i].e;
    }
    wh.apply(r);
  };
  // As fit_scaling's Jacobian, plus d/dc log(1 + c L^-omega) = L^-omega / (1 + c L^-omega)
  // (zero where the term is held at the floor).
  const JacobianFn jacobian = [&](const std::vector<double>& v, std::vector<double>& J) {
    const ScalingParams p = unpack(v);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      double* row = &J[i * kCorrectionParams];
      scaling_row(p, pts[i], row);
      const double Lw = std::exp(-omega * std::log(static_cast<double>(pts[i].L)));
      const double q = 1.0 + v[7] * Lw;
      const double s = -1.0 / pts[i].e;  // dr/dm
      row[7] = q > kCorrectionFloor ? s * Lw / q : 0.0;
    }
    wh.apply_columns(J, kCorrectionParams);
  };
  const LmResult lm = lm_fit(pts.size(), p0, residuals, 500, jacobian);
  fit.p = unpack(lm.p);
  fit.err = unpack(lm.err);
  fit.chi2 = lm.chi2;
  out.c = lm.p[7];
  out.c_err = lm.err[7];
  bool finite = true;
  for (double e : lm.err) finite = finite && std::isfinite(e);
  fit.converged = lm.converged && finite && fit.p.nu > 0.0;
  return out;
}

}  // namespace ys::analysis
