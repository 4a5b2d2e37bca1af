// Correlation between the per-point estimates of one size (docs/analysis-json.md
// "point_correlation"). A campaign shears packing (L, trial) at every Sigma, so the means of
// neighbouring Sigma at one L rest on the same packings and are correlated (measured rank
// correlations of the strains: 0.15-0.99 in 2D, 0.25-0.91 in 3D). The scaling fit then
// minimises the generalised chi2 = r^T C^-1 r with C block-diagonal by size (different sizes
// are different packings) and C = D R D: D the points' own errors e_i (as before), R the
// correlation of the estimates, from the trials' influence on each point's log-mean
// (first order, the same approximation as e_i): for the censored exponential MLE
// m = S/k (S the sum of all strains, k the number that reached MS),
//   psi_i = (g_i - d_i m) / S,
// for the plain mean (and the restricted mean with censoring at the cap, which is the plain mean
// of the stored strains) psi_i = (g_i - m) / S; R_ab = sum psi_ai psi_bi over the packings the
// two points share / sqrt(sum psi_a^2 sum psi_b^2). R is a Gram matrix, so positive
// semi-definite; a block that is not positive definite (numerically) is fitted as independent
// and counted. Residuals r_i/e_i are whitened by L_R^-1 (R = L_R L_R^T, Cholesky), block by
// block; with no correlation data the whitening is the identity and every fit is bitwise the
// independent one.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "yieldscale/analysis/stats/estimator.hpp"

namespace ys::analysis {

struct ScalingPoint;

// A point's trials' influence on its log-mean, keyed by packing (sorted by key).
struct PointInfluence {
  std::vector<int> keys;
  std::vector<double> psi;
  // Shrinkage toward independence: the fits use R_ab = scale * (the influence correlation)
  // between two points (the geometric mean of their scales), so 1 is the estimated correlation
  // and 0 independent points (`--covariance paired:SCALE`, a robustness check).
  double scale = 1.0;
  // The packing set (TrialRecord::packing_set): points of different sets share no packings.
  int set = 0;
};

// keys: the packing of each value (trial index, or a resample's draw slot); the values with
// equal keys (a resample's duplicates never share a slot) are summed. Null when the estimate is
// unusable (no MS value, a zero sum) or keys do not match the values.
std::shared_ptr<const PointInfluence> point_influence(Estimator est,
                                                      const std::vector<double>& values,
                                                      const std::vector<bool>& censored,
                                                      const std::vector<int>& keys,
                                                      double scale = 1.0, int set = 0);

// R_ab of two points (0 when either has no spread or their packing sets differ).
double influence_correlation(const PointInfluence& a, const PointInfluence& b);

// The correlation matrix of the points `idx` of one size (each has an influence), row-major
// m x m with a unit diagonal: each pair's influence correlation times their scales (the
// geometric mean where they differ). `any`: an off-diagonal is not zero.
std::vector<double> size_correlation(const std::vector<ScalingPoint>& pts,
                                     const std::vector<std::size_t>& idx, bool& any);

// L_R^-1 of the points' correlation, block by size. Default: the identity.
class Whitening {
 public:
  Whitening() = default;
  explicit Whitening(const std::vector<ScalingPoint>& pts);
  bool identity() const { return blocks_.empty(); }
  // u (length n = points): the scaled residuals r_i/e_i in, L_R^-1 u out (in place).
  void apply(std::vector<double>& u) const;
  // The same on each of the p columns of the row-major n x p matrix J.
  void apply_columns(std::vector<double>& J, std::size_t p) const;
  int not_positive_definite() const { return n_not_pd_; }
  // A weighted linear least-squares problem (row-major X, n x p; y; weights w = 1/e^2) turned
  // into its generalised one: rows and y divided by e_i, whitened, weights 1. Nothing changes
  // for the identity.
  void whiten_lsq(std::vector<double>& X, std::size_t p, std::vector<double>& y,
                  std::vector<double>& w, const std::vector<double>& e) const;

 private:
  struct Block {
    std::vector<std::size_t> idx;  // point indices, increasing
    std::vector<double> l;         // lower Cholesky factor of R, row-major m x m
  };
  std::vector<Block> blocks_;
  int n_not_pd_ = 0;
};

// The fss entry's "point_correlation" block (docs/analysis-json.md): the model, and per size the
// correlation of each point with the next Sigma's.
// How the fits treat the points (analysis.json "point_correlation"): per size, its Sigma in
// increasing order and the correlation of each point's estimate with the next Sigma's.
struct PointCorrelationSize {
  int L = 0;
  std::vector<double> sigma, rho_next;
};
struct PointCorrelationSummary {
  bool used = false;   // paired; false: diagonal
  double scale = 0.0;  // the shrinkage (0 when not used)
  int not_positive_definite = 0;
  std::vector<PointCorrelationSize> sizes;  // empty when not used
};
PointCorrelationSummary point_correlation_summary(const std::vector<ScalingPoint>& pts, bool used,
                                                  double scale = 1.0);

}  // namespace ys::analysis
