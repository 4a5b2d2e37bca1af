#include "yieldscale/analysis/fit/reference_check.hpp"

#include <cmath>

#include "yieldscale/analysis/numerics/weighted_lsq.hpp"

namespace ys::analysis {

const std::vector<ReferenceValues>& reference_values() {
  static const std::vector<ReferenceValues> t = {
      {"shear2", {{{0.11, 0.01}, {1.84, 0.3}, {0.57, 0.06}}}},
      {"shear3", {{{0.109, 0.005}, {1.7, 0.5}, {0.57, 0.07}}}},
      {"riverbed2", {{{0.41, 0.015}, {1.75, 0.1}, {1.7, 0.2}}}}};
  return t;
}

std::optional<std::array<double, 3>> reference_critical_values(const std::string& geometry,
                                                               int dim) {
  const std::string key = geometry + std::to_string(dim);
  for (const ReferenceValues& r : reference_values()) {
    if (r.key == key) return std::array<double, 3>{r.values[0][0], r.values[1][0], r.values[2][0]};
  }
  return std::nullopt;
}

namespace {

// The cubic alone fitted with (Sigma_c, nu, beta/nu) = ref on the given points.
std::optional<ReferenceCheck> fixed_fit(const std::vector<const ScalingPoint*>& sel,
                                        const std::array<double, 3>& ref) {
  const auto [sc, nu, b] = ref;
  const std::size_t n = sel.size();
  if (n < 5) return std::nullopt;
  std::vector<double> X(n * 4), y(n), w(n), c;
  for (std::size_t i = 0; i < n; ++i) {
    const double L = static_cast<double>(sel[i]->L);
    const double x = scaled_x(sc, nu, sel[i]->L, sel[i]->sigma);
    for (std::size_t k = 0; k < 4; ++k) X[i * 4 + k] = std::pow(x, static_cast<double>(k));
    // y = log(<g>^-1) = -(beta/nu) log L + g(x)  ->  y + (beta/nu) log L = g(x)
    y[i] = sel[i]->y + b * std::log(L);
    w[i] = 1.0 / (sel[i]->e * sel[i]->e);
  }
  // Correlated points (scaling_fit.hpp): rows scaled by 1/e_i and whitened, at unit weights.
  std::vector<ScalingPoint> copy;
  for (const ScalingPoint* q : sel) copy.push_back(*q);
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = sel[i]->e;
  Whitening(copy).whiten_lsq(X, 4, y, w, e);
  ReferenceCheck r;
  const bool ok = weighted_lsq(X, 4, y, w, c, r.chi2);
  r.p.sigma_c = sc;
  r.p.nu = nu;
  r.p.beta_over_nu = b;
  for (std::size_t k = 0; k < 4; ++k) r.p.poly[k] = c[k];
  r.n_points = static_cast<int>(n);
  r.dof = static_cast<int>(n) - 4;
  if (!ok) return std::nullopt;
  return r;
}

}  // namespace

std::optional<ReferenceCheck> reference_check(const std::vector<ScalingPoint>& pts,
                                              const std::array<double, 3>& ref, double x_max) {
  const double sc = ref[0];
  std::vector<const ScalingPoint*> sel;
  for (const auto& q : pts)
    if (std::abs(q.sigma - sc) / sc <= x_max * (1.0 + 1e-12)) sel.push_back(&q);
  auto r = fixed_fit(sel, ref);
  if (r) r->x_max = x_max;
  return r;
}

std::optional<ReferenceCheck> fixed_values_fit(const std::vector<ScalingPoint>& pts,
                                               const std::array<double, 3>& ref) {
  std::vector<const ScalingPoint*> sel;
  for (const auto& q : pts) sel.push_back(&q);
  return fixed_fit(sel, ref);
}

}  // namespace ys::analysis
