// The Gaussian-process scaling analysis (analysis/gp_scaling.hpp) on synthetic data of known
// truth: a cubic scaling function, a tanh that no cubic follows, and points of one size
// correlated through shared packings.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <vector>

#include "yieldscale/analysis/fit/gp_scaling.hpp"
#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"

using namespace ys::analysis;

namespace {

// <g>^-1 = L^(-b) exp(F(x / span)), x = (Sigma - Sigma_c) L^(1/nu), span the largest size's
// half range of x, trials exponential. shared > 0: g = mean (shared X_i + (1 - shared) Y_i)
// with X_i drawn once per packing (L, i) and used at every Sigma of that size (mean kept), and
// the points carry their influences (the correlation the analysis then uses).
struct GpTruth {
  double sigma_c, nu, b;
  std::function<double(double)> F;
  std::vector<int> sizes{8, 12, 16, 24, 32};
  std::vector<double> X{-0.25, -0.19, -0.14, -0.08, -0.03, 0.03, 0.08, 0.14, 0.19, 0.25};
  int trials = 200;
  double shared = 0.0;
  bool influence = false;
  double span() const { return 0.25 * sigma_c * std::pow(32.0, 1.0 / nu); }
};

double cubic_f(double u) { return 0.3 - 3.0 * u + 0.5 * u * u + 0.3 * u * u * u; }
double tanh_f(double u) { return 0.3 - 2.5 * std::tanh(3.0 * u); }
// A kink: flat on one side, linear on the other (softplus).
double softplus_f(double u) { return -1.0 + std::log1p(std::exp(6.0 * u)); }

std::vector<double> stresses(int n, double half) {
  std::vector<double> X;
  for (int i = 0; i < n; ++i) X.push_back(-half + 2.0 * half * i / (n - 1.0));
  return X;
}

std::vector<int> iota_ids(int n) {
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
  return v;
}

std::vector<ScalingPoint> gp_points(const GpTruth& t, std::uint64_t seed) {
  ResampleRng rng(seed);
  std::vector<ScalingPoint> pts;
  for (int L : t.sizes) {
    std::vector<double> packing(static_cast<std::size_t>(t.trials));
    for (double& v : packing) v = rng.exponential(1.0);
    for (double X : t.X) {
      const double sigma = t.sigma_c * (1.0 + X);
      const double x = scaled_x(t.sigma_c, t.nu, L, sigma);
      const double mean = std::exp(-(t.F(x / t.span()) - t.b * std::log(static_cast<double>(L))));
      std::vector<double> g;
      for (int i = 0; i < t.trials; ++i) {
        const double own = rng.exponential(1.0);
        g.push_back(mean *
                    (t.shared * packing[static_cast<std::size_t>(i)] + (1.0 - t.shared) * own));
      }
      const std::vector<bool> cens(g.size(), false);
      ScalingPoint q;
      EXPECT_TRUE(make_scaling_point(L, sigma, estimate(Estimator::mean_mle, g, cens), q));
      if (t.influence) q.infl = point_influence(Estimator::mean_mle, g, cens, iota_ids(t.trials));
      pts.push_back(q);
    }
  }
  return pts;
}

bool holds(const std::array<double, 2>& i, double v) { return i[0] <= v && v <= i[1]; }
bool closed95(const Profile1D& p) { return !p.open_lo95 && !p.open_hi95; }

void print(const char* name, const GpScalingResult& r, double ms) {
  std::cout << name << ": n=" << r.n_points << " sigma_c=" << r.ml.sigma_c << " ["
            << r.sigma_c.i95[0] << ", " << r.sigma_c.i95[1] << "] nu=" << r.ml.nu << " ["
            << r.nu.i95[0] << ", " << r.nu.i95[1] << "] b/nu=" << r.ml.beta_over_nu << " ["
            << r.beta_over_nu.i95[0] << ", " << r.beta_over_nu.i95[1] << "] t0=" << r.ml.t0
            << " t1=" << r.ml.t1 << " lnL=" << r.log_likelihood << " evals=" << r.n_evaluations
            << " " << ms << " ms\n";
}

GpScalingResult timed_fit(const char* name, const std::vector<ScalingPoint>& pts,
                          const GpScalingOptions& opt = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  GpScalingResult r = gp_scaling_fit(pts, opt);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  print(name, r, ms);
  return r;
}

void expect_truth(const GpScalingResult& r, const GpTruth& t, double tol_sc, double tol_nu,
                  double tol_b) {
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.ml.sigma_c, t.sigma_c, tol_sc);
  EXPECT_NEAR(r.ml.nu, t.nu, tol_nu);
  EXPECT_NEAR(r.ml.beta_over_nu, t.b, tol_b);
  EXPECT_TRUE(holds(r.sigma_c.i95, t.sigma_c));
  EXPECT_TRUE(holds(r.nu.i95, t.nu));
  EXPECT_TRUE(holds(r.beta_over_nu.i95, t.b));
  EXPECT_TRUE(closed95(r.sigma_c));
  EXPECT_TRUE(closed95(r.nu));
  EXPECT_TRUE(closed95(r.beta_over_nu));
}

}  // namespace

