// Jamming length exponent from the size dependence of the MS packing fraction (paper Sec. IV,
// Fig. 5 inset): phi_J - phi_ms(L) = A L^(-1/nu_J), weighted by the sem of phi_ms.
#pragma once
#include <optional>
#include <vector>

#include "yieldscale/analysis/stats/ensemble_stats.hpp"

namespace ys::analysis {

struct NuJResult {
  double phi_J = kNaN;
  bool phi_J_fitted = false;
  double nu_J = kNaN;
  double nu_J_err = kNaN;
  double A = kNaN;
  bool ok = false;
};

// phi_J fixed: LM on (A, 1/nu_J), needs >= 3 sizes and every phi_ms below phi_J.
// phi_J fitted (nullopt): LM on (phi_J, A, 1/nu_J), needs >= 4 sizes. Either way dof >= 1.
// nu_J_err = err(1/nu_J) * nu_J^2; errors scaled as in lm_fit.hpp.
NuJResult fit_nu_j(const std::vector<double>& L, const std::vector<double>& phi,
                   const std::vector<double>& phi_sem, std::optional<double> phi_J);

}  // namespace ys::analysis
