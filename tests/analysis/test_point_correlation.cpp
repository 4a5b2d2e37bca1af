// The correlation of points sheared from the same packings and the generalised chi2 of the
// scaling fit (analysis/point_correlation.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/stats/ensemble_stats.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"

using namespace ys::analysis;

namespace {

// Strains of n packings at two Sigma: g = c X_i + (1 - c) Y_i (X shared by the packing, Y its
// own, both exponential with mean `mean`), capped at `cap` (censored there).
struct Pair {
  std::vector<double> ga, gb;
  std::vector<bool> ca, cb;
};

Pair draw_pair(ResampleRng& rng, int n, double c, double mean_a, double mean_b, double cap) {
  Pair p;
  for (int i = 0; i < n; ++i) {
    const double x = rng.exponential(1.0);
    const double a = mean_a * (c * x + (1.0 - c) * rng.exponential(1.0));
    const double b = mean_b * (c * x + (1.0 - c) * rng.exponential(1.0));
    p.ga.push_back(std::min(a, cap));
    p.ca.push_back(a > cap);
    p.gb.push_back(std::min(b, cap));
    p.cb.push_back(b > cap);
  }
  return p;
}

std::vector<int> iota_ids(int n) {
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
  return v;
}

// Solves A x = b (n x n, row-major) by Gaussian elimination with partial pivoting.
std::vector<double> solve(std::vector<double> A, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::abs(A[i * n + k]) > std::abs(A[piv * n + k])) piv = i;
    for (std::size_t j = 0; j < n; ++j) std::swap(A[k * n + j], A[piv * n + j]);
    std::swap(b[k], b[piv]);
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = A[i * n + k] / A[k * n + k];
      for (std::size_t j = k; j < n; ++j) A[i * n + j] -= f * A[k * n + j];
      b[i] -= f * b[k];
    }
  }
  std::vector<double> x(n);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= A[k * n + j] * x[j];
    x[k] = s / A[k * n + k];
  }
  return x;
}

}  // namespace

// The influence correlation is the first-order correlation of the two log-means: over 3000
// replicate ensembles of 200 packings (20-30 % censored), the correlation of (log m_a, log m_b)
// measured across replicates matches the mean influence correlation within 0.03, for the
// censored exponential MLE and for the plain mean.
TEST(PointCorrelation, InfluenceCorrelationMatchesTheEstimatorsCorrelation) {
  for (const Estimator est : {Estimator::mean_mle, Estimator::mean}) {
    ResampleRng rng(42);
    const int reps = 3000, n = 200;
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, rho_infl = 0;
    for (int r = 0; r < reps; ++r) {
      const Pair p = draw_pair(rng, n, 0.6, 1.0, 1.6, 2.5);
      const double a = std::log(estimate(est, p.ga, p.ca).mean);
      const double b = std::log(estimate(est, p.gb, p.cb).mean);
      sa += a;
      sb += b;
      saa += a * a;
      sbb += b * b;
      sab += a * b;
      const auto ia = point_influence(est, p.ga, p.ca, iota_ids(n));
      const auto ib = point_influence(est, p.gb, p.cb, iota_ids(n));
      ASSERT_TRUE(ia && ib);
      rho_infl += influence_correlation(*ia, *ib) / reps;
    }
    const double ca = saa / reps - (sa / reps) * (sa / reps);
    const double cb = sbb / reps - (sb / reps) * (sb / reps);
    const double cab = sab / reps - (sa / reps) * (sb / reps);
    const double rho_mc = cab / std::sqrt(ca * cb);
    EXPECT_GT(rho_mc, 0.3) << estimator_name(est);  // the test is about a real correlation
    EXPECT_NEAR(rho_infl, rho_mc, 0.03) << estimator_name(est);
  }
}

// Packings that only one point has add to its variance, not to the covariance; disjoint
// packings give zero correlation.
TEST(PointCorrelation, PairsOnlySharedPackings) {
  const PointInfluence a{{0, 1, 2, 3}, {0.3, -0.1, -0.4, 0.2}};
  const PointInfluence b{{2, 3, 4}, {0.5, -0.2, -0.3}};
  const PointInfluence c{{7, 8}, {0.5, -0.5}};
  const double expect =
      (-0.4 * 0.5 + 0.2 * -0.2) / std::sqrt((0.09 + 0.01 + 0.16 + 0.04) * (0.25 + 0.04 + 0.09));
  EXPECT_NEAR(influence_correlation(a, b), expect, 1e-15);
  EXPECT_EQ(influence_correlation(a, c), 0.0);
  // the censored MLE's influences sum to zero (the mean is their own fixed point)
  const auto i = point_influence(Estimator::mean_mle, {1.0, 2.0, 5.0, 0.5},
                                 {false, false, true, false}, {3, 1, 2, 0});
  ASSERT_TRUE(i);
  EXPECT_EQ(i->keys, (std::vector<int>{0, 1, 2, 3}));
  double s = 0.0;
  for (double v : i->psi) s += v;
  EXPECT_NEAR(s, 0.0, 1e-15);
  EXPECT_FALSE(point_influence(Estimator::mean_mle, {1.0, 2.0}, {true, true}, {0, 1}));
  EXPECT_FALSE(point_influence(Estimator::mean_mle, {1.0, 2.0}, {false, false}, {0}));
}

