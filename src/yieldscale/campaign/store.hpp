// The campaign database (one SQLite file, WAL mode, busy timeout; schema version 1):
//   meta(key, value)          format, schema_version, code_version, name, config (JSON), grid
//   packings(L, trial, ...)   the isotropic packing of each (L, trial): exact BLOB + prep JSON
//   trials(L, sigma, trial, ...) one row per trial, the columns below plus the whole
//                             to_json(TrialResult) text in `result`
// Every write is one transaction. The primary keys make reruns idempotent.
#pragma once
#include <compare>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/trial_record.hpp"
#include "yieldscale/campaign/sqlite_db.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {

inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kFormatName = "yieldscale-campaign";

struct TrialKey {
  int L = 0;
  double sigma = 0.0;
  int trial = 0;
  auto operator<=>(const TrialKey&) const = default;
};

class Store {
 public:
  // An existing campaign database. A missing file, a file that is not a yieldscale campaign
  // database or another schema version -> io::ConfigError. read_only never writes anything.
  static std::unique_ptr<Store> open(const std::string& path, bool read_only);
  // A new database with the schema and the meta rows (the file must not exist).
  static std::unique_ptr<Store> create(const std::string& path, const nlohmann::json& config,
                                       const std::string& name);

  std::string meta(const std::string& key) const;  // "" when absent
  void set_meta(const std::string& key, const std::string& value);
  nlohmann::json config() const { return nlohmann::json::parse(meta("config")); }

  std::set<TrialKey> done_trials() const;
  std::set<std::pair<int, int>> stored_packings() const;  // (L, trial)
  std::optional<protocol::Packing> load_packing(int L, int trial) const;
  void put_packing(int L, int trial, const std::vector<std::uint8_t>& blob,
                   const nlohmann::json& prep);
  void put_result(const nlohmann::json& result);  // a protocol::to_json(TrialResult)

  // Time spent in writes (put_packing, put_result) and their count, for the run summary.
  double write_seconds() const { return write_s_; }
  long result_writes() const { return n_results_; }
  Db& db() { return *db_; }

 private:
  explicit Store(std::unique_ptr<Db> db) : db_(std::move(db)) {}
  std::unique_ptr<Db> db_;
  double write_s_ = 0.0;
  long n_results_ = 0;
};

// For the analysis: every trial of a campaign database (opened read-only). fields = the numeric
// scalars of the result's "micro_final" object, and of "micro_initial" with suffix "_initial".
std::vector<analysis::TrialRecord> load_trial_records(const std::string& db_path);

}  // namespace ys::campaign
