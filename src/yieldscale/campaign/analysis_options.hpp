// The analysis options of `yieldscale analyze` / `report` and of the Python module's analyze(),
// parsed and checked once: (key, value) pairs, key without dashes (estimator, bootstrap, seed,
// covariance = paired | diagonal | paired:SCALE, allow-mixed = KEY[,KEY]); an unknown value is a
// ConfigError naming the option as the caller spells it (dash: "--" for the command line, ""
// for Python keyword arguments). In the campaign room because --allow-mixed checks its keys
// against the key table (io), which the analysis room does not see.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "yieldscale/analysis/analyze.hpp"

namespace ys::campaign {

analysis::AnalysisOptions parse_analysis_options(
    const std::vector<std::pair<std::string, std::string>>& opts, const std::string& dash);

}  // namespace ys::campaign