// ln L against the formula written out for two points of one size with correlation r.
TEST(GpScaling, LikelihoodOfTwoCorrelatedPoints) {
  ScalingPoint a{16, 0.1, 0.4, 0.05}, b{16, 0.12, 0.9, 0.08};
  const std::vector<double> ga{1.0, 2.0, 3.5, 0.5}, gb{1.2, 2.5, 3.0, 0.2};
  const std::vector<bool> c(4, false);
  a.infl = point_influence(Estimator::mean_mle, ga, c, iota_ids(4));
  b.infl = point_influence(Estimator::mean_mle, gb, c, iota_ids(4));
  const double r = influence_correlation(*a.infl, *b.infl);
  ASSERT_GT(std::abs(r), 0.3);
  const GpScalingParams p{0.11, 1.5, 0.7, 0.6, 0.9, kNaN};
  const double xa = scaled_x(p.sigma_c, p.nu, 16, a.sigma),
               xb = scaled_x(p.sigma_c, p.nu, 16, b.sigma);
  const double k = p.t0 * p.t0 * std::exp(-(xa - xb) * (xa - xb) / (2.0 * p.t1 * p.t1));
  const double c11 = p.t0 * p.t0 + a.e * a.e, c22 = p.t0 * p.t0 + b.e * b.e;
  const double c12 = k + r * a.e * b.e, det = c11 * c22 - c12 * c12;
  const double Ya = a.y + p.beta_over_nu * std::log(16.0),
               Yb = b.y + p.beta_over_nu * std::log(16.0);
  // C^-1 = [c22 -c12; -c12 c11] / det; mu = 1^T C^-1 Y / 1^T C^-1 1.
  const double mu = ((c22 - c12) * Ya + (c11 - c12) * Yb) / (c22 + c11 - 2.0 * c12);
  const double da = Ya - mu, db = Yb - mu;
  const double quad = (c22 * da * da - 2.0 * c12 * da * db + c11 * db * db) / det;
  const double expect = -0.5 * quad - 0.5 * std::log(det) - std::log(2.0 * M_PI);
  double mu_got = kNaN;
  EXPECT_NEAR(gp_log_likelihood({a, b}, p, &mu_got), expect, 1e-12);
  EXPECT_NEAR(mu_got, mu, 1e-12);
}

TEST(GpScaling, RefusesTooLittleData) {
  GpTruth t{0.095, 1.3, 0.6, cubic_f};
  t.sizes = {16};
  const GpScalingResult r = gp_scaling_fit(gp_points(t, 3));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.n_sizes, 1);
  EXPECT_TRUE(std::isnan(r.ml.sigma_c));
}

// (a) A cubic scaling function: the GP finds the truth without knowing the form.
TEST(GpScaling, RecoversTruthOfCubicScalingFunction) {
  const GpTruth t{0.095, 1.3, 0.6, cubic_f};
  const std::vector<ScalingPoint> pts = gp_points(t, 11);
  const GpScalingResult r = timed_fit("cubic", pts);
  expect_truth(r, t, 0.003, 0.25, 0.15);
  EXPECT_FALSE(r.at_bound_sigma_c || r.at_bound_nu || r.at_bound_bn);
  const GpScalingResult again = gp_scaling_fit(pts);
  EXPECT_EQ(again.ml.sigma_c, r.ml.sigma_c);  // deterministic: bitwise the same
  EXPECT_EQ(again.log_likelihood, r.log_likelihood);
}

