// Grouping of trial records into (geometry, dim, L, Sigma) points and the per-point part of
// analysis.json (docs/analysis-json.md "points").
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/bootstrap.hpp"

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

nlohmann::json point_json(const PointGroup& p, const AnalysisOptions& opt, std::uint64_t seed);

}  // namespace ys::analysis
