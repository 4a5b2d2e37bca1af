#include "yieldscale/analysis/stats/micro.hpp"

#include <cmath>

namespace ys::analysis {

std::map<std::string, MeanSem> micro_averages(
    const std::vector<const std::map<std::string, double>*>& ms_fields) {
  std::map<std::string, std::vector<double>> values;
  for (const auto* f : ms_fields) {
    for (const auto& [key, v] : *f) {
      if (std::isfinite(v)) values[key].push_back(v);
    }
  }
  std::map<std::string, MeanSem> out;
  for (const auto& [key, v] : values) out[key] = mean_sem(v);
  return out;
}

}  // namespace ys::analysis
