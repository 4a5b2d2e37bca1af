// The campaign database (one SQLite file, WAL mode, busy timeout; schema version 1):
//   meta(key, value)          format, schema_version, code_version, name, config (JSON), grid
//   packings(L, trial, ...)   the isotropic packing of each (L, trial): exact BLOB + prep JSON
//   trials(L, sigma, trial, ...) one row per trial, the columns below plus the whole
//                             to_json(TrialResult) text in `result`
//   checkpoints(L, trial, stage, sigma, ...) the state of running stages (protocol/checkpoint.hpp);
//                             a row goes in the transaction that stores its packing or result
//   runners(id = 1, ...)      the lease of the one `campaign run` writing (campaign/runner_lease.hpp)
// checkpoints and runners are created when a store is opened for writing (CREATE IF NOT EXISTS:
// databases of earlier builds gain them, builds without them ignore them; schema stays 1).
// Every write is one transaction. The primary keys make reruns idempotent.
// Opening for writing runs PRAGMA quick_check first: a damaged file is refused, never extended.
// Every open checks the tables and columns the readers use. A WAL store in a directory that
// cannot be written (read-only file system) is opened as immutable when its -wal is empty
// (docs/campaigns.md "Read-only stores"). Writers merge the WAL every ~100 pages and truncate it
// on open and close, so a full disk needs little headroom ("Full disks").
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
#include "yieldscale/protocol/checkpoint.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {

class RunnerLease;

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

  // io::ConfigError unless the file and its directory are writable (the read-only message).
  static void require_writable(const std::string& path, bool known_read_only = false);
  // io::ConfigError unless a database can be created at path (its directory exists, writable).
  static void require_creatable(const std::string& path);

  std::string meta(const std::string& key) const;  // "" when absent
  void set_meta(const std::string& key, const std::string& value);
  nlohmann::json config() const { return nlohmann::json::parse(meta("config")); }

  std::set<TrialKey> done_trials() const;
  std::set<std::pair<int, int>> stored_packings() const;  // (L, trial)
  // The stored packing, or nothing when there is none or it is damaged (it does not decode, or
  // does not match its row): then a note on stderr names (L, trial), the row is deleted (when
  // the store is open for writing) and the caller prepares the packing again.
  std::optional<protocol::Packing> load_packing(int L, int trial);
  void put_packing(int L, int trial, const std::vector<std::uint8_t>& blob,
                   const nlohmann::json& prep);
  void put_result(const nlohmann::json& result);  // a protocol::to_json(TrialResult)
  // Several results in one transaction: all are stored or none (campaign import).
  void put_results(const std::vector<const nlohmann::json*>& results);
  // PRAGMA wal_checkpoint(TRUNCATE), best effort (also done on open and close for writing).
  void checkpoint_wal();

  // Checkpoints of running stages: sigma NaN = the preparation of the (L, trial) packing.
  // load_checkpoint returns nothing for a checkpoint another build wrote (it would not resume
  // bitwise) or one that does not decode.
  void put_checkpoint(int L, double sigma, int trial, const protocol::Checkpoint& c);
  std::optional<protocol::Checkpoint> load_checkpoint(int L, double sigma, int trial) const;
  long checkpoint_count() const;
  double checkpoint_seconds() const { return checkpoint_s_; }

  // Time spent in writes (put_packing, put_result) and their count, for the run summary.
  double write_seconds() const { return write_s_; }
  long result_writes() const { return n_results_; }
  Db& db() { return *db_; }
  // Claims the runner lease (campaign/runner_lease.hpp) for the lifetime of this store, or
  // throws io::ConfigError naming the runner holding it.
  void claim_runner_lease();

  ~Store();

 private:
  explicit Store(std::unique_ptr<Db> db);
  void insert_result(const nlohmann::json& result);  // inside a transaction
  std::unique_ptr<Db> db_;
  bool writable_ = false;
  std::unique_ptr<RunnerLease> lease_;  // destroyed before db_
  double write_s_ = 0.0;
  double checkpoint_s_ = 0.0;
  long n_results_ = 0;
};

// For the analysis: every trial of a campaign database (opened read-only). fields = the numeric
// scalars of the result's "micro_final" object, and of "micro_initial" with suffix "_initial".
std::vector<analysis::TrialRecord> load_trial_records(const std::string& db_path);
// The same from a store already open (db_path names it in errors).
std::vector<analysis::TrialRecord> load_trial_records(Store& store, const std::string& db_path);

}  // namespace ys::campaign
