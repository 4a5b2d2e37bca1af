// The one serializer of the analysis: analysis.json (docs/analysis-json.md) from the typed
// results (analysis_result.hpp). The computing code builds no JSON; a number that could not be
// computed is written as null (json_util.hpp).
#pragma once
#include <nlohmann/json.hpp>

#include "yieldscale/analysis/procedure/analysis_result.hpp"

namespace ys::analysis {

nlohmann::json to_json(const AnalysisResult& r);

// The parts (analysis_json.cpp, analysis_json_fss.cpp, analysis_json_headline.cpp).
nlohmann::json to_json(const PointStats& p);
nlohmann::json to_json(const PooledProfile& p);
nlohmann::json to_json(const NuJEntry& e);
nlohmann::json to_json(const FssResult& f);
nlohmann::json to_json(const ScanEntry& e);  // a scan entry's fit
nlohmann::json to_json(const HeadlineEstimate& h);
nlohmann::json to_json(const PointCorrelationSummary& s);
nlohmann::json to_json(const NuProfileBlock& b);
nlohmann::json to_json(const ProfileResult& r);
nlohmann::json to_json(const CurvatureEstimate& c);
nlohmann::json to_json(const std::optional<ReferenceCheck>& c);
nlohmann::json reference_table_json();

}  // namespace ys::analysis
