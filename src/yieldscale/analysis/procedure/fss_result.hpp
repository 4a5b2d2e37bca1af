// One (geometry, dim)'s finite-size-scaling result (analysis.json "fss[]",
// docs/analysis-json.md): the scan, the headline, the paper's rule, the bootstrap, the profiles,
// the model-light Sigma_c and the Houdayer-Hartmann quality.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/collapse_quality.hpp"
#include "yieldscale/analysis/fit/fss_scan.hpp"
#include "yieldscale/analysis/fit/gp_scaling.hpp"
#include "yieldscale/analysis/fit/nu_profile.hpp"
#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/fit/profile_likelihood.hpp"
#include "yieldscale/analysis/fit/reference_check.hpp"
#include "yieldscale/analysis/procedure/curvature_sigma_c.hpp"
#include "yieldscale/analysis/procedure/headline.hpp"
#include "yieldscale/analysis/procedure/options.hpp"
#include "yieldscale/analysis/procedure/points.hpp"
#include "yieldscale/analysis/procedure/warning.hpp"
#include "yieldscale/analysis/procedure/window_rule.hpp"

namespace ys::analysis {

// The bootstrap of the whole procedure, as "fss.bootstrap" reports it: the headline values'
// central 68 % intervals, when at least half the resamples gave a headline.
struct BootstrapSummary {
  int n_resamples = 0, n_ok = 0;
  std::optional<std::array<Spread, 3>> interval68;
};

// Houdayer-Hartmann on the headline window (all points without one), inside `bounds`; `err` its
// bootstrap errors.
struct HHQuality {
  HHResult result;
  std::array<double, 3> err{kNaN, kNaN, kNaN};
  HHBounds bounds;
  bool on_headline = false;
};

struct FssResult {
  std::string geometry;
  int dim = 0;
  std::string estimator;
  PointCorrelationSummary point_correlation;
  // Too few sizes or points for any fit: why; every other part is empty then.
  std::optional<std::string> no_fit_reason;
  HeadlineEstimate headline;
  std::optional<ProfileResult> profile;  // on the headline window
  WindowId profile_window;
  std::optional<CurvatureEstimate> model_light;
  // The Gaussian-process scaling analysis on the headline window's points (analysis plan v2).
  std::optional<GpScalingResult> gp_scaling;
  std::vector<ScanEntry> scan;
  WindowChoice choice;  // parallel to scan
  std::optional<ReferenceCheck> reference_fit;
  std::optional<NuProfileBlock> nu_profile;
  ScanSummary summary;  // the paper's rule
  double good_chi2_max = 2.5;
  BootstrapSummary bootstrap;
  std::optional<HHQuality> hh;
  std::vector<Warning> warnings;
};

// `points`: the usable points of this (geometry, dim) (enough trials, finite mean and sem);
// `gof_p`: their exponential-test p-values (PointStats::gof), absent = not tested.
FssResult fss_result(const std::string& geometry, int dim,
                     const std::vector<const PointGroup*>& points,
                     const std::map<const PointGroup*, double>& gof_p, const AnalysisOptions& opt,
                     std::uint64_t seed);

}  // namespace ys::analysis
