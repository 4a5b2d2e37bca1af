#include "yieldscale/analysis/fit/profile_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/numerics/gsl_errors.hpp"
#include "yieldscale/analysis/numerics/weighted_lsq.hpp"

namespace ys::analysis {

namespace {

// For fixed (Sigma_c, nu) the residual chi2 of the cubic, as a function of beta/nu b, is the
// quadratic ryy + 2 b ryl + b^2 rll: the target y + b log L is linear in b and the projection
// onto the cubic's columns is linear.
struct NodeQuadratic {
  double ryy = kNaN, ryl = kNaN, rll = kNaN;
  bool ok = false;
  double at(double b) const { return ryy + 2.0 * b * ryl + b * b * rll; }
  double min_b() const { return rll > 0.0 ? -ryl / rll : kNaN; }
};

NodeQuadratic node_quadratic(const std::vector<ScalingPoint>& pts, const Whitening& wh,
                             double sigma_c, double nu) {
  const std::size_t n = pts.size();
  constexpr std::size_t kCols = 6;  // 1, x, x^2, x^3 | y | log L
  std::vector<double> Z(n * kCols), dummy(n, 0.0), w(n), e(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = scaled_x(sigma_c, nu, pts[i].L, pts[i].sigma);
    double* row = &Z[i * kCols];
    row[0] = 1.0;
    row[1] = x;
    row[2] = x * x;
    row[3] = x * x * x;
    row[4] = pts[i].y;
    row[5] = std::log(static_cast<double>(pts[i].L));
    e[i] = pts[i].e;
    w[i] = 1.0 / (e[i] * e[i]);
  }
  if (!wh.identity()) wh.whiten_lsq(Z, kCols, dummy, w, e);
  std::vector<double> X(n * 4), yy(n), ll(n), sum(n), c;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 4; ++k) X[i * 4 + k] = Z[i * kCols + k];
    yy[i] = Z[i * kCols + 4];
    ll[i] = Z[i * kCols + 5];
    sum[i] = yy[i] + ll[i];
  }
  NodeQuadratic q;
  double c_yy = kNaN, c_ll = kNaN, c_sum = kNaN;
  if (!weighted_lsq(X, 4, yy, w, c, c_yy) || !weighted_lsq(X, 4, ll, w, c, c_ll) ||
      !weighted_lsq(X, 4, sum, w, c, c_sum)) {
    return q;
  }
  q.ryy = c_yy;
  q.rll = c_ll;
  q.ryl = 0.5 * (c_sum - c_yy - c_ll);
  q.ok = std::isfinite(q.ryy) && std::isfinite(q.ryl) && std::isfinite(q.rll);
  return q;
}

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(std::max(n, 1)));
  for (int i = 0; i < n; ++i) v[i] = n > 1 ? lo + (hi - lo) * i / (n - 1) : 0.5 * (lo + hi);
  return v;
}

std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(std::max(n, 1)));
  for (int i = 0; i < n; ++i) v[i] = lo * std::pow(hi / lo, n > 1 ? i / (n - 1.0) : 0.5);
  return v;
}

void fill_profile(Profile1D& p) {
  const auto it = std::min_element(p.delta.begin(), p.delta.end(), [](double a, double b) {
    return std::isfinite(a) && (!std::isfinite(b) || a < b);
  });
  if (it == p.delta.end() || !std::isfinite(*it)) return;
  p.best = p.x[static_cast<std::size_t>(it - p.delta.begin())];
  set_profile_intervals(p);
}

std::size_t n_sizes(const std::vector<ScalingPoint>& pts) {
  std::set<int> s;
  for (const auto& q : pts) s.insert(q.L);
  return s.size();
}

}  // namespace

Crossing profile_crossing(const std::vector<double>& x, const std::vector<double>& delta,
                          double level) {
  Crossing c;
  std::size_t best = delta.size();
  for (std::size_t i = 0; i < delta.size(); ++i) {
    if (std::isfinite(delta[i]) && (best == delta.size() || delta[i] < delta[best])) best = i;
  }
  if (best == delta.size()) return c;
  // Outward from the minimum: the first node above the level closes the side. A non-finite
  // node (no fit) is not evidence against the value; the side stays open through it.
  std::size_t i = best;
  while (i > 0 && !(std::isfinite(delta[i - 1]) && delta[i - 1] > level)) --i;
  if (i == 0) {
    c.lo = x.front();
    c.open_lo = true;
  } else {
    const double d0 = delta[i - 1], d1 = std::isfinite(delta[i]) ? delta[i] : level;
    c.lo = x[i - 1] + (x[i] - x[i - 1]) * (d0 - level) / (d0 - d1);
  }
  std::size_t j = best;
  while (j + 1 < delta.size() && !(std::isfinite(delta[j + 1]) && delta[j + 1] > level)) ++j;
  if (j + 1 == delta.size()) {
    c.hi = x.back();
    c.open_hi = true;
  } else {
    const double d1 = delta[j + 1], d0 = std::isfinite(delta[j]) ? delta[j] : level;
    c.hi = x[j] + (x[j + 1] - x[j]) * (level - d0) / (d1 - d0);
  }
  return c;
}

