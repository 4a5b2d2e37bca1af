#include "yieldscale/analysis/fit/nu_profile.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace ys::analysis {

namespace {

struct Node {
  double chi2 = kNaN, sigma_c = kNaN, beta_over_nu = kNaN;
  int edge = 0;  // -1 / +1: the minimum is at the first / last Sigma_c node
};

Node profile_at(const std::vector<ScalingPoint>& pts, const Whitening& wh, double nu, double lo,
                double hi, int n) {
  Node best;
  for (int i = 0; i < n; ++i) {
    const double sc = n > 1 ? lo + (hi - lo) * i / (n - 1) : 0.5 * (lo + hi);
    ScalingParams p;
    double chi2 = kNaN;
    if (!fit_fixed_sigma_c_nu(pts, wh, sc, nu, p, chi2) || !std::isfinite(chi2)) continue;
    if (!(chi2 >= best.chi2)) {  // also when best.chi2 is NaN
      best = {chi2, sc, p.beta_over_nu, n > 1 && i == 0 ? -1 : (n > 1 && i == n - 1 ? 1 : 0)};
    }
  }
  return best;
}

// log-linear interpolation of where d crosses 1 between grid nodes a and b.
double crossing(double nu_a, double d_a, double nu_b, double d_b) {
  const double t = (1.0 - d_a) / (d_b - d_a);
  return std::exp(std::log(nu_a) + t * (std::log(nu_b) - std::log(nu_a)));
}

}  // namespace

std::vector<double> nu_grid(const NuProfileOptions& opt) {
  std::vector<double> grid;
  for (int j = 0; j < opt.n_nu; ++j) {
    grid.push_back(opt.nu_min * std::pow(opt.nu_max / opt.nu_min, j / (opt.n_nu - 1.0)));
  }
  return grid;
}

NuProfile nu_profile(const std::vector<ScalingPoint>& pts, const NuProfileOptions& opt) {
  NuProfile r;
  r.n_points = static_cast<int>(pts.size());
  r.dof = r.n_points - kScalingParams;
  std::set<int> sizes;
  for (const auto& q : pts) sizes.insert(q.L);
  if (r.dof < 1 || sizes.size() < 2 || opt.n_nu < 2) return r;
  r.sigma_c_lo = r.sigma_c_hi = pts[0].sigma;
  for (const auto& q : pts) {
    r.sigma_c_lo = std::min(r.sigma_c_lo, q.sigma);
    r.sigma_c_hi = std::max(r.sigma_c_hi, q.sigma);
  }
  std::size_t best = 0;
  int best_edge = 0;
  const Whitening wh(pts);
  for (const double nu : nu_grid(opt)) {
    const Node n = profile_at(pts, wh, nu, r.sigma_c_lo, r.sigma_c_hi, opt.n_sigma_c);
    r.nu.push_back(nu);
    r.chi2.push_back(n.chi2);
    r.sigma_c.push_back(n.sigma_c);
    r.beta_over_nu.push_back(n.beta_over_nu);
    if (std::isfinite(n.chi2) && !(n.chi2 >= r.chi2_min)) {
      r.chi2_min = n.chi2;
      best = r.nu.size() - 1;
      best_edge = n.edge;
    }
  }
  if (!std::isfinite(r.chi2_min)) return r;
  r.ok = true;
  r.nu_best = r.nu[best];
  r.sigma_c_best = r.sigma_c[best];
  r.sigma_c_edge = best_edge;
  r.scale = std::max(1.0, r.chi2_min / r.dof);
  auto d = [&](std::size_t k) { return (r.chi2[k] - r.chi2_min) / r.scale; };
  for (std::size_t k = best; k > 0; --k) {
    if (std::isfinite(r.chi2[k - 1]) && d(k - 1) > 1.0) {
      r.nu_lo = crossing(r.nu[k], d(k), r.nu[k - 1], d(k - 1));
      break;
    }
  }
  for (std::size_t k = best; k + 1 < r.nu.size(); ++k) {
    if (std::isfinite(r.chi2[k + 1]) && d(k + 1) > 1.0) {
      r.nu_hi = crossing(r.nu[k], d(k), r.nu[k + 1], d(k + 1));
      break;
    }
  }
  return r;
}

NuProfileAt nu_profile_at(const std::vector<ScalingPoint>& pts, const NuProfile& prof, double nu,
                          const NuProfileOptions& opt) {
  if (!prof.ok) return {};
  const Node n =
      profile_at(pts, Whitening(pts), nu, prof.sigma_c_lo, prof.sigma_c_hi, opt.n_sigma_c);
  return {std::max(0.0, (n.chi2 - prof.chi2_min) / prof.scale), n.sigma_c, n.edge};
}

}  // namespace ys::analysis
