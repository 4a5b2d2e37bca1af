#include "yieldscale/analysis/stats/nu_j.hpp"

#include <algorithm>
#include <cmath>

#include "yieldscale/analysis/numerics/lm_fit.hpp"

namespace ys::analysis {

NuJResult fit_nu_j(const std::vector<double>& L, const std::vector<double>& phi,
                   const std::vector<double>& phi_sem, std::optional<double> phi_J) {
  NuJResult r;
  r.phi_J_fitted = !phi_J.has_value();
  const std::size_t n = L.size();
  const std::size_t np = phi_J ? 2 : 3;
  if (n < np + 1) return r;
  for (double e : phi_sem) {
    if (!(e > 0.0) || !std::isfinite(e)) return r;
  }
  const double phi_max = *std::max_element(phi.begin(), phi.end());
  if (phi_J && !(*phi_J > phi_max)) return r;

  // Start: log(phi_J - phi) linear in log L, endpoints; a fitted phi_J starts just above the
  // largest phi_ms.
  const double pj0 =
      phi_J ? *phi_J : phi_max + 0.5 * (phi_max - *std::min_element(phi.begin(), phi.end()));
  const auto lo = std::min_element(L.begin(), L.end()) - L.begin();
  const auto hi = std::max_element(L.begin(), L.end()) - L.begin();
  const double k0 =
      -(std::log(pj0 - phi[hi]) - std::log(pj0 - phi[lo])) / (std::log(L[hi]) - std::log(L[lo]));
  const double logA0 = std::log(pj0 - phi[lo]) + k0 * std::log(L[lo]);
  std::vector<double> p0{logA0, std::isfinite(k0) && k0 > 0 ? k0 : 1.0};
  if (!phi_J) p0.push_back(pj0);
  const ResidualFn res = [&](const std::vector<double>& p, std::vector<double>& out) {
    const double pj = phi_J ? *phi_J : p[2];
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = (phi[i] - (pj - std::exp(p[0]) * std::pow(L[i], -p[1]))) / phi_sem[i];
    }
  };
  const LmResult lm = lm_fit(n, p0, res);
  if (!lm.converged || !(lm.p[1] > 0.0)) return r;
  r.A = std::exp(lm.p[0]);
  r.nu_J = 1.0 / lm.p[1];
  r.nu_J_err = lm.err[1] * r.nu_J * r.nu_J;
  r.phi_J = phi_J ? *phi_J : lm.p[2];
  r.ok = true;
  return r;
}

}  // namespace ys::analysis