// The fit's chi2 is r^T C^-1 r with C = D R D block-diagonal by size, computed here by solving
// the linear system directly; points without influences stay independent.
TEST(PointCorrelation, Chi2IsTheGeneralisedChi2) {
  ResampleRng rng(7);
  std::vector<ScalingPoint> pts;
  const int n = 60;
  for (int L : {8, 16}) {
    std::vector<std::vector<double>> g(3);
    for (int t = 0; t < n; ++t) {
      const double x = rng.exponential(1.0);
      for (int k = 0; k < 3; ++k) g[k].push_back(0.7 * x + 0.3 * rng.exponential(1.0 + k));
    }
    for (int k = 0; k < 3; ++k) {
      const std::vector<bool> cens(n, false);
      ScalingPoint q;
      ASSERT_TRUE(
          make_scaling_point(L, 0.1 + 0.01 * k, estimate(Estimator::mean_mle, g[k], cens), q));
      q.infl = point_influence(Estimator::mean_mle, g[k], cens, iota_ids(n));
      pts.push_back(q);
    }
  }
  pts.push_back({32, 0.11, -1.0, 0.05});  // no influences: independent
  ScalingParams p{0.11, 1.5, 0.4, {0.2, -3.0, 1.0, 0.5}};
  std::vector<double> u(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    u[i] = (pts[i].y - scaling_model(p, pts[i].L, pts[i].sigma)) / pts[i].e;
  double expect = u[6] * u[6];
  for (std::size_t blk : {0u, 3u}) {
    std::vector<double> R(9), ub(3);
    for (std::size_t a = 0; a < 3; ++a) {
      ub[a] = u[blk + a];
      for (std::size_t b = 0; b < 3; ++b)
        R[a * 3 + b] = a == b ? 1.0 : influence_correlation(*pts[blk + a].infl, *pts[blk + b].infl);
    }
    EXPECT_GT(R[1], 0.5);  // strongly correlated, so the check means something
    const std::vector<double> x = solve(R, ub);
    for (std::size_t a = 0; a < 3; ++a) expect += ub[a] * x[a];
  }
  double plain = 0.0;
  for (double v : u) plain += v * v;
  EXPECT_NEAR(scaling_chi2(pts, p), expect, 1e-10 * expect);
  EXPECT_GT(std::abs(scaling_chi2(pts, p) - plain), 0.01 * plain);  // it is not the diagonal one

  // fit_fixed_sigma_c_nu minimises the same chi2: its optimum's chi2 is scaling_chi2 there, and
  // moving any linear parameter raises it.
  ScalingParams best;
  double chi2 = 0.0;
  ASSERT_TRUE(fit_fixed_sigma_c_nu(pts, 0.11, 1.5, best, chi2));
  EXPECT_NEAR(chi2, scaling_chi2(pts, best), 1e-9 * (1.0 + chi2));
  ScalingParams moved = best;
  moved.poly[1] += 0.05;
  EXPECT_GT(scaling_chi2(pts, moved), chi2);
  moved = best;
  moved.beta_over_nu += 0.01;
  EXPECT_GT(scaling_chi2(pts, moved), chi2);
}

// Without influences every fit is the plain weighted one, bit for bit.
TEST(PointCorrelation, IndependentPointsKeepThePlainChi2) {
  std::vector<ScalingPoint> pts{{8, 0.1, -0.5, 0.05}, {8, 0.12, -0.8, 0.04}, {16, 0.1, -0.9, 0.06}};
  const ScalingParams p{0.11, 1.5, 0.4, {0.2, -3.0, 1.0, 0.5}};
  double plain = 0.0;
  for (const auto& q : pts) {
    const double r = (q.y - scaling_model(p, q.L, q.sigma)) / q.e;
    plain += r * r;
  }
  EXPECT_EQ(scaling_chi2(pts, p), plain);
  EXPECT_TRUE(Whitening(pts).identity());
}

// Two points whose trials are the same strains have R = 1: not positive definite, so that
// size is fitted as independent, and the block is counted.
TEST(PointCorrelation, ASingularBlockIsCountedAndLeftIndependent) {
  const std::vector<double> g{1.0, 2.0, 0.5, 3.0, 1.5};
  const std::vector<bool> c(5, false);
  std::vector<ScalingPoint> pts;
  for (double s : {0.1, 0.11}) {
    ScalingPoint q;
    ASSERT_TRUE(make_scaling_point(8, s, estimate(Estimator::mean_mle, g, c), q));
    q.infl = point_influence(Estimator::mean_mle, g, c, iota_ids(5));
    pts.push_back(q);
  }
  const Whitening w(pts);
  EXPECT_EQ(w.not_positive_definite(), 1);
  EXPECT_TRUE(w.identity());
}

// A resample's draw slots pair its entries: unique within a point, and one slot is one trial at
// every Sigma of a size.
TEST(PointCorrelation, ResampleDrawSlotsPairTheSameTrial) {
  std::vector<PointTrials> pts;
  for (double s : {0.1, 0.11}) {
    PointTrials p{8, s, {}, {}, {}, {}};
    for (int t = 0; t < 30; ++t) {
      if (s == 0.11 && t == 4) continue;  // one trial missing at one Sigma
      p.gammas.push_back(1.0 + t);
      p.censored.push_back(false);
      p.trial_ids.push_back(t);
    }
    pts.push_back(p);
  }
  ResampleRng rng(3);
  std::vector<PointTrials> out;
  resample_paired(pts, rng, out);
  std::map<int, int> trial_of_slot;
  for (const PointTrials& r : out) {
    ASSERT_EQ(r.draw_slots.size(), r.gammas.size());
    std::set<int> seen(r.draw_slots.begin(), r.draw_slots.end());
    EXPECT_EQ(seen.size(), r.draw_slots.size());
    for (std::size_t i = 0; i < r.draw_slots.size(); ++i) {
      const auto [it, fresh] = trial_of_slot.emplace(r.draw_slots[i], r.trial_ids[i]);
      if (!fresh) {
        EXPECT_EQ(it->second, r.trial_ids[i]);
      }
    }
  }
}

// Shrinkage: scale s multiplies every correlation; s = 0 is the independent fit exactly.
TEST(PointCorrelation, ScaleShrinksTheCorrelations) {
  ResampleRng rng(11);
  const int n = 80;
  std::vector<std::vector<double>> g(2);
  for (int t = 0; t < n; ++t) {
    const double x = rng.exponential(1.0);
    for (int k = 0; k < 2; ++k) g[k].push_back(0.8 * x + 0.2 * rng.exponential(1.0));
  }
  const std::vector<bool> cens(n, false);
  auto points = [&](double scale) {
    std::vector<ScalingPoint> pts;
    for (int k = 0; k < 2; ++k) {
      ScalingPoint q;
      EXPECT_TRUE(
          make_scaling_point(8, 0.1 + 0.02 * k, estimate(Estimator::mean_mle, g[k], cens), q));
      q.infl = point_influence(Estimator::mean_mle, g[k], cens, iota_ids(n), scale);
      pts.push_back(q);
    }
    return pts;
  };
  const ScalingParams p{0.11, 1.5, 0.4, {0.2, -3.0, 1.0, 0.5}};
  const auto full = points(1.0);
  const double rho = influence_correlation(*full[0].infl, *full[1].infl);
  ASSERT_GT(rho, 0.5);
  std::vector<double> u(2);
  for (std::size_t i = 0; i < 2; ++i)
    u[i] = (full[i].y - scaling_model(p, full[i].L, full[i].sigma)) / full[i].e;
  for (const double s : {0.0, 0.5, 1.0}) {
    const double r = s * rho;  // the 2 x 2 inverse: (u0^2 + u1^2 - 2 r u0 u1) / (1 - r^2)
    const double expect = (u[0] * u[0] + u[1] * u[1] - 2.0 * r * u[0] * u[1]) / (1.0 - r * r);
    EXPECT_NEAR(scaling_chi2(points(s), p), expect, 1e-10 * expect) << s;
  }
  EXPECT_TRUE(Whitening(points(0.0)).identity());
  EXPECT_EQ(scaling_chi2(points(0.0), p), u[0] * u[0] + u[1] * u[1]);
}

// Two stores in one study may hold the same size with other seeds or time steps: the same trial
// index is then another packing. Points of different packing sets are neither correlated nor
// paired by the bootstrap.
TEST(PointCorrelation, PackingSetsDoNotPair) {
  const std::vector<double> g{1.0, 2.0, 0.5, 3.0, 1.5, 0.7};
  const std::vector<bool> c(6, false);
  const auto a = point_influence(Estimator::mean_mle, g, c, iota_ids(6), 1.0, 0);
  const auto b = point_influence(Estimator::mean_mle, g, c, iota_ids(6), 1.0, 1);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(influence_correlation(*a, *a), 1.0);
  EXPECT_EQ(influence_correlation(*a, *b), 0.0);
  std::vector<PointTrials> pts;
  for (int set : {0, 1}) {
    PointTrials p{8, 0.1 + 0.01 * set, {}, {}, {}, {}};
    for (int t = 0; t < 40; ++t) {
      p.gammas.push_back(1.0 + t);
      p.censored.push_back(false);
      p.trial_ids.push_back(t);
    }
    p.packing_set = set;
    pts.push_back(p);
  }
  ResampleRng rng(5);
  std::vector<PointTrials> out;
  resample_paired(pts, rng, out);
  EXPECT_EQ(out[1].packing_set, 1);
  EXPECT_NE(out[0].trial_ids, out[1].trial_ids);  // each set draws on its own
}
