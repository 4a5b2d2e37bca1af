// The per-point mean that the finite-size-scaling fits use, and its standard error e_i
// (docs/protocol.md "Ensemble analysis": say which estimator each fit used).
#pragma once
#include <string>
#include <vector>

#include "yieldscale/analysis/stats/ensemble_stats.hpp"

namespace ys::analysis {

enum class Estimator { mean_mle, mean, rmean_km };

// "mean_mle" | "mean" | "rmean_km"; throws std::runtime_error otherwise.
Estimator parse_estimator(const std::string& name);
std::string estimator_name(Estimator e);

// mean_mle: exponential_mle_robust (the MLE with the sandwich error); mean: mean_sem over MS and censored values (censored at their
// value); rmean_km: Kaplan-Meier restricted mean and its Greenwood-type standard error.
MeanSem estimate(Estimator e, const std::vector<double>& values, const std::vector<bool>& censored);

}  // namespace ys::analysis