// A precise data set (3000 trials a point): the adaptive nodes still resolve the intervals.
TEST(GpScaling, ProfileResolvesAPreciseDataSet) {
  GpTruth t{0.095, 1.3, 0.6, cubic_f};
  t.trials = 3000;
  const GpScalingResult r = timed_fit("precise", gp_points(t, 13));
  expect_truth(r, t, 0.001, 0.08, 0.08);
  for (const Profile1D* p : {&r.sigma_c, &r.nu, &r.beta_over_nu}) {
    int inside = 0;
    for (double x : p->x) inside += holds(p->i68, x);
    EXPECT_GE(inside, 3);  // the maximum and at least one node on each side
  }
}

// A searched range that cuts into the interval: that side is the range's edge, flagged open.
TEST(GpScaling, IntervalOpenAtTheSearchedRangesEdge) {
  const GpTruth t{0.095, 1.3, 0.6, cubic_f};
  GpScalingOptions opt;
  opt.sigma_c_lo = 0.092;  // the full range's 95 % interval: 0.0893-0.0995 (seed 11)
  opt.sigma_c_hi = 0.11;
  const GpScalingResult r = gp_scaling_fit(gp_points(t, 11), opt);
  ASSERT_TRUE(r.converged);
  EXPECT_TRUE(r.sigma_c.open_lo95);
  EXPECT_EQ(r.sigma_c.i95[0], 0.092);
  EXPECT_FALSE(r.sigma_c.open_hi95);
  EXPECT_NEAR(r.sigma_c.i95[1], 0.0995, 0.001);
  EXPECT_TRUE(holds(r.sigma_c.i95, t.sigma_c));
}

// (b) F = a + b tanh(c x): the cubic cannot follow the saturation; the GP can.
TEST(GpScaling, RecoversTruthWhereTheCubicFails) {
  const GpTruth t{0.14, 2.2, 0.35, tanh_f};
  const std::vector<ScalingPoint> pts = gp_points(t, 5);
  const GpScalingResult r = timed_fit("tanh", pts);
  expect_truth(r, t, 0.004, 0.5, 0.15);
  // The posterior mean of F at the crossing (x = 0) and halfway out, against the truth.
  for (double u : {0.0, 0.5}) {
    double sd = kNaN;
    const double f = gp_scaling_predict(pts, r.ml, u * t.span(), &sd);
    std::cout << "F(" << u << "): " << f << " +- " << sd << ", truth " << tanh_f(u) << "\n";
    EXPECT_GT(sd, 0.0);
    EXPECT_NEAR(f, tanh_f(u), std::max(0.1, 3.0 * sd));
  }
  const ScalingFit cubic = fit_scaling(pts, grid_start(pts));
  ASSERT_TRUE(cubic.converged);
  const double red = cubic.chi2 / cubic.dof;
  std::cout << "cubic on tanh: sigma_c=" << cubic.p.sigma_c << " +- " << cubic.err.sigma_c
            << " nu=" << cubic.p.nu << " +- " << cubic.err.nu << " b/nu=" << cubic.p.beta_over_nu
            << " +- " << cubic.err.beta_over_nu << " chi2/dof=" << red << "\n";
  EXPECT_GT(red, 3.0);
  EXPECT_GT(std::abs(cubic.p.nu - t.nu), 1.96 * cubic.err.nu);  // measured: 3.66 +- 0.66
}

