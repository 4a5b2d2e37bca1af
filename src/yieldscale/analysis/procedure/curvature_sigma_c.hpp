// A model-light Sigma_c (issue #32; docs/analysis-plan.md step 6): no scaling function, no
// exponents. At the critical point <gamma_ms> ~ L^(beta/nu) is a straight line in log L; below
// it the growth with L slows (concave), above it speeds up (convex). For three consecutive sizes
// L1 < L2 < L3 sampled at the same Sigma, the curvature
//   kappa(Sigma) = s23 - s12,  s_ij = (ln<g>(L_j) - ln<g>(L_i)) / (ln L_j - ln L_i),
// changes sign from negative to positive at Sigma*: the first such change with increasing
// Sigma, linearly interpolated between the two stresses. The estimate is Sigma* of the largest
// triple (the sizes nearest the limit); the others are reported beside it. Its uncertainty is a
// bootstrap of the trials paired by packing (bootstrap.hpp resample_paired), with the resamples
// that give no sign change counted outside every interval (selection_free_interval).
#pragma once
#include <cstdint>
#include <vector>

#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"

namespace ys::analysis {

struct CurvatureTriple {
  int L1 = 0, L2 = 0, L3 = 0;
  std::vector<double> sigma, kappa;  // the Sigma all three sizes share, increasing
  double sigma_c = kNaN;             // NaN: no change from negative to positive
};

// Every triple of consecutive sizes with at least 3 shared Sigma, smallest first.
std::vector<CurvatureTriple> curvature_triples(const std::vector<PointTrials>& points,
                                               Estimator est);

struct CurvatureEstimate {
  std::vector<CurvatureTriple> triples;
  double sigma_c = kNaN;  // the largest triple's
  int L1 = 0, L2 = 0, L3 = 0;
  SelectionFree i68, i95;
};

CurvatureEstimate curvature_sigma_c(const std::vector<PointTrials>& points, Estimator est,
                                    int n_resamples, std::uint64_t seed);

}  // namespace ys::analysis
