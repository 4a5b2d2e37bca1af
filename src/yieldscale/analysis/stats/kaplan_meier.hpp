// Kaplan-Meier estimate of the survival S(t) = P(gamma_ms > t) with right-censored trials
// (docs/protocol.md "Ensemble analysis": estimators that assume no distributional form).
#pragma once
#include <vector>

namespace ys::analysis {

struct KaplanMeier {
  // Step function: S[k] holds on [t[k], t[k+1]). Starts at (0, 1), then one entry per distinct
  // uncensored value; if the largest observation is censored beyond the last event, a final
  // entry at that observation closes the curve.
  std::vector<double> t;
  std::vector<double> S;
  double median;     // smallest t with S(t) <= 0.5; NaN when S never drops to 0.5
  double rmean;      // restricted mean: integral of S from 0 to the largest observation
  double rmean_sem;  // its standard error (Greenwood-type formula); NaN when undefined
};

// At a tie, censored values are taken to be at risk at that value (the usual convention).
// A non-finite value throws std::invalid_argument (NaN has no place in the order).
KaplanMeier kaplan_meier(const std::vector<double>& values, const std::vector<bool>& censored);

}  // namespace ys::analysis