void set_profile_intervals(Profile1D& p) {
  const Crossing c68 = profile_crossing(p.x, p.delta, 1.0);
  const Crossing c95 = profile_crossing(p.x, p.delta, 3.841458820694124);
  p.i68 = {c68.lo, c68.hi};
  p.i95 = {c95.lo, c95.hi};
  p.open_lo68 = c68.open_lo;
  p.open_hi68 = c68.open_hi;
  p.open_lo95 = c95.open_lo;
  p.open_hi95 = c95.open_hi;
}

ProfileResult profile_likelihood(const std::vector<ScalingPoint>& pts, double sc_lo, double sc_hi,
                                 double fit_chi2, const ProfileOptions& opt) {
  ProfileResult r;
  r.n_points = static_cast<int>(pts.size());
  r.dof = r.n_points - kScalingParams;
  if (r.dof < 1 || n_sizes(pts) < 2 || !(sc_hi > sc_lo)) return r;
  const GslErrorsReturned gsl_errors;
  const Whitening wh(pts);
  r.grid_sigma_c = linspace(sc_lo, sc_hi, opt.n_sigma_c);
  r.grid_nu = logspace(opt.nu_min, opt.nu_max, opt.n_nu);
  r.grid_bn = linspace(opt.bn_min, opt.bn_max, opt.n_bn);
  const std::size_t ns = r.grid_sigma_c.size(), nn = r.grid_nu.size(), nb = r.grid_bn.size();
  std::vector<double> chi_sc_nu(ns * nn, kNaN), chi_sc_bn(ns * nb, kNaN);
  std::vector<double> chi_bn(nb, kNaN);
  double chi_min = std::isfinite(fit_chi2) ? fit_chi2 : INFINITY;
  auto lower = [](double& slot, double v) {
    if (std::isfinite(v) && (!std::isfinite(slot) || v < slot)) slot = v;
  };
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < nn; ++b) {
      const NodeQuadratic q = node_quadratic(pts, wh, r.grid_sigma_c[a], r.grid_nu[b]);
      if (!q.ok) continue;
      // beta/nu free: the quadratic's minimum (only inside the searched beta/nu range, so that
      // the three profiles describe one region of parameter space).
      const double bstar = std::clamp(q.min_b(), opt.bn_min, opt.bn_max);
      const double c_free = std::isfinite(bstar) ? q.at(bstar) : kNaN;
      chi_sc_nu[a * nn + b] = c_free;
      lower(chi_min, c_free);
      for (std::size_t k = 0; k < nb; ++k) {
        const double cb = q.at(r.grid_bn[k]);
        lower(chi_sc_bn[a * nb + k], cb);
        lower(chi_bn[k], cb);
      }
    }
  }
  if (!std::isfinite(chi_min)) return r;
  r.ok = true;
  r.chi2_min = chi_min;
  r.scale = std::max(1.0, chi_min / r.dof);
  auto to_delta = [&](double c) { return std::isfinite(c) ? (c - chi_min) / r.scale : kNaN; };
  r.delta_sc_nu.resize(chi_sc_nu.size());
  std::transform(chi_sc_nu.begin(), chi_sc_nu.end(), r.delta_sc_nu.begin(), to_delta);
  r.delta_sc_bn.resize(chi_sc_bn.size());
  std::transform(chi_sc_bn.begin(), chi_sc_bn.end(), r.delta_sc_bn.begin(), to_delta);
  r.sigma_c.x = r.grid_sigma_c;
  r.sigma_c.delta.assign(ns, kNaN);
  r.nu.x = r.grid_nu;
  r.nu.delta.assign(nn, kNaN);
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < nn; ++b) {
      lower(r.sigma_c.delta[a], r.delta_sc_nu[a * nn + b]);
      lower(r.nu.delta[b], r.delta_sc_nu[a * nn + b]);
    }
  }
  r.beta_over_nu.x = r.grid_bn;
  r.beta_over_nu.delta.resize(nb);
  std::transform(chi_bn.begin(), chi_bn.end(), r.beta_over_nu.delta.begin(), to_delta);
  fill_profile(r.sigma_c);
  fill_profile(r.nu);
  fill_profile(r.beta_over_nu);
  return r;
}

}  // namespace ys::analysis
