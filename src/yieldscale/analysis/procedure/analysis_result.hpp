// The analysis as typed results: what run_analysis (analyze.hpp) computes and the one
// serializer (analysis_json.hpp) writes as analysis.json (docs/analysis-json.md).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "yieldscale/analysis/procedure/fss_result.hpp"
#include "yieldscale/analysis/procedure/points.hpp"
#include "yieldscale/analysis/procedure/warning.hpp"
#include "yieldscale/analysis/stats/nu_j.hpp"

namespace ys::analysis {

// phi_ms pooled over every Sigma at each L and the nu_J fit (analysis.json "nu_J[]").
struct NuJEntry {
  std::string geometry;
  int dim = 0;
  NuJResult fit;
  std::vector<double> L, phi_ms, phi_ms_sem;
};

struct AnalysisResult {
  std::string version, source;
  nlohmann::json sources;  // AnalysisOptions::sources, as given
  std::vector<std::string> mixed_keys;
  std::string observable;
  std::vector<PointStats> points;  // sorted by (geometry, dim, L, sigma)
  std::vector<FssResult> fss;      // one per (geometry, dim)
  std::vector<NuJEntry> nu_J;
  Diagnostics diagnostics;  // every warning, in order (the fss ones also in FssResult)
};

}  // namespace ys::analysis
