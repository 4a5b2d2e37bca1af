// load_store_union (store_union.hpp): several campaign databases as one set of trial records.
#include "yieldscale/campaign/store_union.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

nlohmann::json without(nlohmann::json config, const std::vector<std::string>& keys) {
  for (const auto& k : keys) config.erase(k);
  return config;
}

// The first key other than `keys` in which the two configurations differ ("" when none). A key
// one store predates counts as equal when the other has it at its default (or legacy value), in
// whichever order the stores were given.
std::string physics_difference(const nlohmann::json& a, const std::string& a_path,
                               const nlohmann::json& b, const std::string& b_path,
                               const std::vector<std::string>& keys) {
  const nlohmann::json x = without(a, keys), y = without(b, keys);
  const std::string ab = config_difference(x, y, a_path, b_path);
  if (ab.empty() || config_difference(y, x, b_path, a_path).empty()) return {};
  return ab;
}

using Point = std::tuple<std::string, int, int, double>;  // geometry, dim, L, sigma

}  // namespace

std::vector<std::string> mixable_keys(const std::vector<std::string>& allow_mixed) {
  std::vector<std::string> keys = kMixableKeys;
  for (const auto& k : allow_mixed) {
    keys.push_back(k);
    if (k == "dt_frac") keys.push_back("dt");
  }
  return keys;
}

StoreUnion load_store_union(const std::vector<std::string>& paths,
                            const std::vector<std::string>& allow_mixed) {
  namespace fs = std::filesystem;
  if (paths.empty()) throw io::ConfigError("no campaign database given");
  StoreUnion out;
  std::vector<nlohmann::json> configs;
  std::map<Point, std::string> owner;
  std::set<std::string> seen;
  for (const auto& path : paths) {
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(path, ec);
    if (!seen.insert(ec ? path : canon.string()).second)
      throw io::ConfigError(fmt::format("{}: the database is given twice", path));
    const auto store = Store::open(path, true);
    std::vector<analysis::TrialRecord> recs = load_trial_records(*store, path);
    for (auto& r : recs) r.packing_set = static_cast<int>(configs.size());
    if (recs.empty())
      throw io::ConfigError(fmt::format("{}: the campaign database holds no trials yet", path));
    const nlohmann::json config = store->config();
    if (!configs.empty()) {
      const std::string diff =
          physics_difference(configs[0], paths[0], config, path, mixable_keys(allow_mixed));
      if (!diff.empty()) {
        // Would the time step alone allow it? Then say how to ask for it.
        std::vector<std::string> with_dt = allow_mixed;
        with_dt.push_back("dt_frac");
        const bool only_dt =
            physics_difference(configs[0], paths[0], config, path, mixable_keys(with_dt)).empty();
        throw io::ConfigError(fmt::format(
            "{} cannot be analysed with {}: {}. {}", path, paths[0], diff,
            only_dt ? "One protocol per analysis: stores of one study share the time step "
                      "unless asked (`--allow-mixed dt_frac` analyses them as one study and "
                      "records it in analysis.json \"mixed_keys\")"
                    : "Stores analysed together may differ only in the seed and in the keys "
                      "named by --allow-mixed"));
      }
      for (const auto& k : allow_mixed) {
        if (config.value(k, nlohmann::json()) != configs[0].value(k, nlohmann::json()) &&
            std::find(out.mixed_keys.begin(), out.mixed_keys.end(), k) == out.mixed_keys.end()) {
          out.mixed_keys.push_back(k);
        }
      }
    }
    configs.push_back(config);
    std::set<Point> mine;
    for (const auto& r : recs) mine.insert({r.geometry, r.dim, r.L, r.sigma});
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : mine) {
      const auto [it, fresh] = owner.emplace(p, path);
      if (!fresh)
        throw io::ConfigError(fmt::format(
            "the point ({}, dim {}, L {}, Sigma {}) is in both {} and {}: each point's trials "
            "must come from one store (stores of one configuration merge with `yieldscale "
            "campaign import` of their dumps)",
            std::get<0>(p), std::get<1>(p), std::get<2>(p), std::get<3>(p), it->second, path));
      points.push_back({std::get<1>(p), std::get<2>(p), std::get<3>(p)});
    }
    out.sources.push_back({{"path", path},
                           {"trials", recs.size()},
                           {"dt_frac", config.value("dt_frac", nlohmann::json())},
                           {"seed", config.value("seed", nlohmann::json())},
                           {"points", points}});
    out.source += (out.source.empty() ? "" : " + ") + path;
    out.records.insert(out.records.end(), std::make_move_iterator(recs.begin()),
                       std::make_move_iterator(recs.end()));
  }
  return out;
}

}  // namespace ys::campaign
