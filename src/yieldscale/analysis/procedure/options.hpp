// The options of one analysis (`analyze`, `report`, Python's analyze(); parsed in
// campaign/analysis_options.hpp).
#pragma once
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ys::analysis {

struct AnalysisOptions {
  std::string source = "<memory>";  // written to "source" and used in error messages
  // Written to "sources": one entry per campaign database analysed (campaign/store_union.hpp);
  // null for a CSV file or trials given in memory.
  nlohmann::json sources;
  std::string estimator = "mean_mle";  // "mean_mle" | "mean" | "rmean_km"
  std::vector<double> x_max{0.1, 0.15, 0.2, 0.3};
  int min_trials = 2;  // fewer trials: warning, excluded from fits
  int bootstrap_resamples = 200;
  int gof_resamples = 200;     // parametric bootstrap of the exponential KS test
  double good_chi2_max = 2.5;  // a "good" fit has chi2/n below this (paper App. B)
  // Fit the points of one size with their correlation (they are sheared from the same
  // packings; point_correlation.hpp); false: every point independent (--covariance diagonal).
  bool correlated_points = true;
  // The fits' correlations are this times the estimated ones (shrinkage toward independence,
  // 0..1; `--covariance paired:SCALE`). Only with correlated_points.
  double correlation_scale = 1.0;
  std::uint64_t seed = 20240601;  // every resampling stream derives from it
  // Keys the stores of one study may differ in (`--allow-mixed`; the seed always may), and those
  // that did differ (analysis.json "mixed_keys"; campaign/store_union.hpp).
  std::vector<std::string> allow_mixed;
  std::vector<std::string> mixed_keys;
  // phi_J for the nu_J fit, keyed by geometry + dim ("shear3"); a key not here is fitted.
  std::map<std::string, double> phi_J{{"shear3", 0.643}};
};

}  // namespace ys::analysis
