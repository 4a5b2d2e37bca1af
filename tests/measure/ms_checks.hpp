// Assertion helpers for the microstructure of a real MS packing, reusable by integration tests
// (e.g. the lead's sheared-final-packing test): the momentum-flux identities of
// docs/microstructure.md with bounds derived from the MS residuals.
//
// For a packing whose grains have net force <= grain_residual and whose plate has
// |net force| / n_plate <= plate_residual, under the load (tau, -p) per area A = L^(d-1):
//   sigma_all_yb = F_plate,b / A + (1/V) sum_grains y_k F_k,b       (exact identity; x, z shifts
//                                                                    of images do not enter y)
//   => |sigma_all_yy - p|, |sigma_all_xy + tau|, |sigma_all_yz| <= plate_residual + N grain_residual / A.
// The paper's grain-only sigma differs by the boundary contacts:
//   sigma_yb = sigma_all_yb - (1/V) sum_{wall, plate contacts} r_y f_b,
//   so sigma_yy <= sigma_all_yy and |sigma_xy - sigma_all_xy| <= (1/V) sum_boundary |r_y f_x|.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "yieldscale/measure/microstructure.hpp"

namespace ys::testing_ms {

struct MsBounds {
  double flux = 0.0;         // bound on sigma_all y-row deviations and plate traction deviations
  double boundary_yy = 0.0;  // (1/V) sum_boundary r_y f_y  (>= 0)
  double boundary_xy = 0.0;  // (1/V) sum_boundary |r_y f_x|
  double boundary_yz = 0.0;  // (1/V) sum_boundary |r_y f_z| (3D)
};

template <int D>
MsBounds ms_bounds(const System<D>& sys, const measure::Microstructure<D>& m, double K,
                   double grain_residual, double plate_residual) {
  MsBounds b;
  const double area = m.V / m.H;
  const double rounding = 1e-12;  // summation-order rounding, units p
  b.flux =
      (plate_residual + static_cast<double>(sys.n_grains) * grain_residual / area) * (1.0 + 1e-9) +
      rounding;
  const auto c = measure::find_contacts(sys, K);
  for (const auto* set : {&c.wall, &c.plate})
    for (const auto& q : *set) {
      b.boundary_yy += q.r[1] * q.f[1] / m.V;
      b.boundary_xy += std::abs(q.r[1] * q.f[0]) / m.V;
      if constexpr (D == 3) b.boundary_yz += std::abs(q.r[1] * q.f[2]) / m.V;
    }
  return b;
}

// Checks an MS packing under the load tau = Sigma p (p = 1 in simulation units).
template <int D>
::testing::AssertionResult check_ms_packing(const System<D>& sys,
                                            const measure::Microstructure<D>& m, double K,
                                            double tau, double p, double grain_residual,
                                            double plate_residual) {
  const MsBounds b = ms_bounds(sys, m, K, grain_residual, plate_residual);
  const double area = m.V / m.H;
  std::string err;
  auto near = [&](const char* what, double got, double want, double tol) {
    if (!(std::abs(got - want) <= tol))
      err += fmt::format("  {} = {:.17g}, expected {:.17g} +- {:.3g}\n", what, got, want, tol);
  };
  near("plate traction y", m.plate_force[1] / area, p, b.flux);
  near("plate traction x", m.plate_force[0] / area, -tau, b.flux);
  near("sigma_all_yy", m.sigma_all[1][1], p, b.flux);
  near("sigma_all_xy", m.sigma_all[0][1], -tau, b.flux);
  near("sigma_all_yx", m.sigma_all[1][0], -tau, b.flux);
  if constexpr (D == 3) {
    near("plate traction z", m.plate_force[2] / area, 0.0, b.flux);
    near("sigma_all_yz", m.sigma_all[1][2], 0.0, b.flux);
    near("sigma_yz (grain-only)", m.sigma[1][2], 0.0, b.flux + b.boundary_yz);
  }
  // Grain-only tensor: decomposition bounds.
  near("sigma_yy (grain-only) vs sigma_all_yy - boundary", m.sigma[1][1],
       m.sigma_all[1][1] - b.boundary_yy, 1e-12);
  if (!(m.sigma[1][1] > 0.0 && m.sigma[1][1] <= m.sigma_all[1][1] + 1e-12))
    err += fmt::format("  sigma_yy = {} not in (0, sigma_all_yy = {}]\n", m.sigma[1][1],
                       m.sigma_all[1][1]);
  near("sigma_xy (grain-only)", m.sigma[0][1], -tau, b.flux + b.boundary_xy);
  if (!err.empty()) return ::testing::AssertionFailure() << "MS packing checks failed:\n" << err;
  return ::testing::AssertionSuccess();
}

}  // namespace ys::testing_ms