// (b') Another truth and a softplus kink on 5 sizes x 14 stresses (70 points).
TEST(GpScaling, RecoversTruthOfSoftplusScalingFunction) {
  GpTruth t{0.06, 0.8, 1.2, softplus_f};
  t.X = stresses(14, 0.25);
  const std::vector<ScalingPoint> pts = gp_points(t, 9);
  ASSERT_EQ(pts.size(), 70u);
  const GpScalingResult r = timed_fit("softplus", pts);
  expect_truth(r, t, 0.002, 0.15, 0.2);
  const ScalingFit cubic = fit_scaling(pts, grid_start(pts));
  ASSERT_TRUE(cubic.converged);
  std::cout << "cubic on softplus: sigma_c=" << cubic.p.sigma_c << " +- " << cubic.err.sigma_c
            << " nu=" << cubic.p.nu << " +- " << cubic.err.nu << " b/nu=" << cubic.p.beta_over_nu
            << " +- " << cubic.err.beta_over_nu << " chi2/dof=" << cubic.chi2 / cubic.dof << "\n";
  // Measured: the cubic misses every critical value by > 4 of its own errors (Sigma_c
  // 0.0551 +- 0.0011, nu 1.13 +- 0.08, beta/nu 1.46 +- 0.06) at a chi2/dof of only 2.2.
  EXPECT_GT(std::abs(cubic.p.sigma_c - t.sigma_c), 3.0 * cubic.err.sigma_c);
  EXPECT_GT(std::abs(cubic.p.nu - t.nu), 3.0 * cubic.err.nu);
  EXPECT_GT(std::abs(cubic.p.beta_over_nu - t.b), 3.0 * cubic.err.beta_over_nu);
}

// (c) Points of one size correlated through shared packings: the GP with the correlation finds
// the truth, and its intervals differ from those that ignore it.
TEST(GpScaling, RecoversTruthWithCorrelatedPoints) {
  GpTruth t{0.095, 1.3, 0.6, tanh_f};
  t.shared = 0.7;
  t.influence = true;
  const std::vector<ScalingPoint> pts = gp_points(t, 7);
  const GpScalingResult r = timed_fit("correlated", pts);
  EXPECT_TRUE(r.correlated);
  EXPECT_EQ(r.not_positive_definite, 0);
  expect_truth(r, t, 0.004, 0.35, 0.2);
  std::vector<ScalingPoint> diag = pts;
  for (auto& q : diag) q.infl = nullptr;
  const GpScalingResult d = timed_fit("correlated, fitted as independent", diag);
  EXPECT_FALSE(d.correlated);
  EXPECT_NE(d.log_likelihood, r.log_likelihood);
}

