// Grouping of trial records into (geometry, dim, L, Sigma) points and each point's statistics
// (docs/analysis-json.md "points").
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/procedure/options.hpp"
#include "yieldscale/analysis/stats/ensemble_stats.hpp"
#include "yieldscale/analysis/stats/exponential_gof.hpp"
#include "yieldscale/analysis/stats/kaplan_meier.hpp"
#include "yieldscale/analysis/stats/pooled_flow.hpp"
#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::analysis {

struct PointGroup {
  std::string geometry;
  int dim = 0;
  PointTrials trials;  // MS and censored trials; failed ones are only counted
  int n_failed = 0;
  std::vector<const std::map<std::string, double>*> ms_fields;
  std::vector<const FlowSample*> flows;  // MS and censored trials that recorded a profile
};

// Sorted by (geometry, dim, L, sigma).
std::vector<PointGroup> group_points(const std::vector<TrialRecord>& records);

// "point (shear, 2, 6, 0.14)"
std::string point_label(const PointGroup& p);

// One point's statistics (analysis.json "points[]").
struct PointStats {
  std::string geometry;
  int dim = 0, L = 0;
  double sigma = 0.0;
  int n = 0, n_ms = 0, n_censored = 0, n_failed = 0;
  MeanSem plain, mle, mle_fisher;  // mean_sem, exponential_mle_robust, exponential_mle
  KaplanMeier km;
  GofResult gof{kNaN, kNaN};  // the exponential test
  int gof_resamples = 0;
  std::vector<double> gammas;  // every MS and censored trial's value
  std::vector<bool> censored;  // parallel to gammas
  std::map<std::string, MeanSem> micro;
  std::optional<PooledProfile> flow;  // when the trials recorded profiles
};

PointStats point_stats(const PointGroup& p, const AnalysisOptions& opt, std::uint64_t seed);

}  // namespace ys::analysis
