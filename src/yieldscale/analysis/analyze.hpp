// `yieldscale analyze`: per-point ensemble statistics, finite-size-scaling fits, and the
// analysis.json contract (docs/analysis-json.md; docs/protocol.md "Ensemble analysis").
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "yieldscale/analysis/procedure/analysis_result.hpp"
#include "yieldscale/analysis/procedure/options.hpp"
#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::analysis {

// The analysis as typed results (analysis_result.hpp). Throws std::runtime_error("no trials in
// <source>") for empty input and for a bad option.
AnalysisResult run_analysis(const std::vector<TrialRecord>& records, const AnalysisOptions& opt);

// analysis.json: to_json(run_analysis(records, opt)) (analysis_json.hpp).
nlohmann::json analyze(const std::vector<TrialRecord>& records, const AnalysisOptions& opt);

// Writes out_dir/analysis.json, out_dir/points.csv, out_dir/fss_scan.csv (creates out_dir).
void write_analysis(const nlohmann::json& analysis, const std::string& out_dir);

}  // namespace ys::analysis