// Points noisier than their errors say (an extra N(0, 0.12^2) on y, e = 0.071): the nugget
// option finds the extra noise and widens the intervals to hold the truth.
TEST(GpScaling, NuggetFindsNoiseTheErrorsMiss) {
  const GpTruth t{0.14, 2.2, 0.35, tanh_f};
  std::vector<ScalingPoint> pts = gp_points(t, 21);
  ResampleRng rng(77);
  for (auto& q : pts) {  // Box-Muller
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    q.y += 0.12 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  const GpScalingResult plain = timed_fit("extra noise, no nugget", pts);
  GpScalingOptions opt;
  opt.nugget = true;
  const GpScalingResult r = timed_fit("extra noise, nugget", pts, opt);
  std::cout << "nugget " << r.ml.nugget << "\n";
  EXPECT_EQ(plain.ml.nugget, 0.0);
  // Measured: without the nugget the 95 % intervals of Sigma_c (0.1360-0.1396) and nu
  // (1.75-2.12) miss the truth; with it they hold it (0.1342-0.1411, 1.66-2.42).
  EXPECT_FALSE(holds(plain.sigma_c.i95, t.sigma_c));
  EXPECT_FALSE(holds(plain.nu.i95, t.nu));
  EXPECT_NEAR(r.ml.nugget, 0.12, 0.05);
  EXPECT_FALSE(r.at_bound_nugget);
  expect_truth(r, t, 0.01, 1.0, 0.3);
  EXPECT_GT(r.sigma_c.i95[1] - r.sigma_c.i95[0], plain.sigma_c.i95[1] - plain.sigma_c.i95[0]);
  EXPECT_GT(r.nu.i95[1] - r.nu.i95[0], plain.nu.i95[1] - plain.nu.i95[0]);
  EXPECT_GT(r.log_likelihood, plain.log_likelihood);
}

TEST(GpScaling, JsonBlock) {
  const GpTruth t{0.095, 1.3, 0.6, cubic_f};
  GpScalingOptions opt;
  opt.profile_nodes = 3;
  const GpScalingResult r = gp_scaling_fit(gp_points(t, 2), opt);
  const nlohmann::json j = gp_scaling_json(r);
  EXPECT_EQ(j.at("n_points").get<int>(), 50);
  EXPECT_NEAR(j.at("sigma_c").get<double>(), r.ml.sigma_c, 0.0);
  const std::size_t nodes = j.at("profile").at("nu").at("grid").size();
  EXPECT_GE(nodes, 3u);  // the maximum, the probe, up to 3 per side
  EXPECT_LE(nodes, 8u);
  EXPECT_EQ(j.at("profile").at("nu").at("delta_m2lnL").size(), nodes);
  const nlohmann::json empty = gp_scaling_json(GpScalingResult{});
  EXPECT_TRUE(empty.at("sigma_c").is_null());
}

// The runtime on 130 points (5 sizes x 26 stresses; YS_GP_TIMING=1).
TEST(GpScaling, RuntimeOn130Points) {
  if (!std::getenv("YS_GP_TIMING")) GTEST_SKIP() << "set YS_GP_TIMING=1";
  GpTruth t{0.095, 1.3, 0.6, tanh_f};
  t.X = stresses(26, 0.25);
  t.shared = 0.5;
  t.influence = true;
  const GpScalingResult r = timed_fit("130 points", gp_points(t, 4));
  expect_truth(r, t, 0.004, 0.35, 0.2);
}

// Coverage of the 95 % profile intervals across seeds (a validation run, not a unit test:
// YS_GP_COVERAGE=N runs N seeds of (a), (b) and (c); beside (b) the cubic fit's +-1.96 err).
TEST(GpScaling, CoverageAcrossSeeds) {
  const char* env = std::getenv("YS_GP_COVERAGE");
  if (!env) GTEST_SKIP() << "set YS_GP_COVERAGE=N to run N seeds";
  const int n = std::atoi(env);
  const GpTruth cases[3] = {{0.095, 1.3, 0.6, cubic_f},
                            {0.14, 2.2, 0.35, tanh_f},
                            {0.095, 1.3, 0.6, tanh_f, {8, 12, 16, 24, 32}, {}, 200, 0.7, true}};
  for (int c = 0; c < 3; ++c) {
    GpTruth t = cases[c];
    if (t.X.empty()) t.X = cases[0].X;
    int in[3] = {0, 0, 0}, in68[3] = {0, 0, 0}, ok = 0, cubic_in[3] = {0, 0, 0};
    double width[3] = {0, 0, 0}, bias[3] = {0, 0, 0}, ms = 0.0;
    for (int s = 0; s < n; ++s) {
      const std::vector<ScalingPoint> pts = gp_points(t, 1000 + static_cast<std::uint64_t>(s));
      const auto t0 = std::chrono::steady_clock::now();
      const GpScalingResult r = gp_scaling_fit(pts);
      ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!r.converged) continue;
      ++ok;
      const Profile1D* p[3] = {&r.sigma_c, &r.nu, &r.beta_over_nu};
      const double truth[3] = {t.sigma_c, t.nu, t.b};
      for (int k = 0; k < 3; ++k) {
        in[k] += holds(p[k]->i95, truth[k]);
        in68[k] += holds(p[k]->i68, truth[k]);
        width[k] += p[k]->i95[1] - p[k]->i95[0];
        bias[k] += p[k]->best - truth[k];
      }
      const ScalingFit f = fit_scaling(pts, grid_start(pts));
      const double est[3] = {f.p.sigma_c, f.p.nu, f.p.beta_over_nu};
      const double err[3] = {f.err.sigma_c, f.err.nu, f.err.beta_over_nu};
      for (int k = 0; k < 3; ++k)
        cubic_in[k] += f.converged && std::abs(est[k] - truth[k]) <= 1.96 * err[k];
    }
    std::cout << "coverage case " << c << ": converged " << ok << "/" << n << ", mean " << ms / n
              << " ms; GP 95 % (68 %) sigma_c " << in[0] << " (" << in68[0] << ") nu " << in[1]
              << " (" << in68[1] << ") b/nu " << in[2] << " (" << in68[2] << "); mean 95 % widths "
              << width[0] / ok << " " << width[1] / ok << " " << width[2] / ok << "; mean bias "
              << bias[0] / ok << " " << bias[1] / ok << " " << bias[2] / ok << "; cubic +-1.96 err "
              << cubic_in[0] << " " << cubic_in[1] << " " << cubic_in[2] << "\n";
  }
}
