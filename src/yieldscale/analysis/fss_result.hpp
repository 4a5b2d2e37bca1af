// One "fss" entry of analysis.json (docs/analysis-json.md): scan, best, summary, bootstrap and
// Houdayer-Hartmann quality for one (geometry, dim).
#pragma once
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/fss_scan.hpp"
#include "yieldscale/analysis/points.hpp"

namespace ys::analysis {

nlohmann::json scan_entry_json(const ScanEntry& e);

// `points`: the usable points of this (geometry, dim) (enough trials, finite mean and sem);
// `gof_p`: their exponential-test p-values (points[].exp_gof.p_value), absent = not tested.
// Appends to `warnings` whatever made a part null and every warning of the headline.
nlohmann::json fss_entry(const std::string& geometry, int dim,
                         const std::vector<const PointGroup*>& points,
                         const std::map<const PointGroup*, double>& gof_p,
                         const AnalysisOptions& opt, std::uint64_t seed,
                         std::vector<std::string>& warnings);

}  // namespace ys::analysis
