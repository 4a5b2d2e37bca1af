// The files of an analysis directory as text, so that the caller decides how they reach the
// disk: the CLI writes each through io::AtomicFile (all written and checked before any is renamed
// into place, cli/analyze_command.cpp); write_analysis (analyze.hpp) writes them directly.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace ys::analysis {

// {file name, contents}: analysis.json, points.csv, fss_scan.csv (docs/analysis-json.md).
std::vector<std::pair<std::string, std::string>> analysis_files(const nlohmann::json& analysis);

}  // namespace ys::analysis
