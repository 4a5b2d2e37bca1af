// load_trial_records (declared in store.hpp): the campaign database as the analysis sees it.
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

void add_scalars(const nlohmann::json& obj, const std::string& suffix,
                 std::map<std::string, double>& fields) {
  if (!obj.is_object()) return;
  for (const auto& [k, v] : obj.items())
    if (v.is_number()) fields[k + suffix] = v.get<double>();
}

analysis::TrialStatus status_of(const std::string& s) {
  return s == "ms"         ? analysis::TrialStatus::ms
         : s == "censored" ? analysis::TrialStatus::censored
                           : analysis::TrialStatus::failed;
}

}  // namespace

std::vector<analysis::TrialRecord> load_trial_records(const std::string& db_path) {
  const auto store = Store::open(db_path, true);
  return load_trial_records(*store, db_path);
}

std::vector<analysis::TrialRecord> load_trial_records(Store& store, const std::string& db_path) {
  const nlohmann::json config = store.config();
  const std::string geometry = config.value("geometry", std::string("shear"));
  std::vector<analysis::TrialRecord> out;
  store.for_each_trial({}, [&](TrialRow&& row) {
    analysis::TrialRecord r;
    r.geometry = geometry;
    r.dim = row.dim;
    r.L = row.key.L;
    r.sigma = row.key.sigma;
    r.trial = row.key.trial;
    r.status = status_of(row.status);
    r.strain = row.gamma_ms.value_or(std::nan(""));
    // An MS or censored trial's strain is its datum: NULL (a NaN stored, or an edited row) or an
    // infinity would poison every statistic of its point (it hung the Kaplan-Meier estimate).
    if (r.status != analysis::TrialStatus::failed && !std::isfinite(r.strain))
      throw io::ConfigError(fmt::format(
          "{}: trial (L {}, Sigma {}, trial {}) has status '{}' but gamma_ms = {} (a finite "
          "strain is required; the row is damaged or was edited: delete it and rerun `campaign "
          "run` to redo that trial)",
          db_path, r.L, r.sigma, r.trial, row.status,
          row.gamma_ms ? fmt::format("{}", r.strain) : std::string("NULL")));
    // The result's JSON text: the microstructure and flow profile as the analysis reads them.
    nlohmann::json result;
    try {
      result = nlohmann::json::parse(row.result);
    } catch (const nlohmann::json::exception& e) {
      throw io::ConfigError(
          fmt::format("{}: trial (L {}, sigma {}, trial {}) has a corrupt "
                      "result: {}",
                      db_path, r.L, r.sigma, r.trial, e.what()));
    }
    // The geometry each trial ran (its result's params), the campaign config's as fallback.
    if (const auto it = result.find("params"); it != result.end() && it->is_object())
      r.geometry = it->value("geometry", r.geometry);
    add_scalars(result.value("micro_final", nlohmann::json()), "", r.fields);
    add_scalars(result.value("micro_initial", nlohmann::json()), "_initial", r.fields);
    analysis::read_flow_sample(result.value("flow_profile", nlohmann::json()), r.flow);
    out.push_back(std::move(r));
  });
  return out;
}

}  // namespace ys::campaign
