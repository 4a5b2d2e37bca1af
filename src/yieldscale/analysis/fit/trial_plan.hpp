// Where the next trials inform most (issue #34, `yieldscale campaign plan`): a greedy
// design of experiments on the finite-size-scaling model of scaling_fit.hpp.
//
// The current fit's parameters theta (Sigma_c, nu, beta/nu, a0..a3) give each point's sensitivity
// J_i = d model(L_i, Sigma_i) / d theta. A point's y = ln(1/<g>) has the error cv_i / sqrt(n),
// cv_i the coefficient of variation of one trial's strain there, and the points of one size share
// their packings (a packing is sheared at every Sigma of its size), so their errors are
// correlated: R = compound symmetric with the size's rho. The Fisher information of the 7
// parameters is then F = sum over sizes of n_L J_L^T (D R D)^-1 J_L with D = diag(cv), and the
// predicted covariance of the fit is F^-1 (the Cramer-Rao bound of the model; it knows nothing of
// the window rule, of fixed points or of a model that does not describe the data).
//
// A unit is what one campaign file adds: one more trial at each of its points (a packing per
// size, sheared at every Sigma of the size) for `cost_per_trial_s` CPU seconds. The plan adds
// trials where they lower phi = Var(Sigma_c)/Sigma_c^2 + Var(nu)/nu^2 most per CPU second, in
// steps of `step` trials (a unit not run yet: `first_step` at once, fewer give no usable point),
// until the budget is spent. The uniform design with the same budget raises the units with the
// fewest trials first, so that every point ends with the same number of trials (the campaign
// grid as it is run without a plan), and is reported beside the plan.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"

namespace ys::analysis {

struct PlanPoint {
  int L = 0;
  double sigma = kNaN;
  double cv = 1.0;  // sd / mean of one trial's strain at this point (exponential: 1)
};

struct PlanUnit {
  std::string name;               // the campaign file (or the size) it stands for
  std::vector<PlanPoint> points;  // only the points that enter the fit's window
  std::map<int, double> rho;      // per size: the correlation of two of its points' means
  int trials = 0;                 // trials per point now (0: not run yet)
  double cost_per_trial_s = 0.0;  // CPU seconds of one more trial at every point of the unit
};

struct PlanOptions {
  double budget_s = 0.0;  // CPU seconds to spend
  int step = 10;          // trials per point added at a time
  int first_step = 20;    // the first trials of a unit not run yet
  // A unit's trials per point may grow at most by this factor in one plan (a unit not run yet:
  // to at most this times first_step); 0: no limit. The linearised model is trusted one chunk
  // ahead, not to a design it has never seen: without the limit the plan piles the budget on
  // the cheapest informative size, where the procedure's intervals were measured to under-cover
  // (validation/results/plan_study_uncapped.md).
  double max_growth = 2.0;
};

// The predicted standard deviations of Sigma_c and nu of a design (NaN where F is singular).
struct PlanPrediction {
  std::vector<int> add;  // trials per point added to each unit (parallel to the units)
  double cost_s = 0.0;   // their CPU seconds
  double sd_sigma_c = kNaN, sd_nu = kNaN;
};

struct TrialPlan {
  PlanPrediction now;      // the design as it is (add all zero)
  PlanPrediction planned;  // greedy in phi per CPU second
  PlanPrediction uniform;  // the same budget, every point to the same trials
};

// The sensitivity of the model at (L, sigma) to (Sigma_c, nu, beta/nu, a0..a3).
std::array<double, kScalingParams> scaling_gradient(const ScalingParams& p, int L, double sigma);

// The predicted sd of Sigma_c and nu of the design `units` with `add[u]` more trials per point.
PlanPrediction predict_design(const ScalingParams& p, const std::vector<PlanUnit>& units,
                              const std::vector<int>& add);

TrialPlan plan_trials(const ScalingParams& p, const std::vector<PlanUnit>& units,
                      const PlanOptions& opt);

}  // namespace ys::analysis
