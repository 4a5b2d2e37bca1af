// Several campaign databases analysed as one study (`yieldscale analyze A.db B.db ...`).
// A store keeps one configuration, so a study with another seed is several stores. They are
// analysed together when:
//   - their configurations differ only in the seed, or in the keys named by --allow-mixed (a
//     study whose larger sizes ran with a larger time step needs --allow-mixed dt_frac: one
//     protocol per analysis unless asked, issue #34); anything else names the key and both
//     values, and nothing is analysed, and
//   - every (geometry, dim, L, Sigma) point comes from one store: a point's ensemble is never a
//     mixture of two time steps. Stores of the same physics and seed merge into one store with
//     `campaign import` of their dumps instead.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::campaign {

// The keys in which stores analysed together may always differ: the seed (other seeds give
// independent packings).
inline const std::vector<std::string> kMixableKeys = {"seed"};
// Keys that may differ only when asked (`analyze --allow-mixed KEY`; issue #34: one protocol per
// analysis): the time step first of all (dt is derived from dt_frac, so allowing dt_frac allows
// dt). Any physics key may be named; the analysis records which ones differed.
std::vector<std::string> mixable_keys(const std::vector<std::string>& allow_mixed);

struct StoreUnion {
  std::vector<analysis::TrialRecord> records;  // every store's trials, stores in the order given
  // One entry per store, for analysis.json "sources": {path, trials, dt_frac, seed, points:
  // [[dim, L, sigma], ...]} (each store's values of the mixable keys and what it supplies).
  nlohmann::json sources = nlohmann::json::array();
  std::string source;  // analysis.json "source": the paths joined with " + "
  // The keys other than the seed whose values differ between the stores (allowed by
  // --allow-mixed), for analysis.json "mixed_keys"; empty for one protocol.
  std::vector<std::string> mixed_keys;
};

// The trials of the stores at paths (each opened read-only, as load_trial_records). Throws
// io::ConfigError for a path given twice, a store without trials, stores whose configurations differ in another key,
// and a point found in two stores.
StoreUnion load_store_union(const std::vector<std::string>& paths,
                            const std::vector<std::string>& allow_mixed = {});

}  // namespace ys::campaign
