// Several campaign databases analysed as one study (`yieldscale analyze A.db B.db ...`).
// A store keeps one configuration, so a study whose larger sizes ran with a larger time step
// (dt_frac 0.1, validated against 0.05 below and above Sigma_c: docs/validation.md) or with
// another seed is several stores. They are analysed together when:
//   - their configurations differ only in kMixableKeys (anything else names the key and both
//     values, and nothing is analysed), and
//   - every (geometry, dim, L, Sigma) point comes from one store: a point's ensemble is never a
//     mixture of two time steps. Stores of the same physics and seed merge into one store with
//     `campaign import` of their dumps instead.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/trial_record.hpp"

namespace ys::campaign {

// The keys in which stores analysed together may differ: the time step (dt is derived from
// dt_frac) and the seed (other seeds give independent packings).
inline const std::vector<std::string> kMixableKeys = {"dt_frac", "dt", "seed"};

struct StoreUnion {
  std::vector<analysis::TrialRecord> records;  // every store's trials, stores in the order given
  // One entry per store, for analysis.json "sources": {path, trials, dt_frac, seed, points:
  // [[dim, L, sigma], ...]} (each store's values of the mixable keys and what it supplies).
  nlohmann::json sources = nlohmann::json::array();
  std::string source;  // analysis.json "source": the paths joined with " + "
};

// The trials of the stores at paths (each opened read-only, as load_trial_records). Throws
// io::ConfigError for a path given twice, a store without trials, stores whose configurations differ in another key,
// and a point found in two stores.
StoreUnion load_store_union(const std::vector<std::string>& paths);

}  // namespace ys::campaign
