// The trial planner (analysis/trial_plan.hpp): its gradient, its predicted errors against the
// spread of real fits, and where it puts the trials.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/trial_plan.hpp"

namespace ys::analysis {
namespace {

using testing::Truth;

// A unit per size of the truth's design, independent points (rho 0), exponential trials (cv 1).
std::vector<PlanUnit> units_of(const Truth& t, int trials, double cost_exponent) {
  std::vector<PlanUnit> units;
  for (int L : t.sizes) {
    PlanUnit u;
    u.name = "L" + std::to_string(L);
    for (double X : t.X) u.points.push_back({L, t.sigma_c * (1.0 + X), 1.0});
    u.rho[L] = 0.0;
    u.trials = trials;
    u.cost_per_trial_s = std::pow(static_cast<double>(L), cost_exponent) * 1e-3;
    units.push_back(u);
  }
  return units;
}

TEST(TrialPlan, GradientIsTheModelsDerivative) {
  const Truth t{0.093, 1.35, 0.6};
  const ScalingParams p = testing::truth_params(t);
  for (int L : {8, 24}) {
    for (double s : {0.08, 0.093, 0.11}) {
      const auto g = scaling_gradient(p, L, s);
      for (int k = 0; k < kScalingParams; ++k) {
        ScalingParams lo = p, hi = p;
        double* plo[] = {&lo.sigma_c, &lo.nu,      &lo.beta_over_nu, &lo.poly[0],
                         &lo.poly[1], &lo.poly[2], &lo.poly[3]};
        double* phi[] = {&hi.sigma_c, &hi.nu,      &hi.beta_over_nu, &hi.poly[0],
                         &hi.poly[1], &hi.poly[2], &hi.poly[3]};
        const double h = 1e-6 * std::max(1.0, std::abs(*plo[k]));
        *plo[k] -= h;
        *phi[k] += h;
        const double fd = (scaling_model(hi, L, s) - scaling_model(lo, L, s)) / (2 * h);
        EXPECT_NEAR(g[k], fd, 1e-5 * std::max(1.0, std::abs(fd)))
            << "L " << L << " s " << s << " k " << k;
      }
    }
  }
}

// The prediction is the fits' spread: 60 synthetic campaigns of the truth's design, fitted with
// the real fit; the sd of their Sigma_c and nu against the predicted sd (within 30 %, the
// Monte Carlo error of an sd from 60 draws being ~9 %).
TEST(TrialPlan, PredictedErrorsAreTheFitsSpread) {
  Truth t{0.093, 1.35, 0.6};
  t.trials = 200;
  const ScalingParams p = testing::truth_params(t);
  const PlanPrediction pred =
      predict_design(p, units_of(t, t.trials, 3.0), std::vector<int>(t.sizes.size(), 0));
  std::vector<double> sc, nu;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const auto pts = testing::synth_points(t, 5000 + seed);
    const ScalingFit f = fit_scaling(pts, p);
    if (!f.converged) continue;
    sc.push_back(f.p.sigma_c);
    nu.push_back(f.p.nu);
  }
  ASSERT_GE(sc.size(), 55u);
  const auto sd = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  EXPECT_NEAR(sd(sc) / pred.sd_sigma_c, 1.0, 0.3) << sd(sc) << " vs " << pred.sd_sigma_c;
  EXPECT_NEAR(sd(nu) / pred.sd_nu, 1.0, 0.3) << sd(nu) << " vs " << pred.sd_nu;
}

// Four times the trials everywhere halve the predicted sd; a correlation between the points of a
// size gives the covariance of the fit that a dense D R D, inverted directly, gives (the closed
// form of the compound-symmetric inverse); it changes the prediction both ways (a common shift
// of a size costs information, contrasts within a size gain it).
TEST(TrialPlan, CorrelationAndTrialsScaleThePrediction) {
  const Truth t{0.093, 1.35, 0.6};
  const ScalingParams p = testing::truth_params(t);
  auto units = units_of(t, 100, 3.0);
  const std::vector<int> none(units.size(), 0), more(units.size(), 300);
  const PlanPrediction a = predict_design(p, units, none), b = predict_design(p, units, more);
  EXPECT_NEAR(b.sd_sigma_c / a.sd_sigma_c, 0.5, 1e-9);
  EXPECT_NEAR(b.sd_nu / a.sd_nu, 0.5, 1e-9);
  const double rho = 0.7;
  for (auto& u : units) {
    u.rho.begin()->second = rho;
    for (std::size_t i = 0; i < u.points.size(); ++i)
      u.points[i].cv = 0.8 + 0.05 * static_cast<double>(i);
  }
  const PlanPrediction c = predict_design(p, units, none);
  // Direct: F = sum_L n J^T (D R D)^-1 J with GSL's inverse of the dense matrix.
  constexpr int P = kScalingParams;
  gsl_matrix* F = gsl_matrix_calloc(P, P);
  for (const auto& u : units) {
    const int m = static_cast<int>(u.points.size());
    gsl_matrix* C = gsl_matrix_alloc(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        gsl_matrix_set(C, i, j, u.points[i].cv * u.points[j].cv * (i == j ? 1.0 : rho));
    gsl_linalg_cholesky_decomp1(C);
    gsl_linalg_cholesky_invert(C);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const auto gi = scaling_gradient(p, u.points[i].L, u.points[i].sigma);
        const auto gj = scaling_gradient(p, u.points[j].L, u.points[j].sigma);
        for (int r = 0; r < P; ++r)
          for (int q = 0; q < P; ++q)
            *gsl_matrix_ptr(F, r, q) += u.trials * gi[r] * gsl_matrix_get(C, i, j) * gj[q];
      }
    gsl_matrix_free(C);
  }
  gsl_linalg_cholesky_decomp1(F);
  gsl_linalg_cholesky_invert(F);
  EXPECT_NEAR(c.sd_sigma_c, std::sqrt(gsl_matrix_get(F, 0, 0)), 1e-9 * c.sd_sigma_c);
  EXPECT_NEAR(c.sd_nu, std::sqrt(gsl_matrix_get(F, 1, 1)), 1e-9 * c.sd_nu);
  gsl_matrix_free(F);
  EXPECT_GT(std::abs(c.sd_sigma_c / a.sd_sigma_c - 1.0), 0.05);
}

// The plan stays within the budget, never predicts worse than the uniform design of the same
// budget here, and a size that costs the same as another but informs less gets fewer trials.
TEST(TrialPlan, SpendsTheBudgetWhereItInforms) {
  const Truth t{0.093, 1.35, 0.6};
  const ScalingParams p = testing::truth_params(t);
  auto units = units_of(t, 50, 3.0);
  PlanOptions opt;
  opt.budget_s = 200.0;
  opt.max_growth = 0.0;  // no limit: the budget is spent
  const TrialPlan plan = plan_trials(p, units, opt);
  EXPECT_LE(plan.planned.cost_s, opt.budget_s);
  EXPECT_LE(plan.uniform.cost_s, opt.budget_s);
  EXPECT_GT(plan.planned.cost_s, 0.8 * opt.budget_s);
  const auto phi = [&](const PlanPrediction& d) {
    return std::pow(d.sd_sigma_c / p.sigma_c, 2) + std::pow(d.sd_nu / p.nu, 2);
  };
  EXPECT_LT(phi(plan.planned), phi(plan.now));
  EXPECT_LE(phi(plan.planned), phi(plan.uniform));
  // The uniform design leaves every point with the same trials (to within one step).
  int lo = 1 << 30, hi = 0;
  for (std::size_t u = 0; u < units.size(); ++u) {
    lo = std::min(lo, units[u].trials + plan.uniform.add[u]);
    hi = std::max(hi, units[u].trials + plan.uniform.add[u]);
  }
  EXPECT_LE(hi - lo, opt.step);
  // A unit whose points sit far from Sigma_c (|X| = 0.25 only) informs less than one at the
  // same cost with points near it.
  std::vector<PlanUnit> two(2);
  for (int k = 0; k < 2; ++k) {
    two[k].name = k ? "near" : "far";
    two[k].trials = 50;
    two[k].cost_per_trial_s = 1.0;
    two[k].rho[16] = 0.0;
  }
  for (double X : {-0.25, 0.25}) two[0].points.push_back({16, t.sigma_c * (1 + X), 1.0});
  for (double X : {-0.04, 0.04}) two[1].points.push_back({16, t.sigma_c * (1 + X), 1.0});
  auto base = units_of(t, 100, 3.0);
  base.insert(base.end(), two.begin(), two.end());
  PlanOptions o2;
  o2.budget_s = 100.0;
  const TrialPlan p2 = plan_trials(p, base, o2);
  EXPECT_GE(p2.planned.add[base.size() - 1], p2.planned.add[base.size() - 2]);
}

// With the growth limit no unit more than doubles (a new one: at most twice its first step), and
// the budget left over is not spent elsewhere beyond the limits.
TEST(TrialPlan, GrowthLimitHolds) {
  const Truth t{0.093, 1.35, 0.6};
  const ScalingParams p = testing::truth_params(t);
  auto units = units_of(t, 50, 1.0);  // cheap: the budget could buy far more than the limit
  units.back().trials = 0;
  PlanOptions opt;
  opt.budget_s = 1e6;
  opt.max_growth = 2.0;
  const TrialPlan plan = plan_trials(p, units, opt);
  for (std::size_t u = 0; u < units.size(); ++u) {
    const int cap = units[u].trials > 0 ? 2 * units[u].trials : 2 * opt.first_step;
    EXPECT_LE(units[u].trials + plan.planned.add[u], cap) << units[u].name;
    EXPECT_GT(plan.planned.add[u], 0) << units[u].name;
  }
  EXPECT_LT(plan.planned.cost_s, opt.budget_s);
}

// A design that cannot determine the 7 parameters (one size) predicts NaN, and the plan then
// adds a size first.
TEST(TrialPlan, ASingularDesignAsksForAnotherSize) {
  Truth t{0.093, 1.35, 0.6};
  const ScalingParams p = testing::truth_params(t);
  auto units = units_of(t, 0, 3.0);
  units[0].trials = 100;  // only L = 8 measured
  const PlanPrediction now = predict_design(p, units, std::vector<int>(units.size(), 0));
  EXPECT_TRUE(std::isnan(now.sd_sigma_c));
  PlanOptions opt;
  opt.budget_s = 50.0;
  const TrialPlan plan = plan_trials(p, units, opt);
  EXPECT_TRUE(std::isfinite(plan.planned.sd_sigma_c));
  int added_sizes = 0;
  for (std::size_t u = 1; u < units.size(); ++u) added_sizes += plan.planned.add[u] > 0;
  EXPECT_GE(added_sizes, 1);
}

}  // namespace
}  // namespace ys::analysis
