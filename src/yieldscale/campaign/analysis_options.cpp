#include "yieldscale/campaign/analysis_options.hpp"

#include <algorithm>
#include <stdexcept>

#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {

analysis::AnalysisOptions parse_analysis_options(
    const std::vector<std::pair<std::string, std::string>>& opts, const std::string& dash) {
  analysis::AnalysisOptions o;
  for (const auto& [k, v] : opts) {
    if (k == "estimator") {
      if (v != "mean_mle" && v != "mean" && v != "rmean_km")
        throw io::ConfigError(dash + "estimator '" + v +
                              "' is not allowed (allowed: mean_mle, mean, rmean_km)");
      o.estimator = v;
    } else if (k == "bootstrap") {
      try {
        o.bootstrap_resamples = std::stoi(v);
      } catch (const std::exception&) {
        o.bootstrap_resamples = -1;
      }
      if (o.bootstrap_resamples < 0 || o.bootstrap_resamples > 100000)
        throw io::ConfigError(dash + "bootstrap '" + v +
                              "' is not allowed (allowed: integer 0..100000)");
    } else if (k == "covariance") {
      const std::string bad = dash + "covariance '" + v +
                              "' is not allowed (allowed: paired, diagonal, or paired:SCALE with "
                              "0 <= SCALE <= 1)";
      if (v == "paired" || v == "diagonal") {
        o.correlated_points = v == "paired";
      } else if (v.rfind("paired:", 0) == 0) {
        const std::string num = v.substr(7);
        try {
          std::size_t used = 0;
          o.correlation_scale = std::stod(num, &used);
          if (used != num.size()) throw std::invalid_argument(num);
        } catch (const std::exception&) {
          throw io::ConfigError(bad);
        }
        if (!(o.correlation_scale >= 0.0 && o.correlation_scale <= 1.0)) throw io::ConfigError(bad);
      } else {
        throw io::ConfigError(bad);
      }
    } else if (k == "allow-mixed") {
      // Keys in which the stores of one study may differ (one protocol per analysis otherwise).
      std::size_t from = 0;
      while (from <= v.size()) {
        const std::size_t comma = std::min(v.find(',', from), v.size());
        const std::string key = v.substr(from, comma - from);
        if (!io::find_param_key(key) || key == "seed")
          throw io::ConfigError(dash + "allow-mixed '" + key +
                                "' is not allowed (allowed: physics keys of `yieldscale keys`, "
                                "comma-separated, e.g. dt_frac; the seed may always differ)");
        o.allow_mixed.push_back(key);
        from = comma + 1;
      }
    } else if (k == "seed") {
      try {
        std::size_t used = 0;
        o.seed = std::stoull(v, &used);
        if (used != v.size() || v[0] == '-') throw std::invalid_argument(v);
      } catch (const std::exception&) {
        throw io::ConfigError(dash + "seed '" + v + "' is not allowed (allowed: integer >= 0)");
      }
    }
  }
  return o;
}

}  // namespace ys::campaign
