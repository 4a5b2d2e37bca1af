// Ensemble averages of the microstructure fields of the MS packings (docs/protocol.md
// "Measurements at every MS packing"): mean, sem and count of each field over the MS trials
// of a point that carry it.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "yieldscale/analysis/stats/ensemble_stats.hpp"

namespace ys::analysis {

std::map<std::string, MeanSem> micro_averages(
    const std::vector<const std::map<std::string, double>*>& ms_fields);

}  // namespace ys::analysis
