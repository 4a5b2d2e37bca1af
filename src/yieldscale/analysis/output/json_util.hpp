// Helpers for the analysis.json contract (docs/analysis-json.md): a number that could not
// be computed is null, never NaN or infinity.
#pragma once
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

namespace ys::analysis {

inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

inline nlohmann::json num_array(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

}  // namespace ys::analysis
