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
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/stats/trial_record.hpp"
#include "yieldscale/protocol/checkpoint.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {

class Db;
class RunnerLease;

inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kFormatName = "yieldscale-campaign";

struct TrialKey {
  int L = 0;
  double sigma = 0.0;
  int trial = 0;
  auto operator<=>(const TrialKey&) const = default;
};

// One row of the trials table: its scalar columns, typed (an empty optional is SQL NULL), and
// the result's JSON text (the whole protocol::to_json(TrialResult): the text that dumps carry).
// trial_row() makes one from a TrialResult, or from a result's JSON where a result arrives as
// text (a dump line, the MPI wire); the store writes what it is given, byte for byte.
struct TrialRow {
  TrialKey key;
  int dim = 0;
  std::string status;  // "ms", "censored", "failed"
  std::string reason;
  std::optional<double> gamma_ms;  // the strain (gamma_ms, or the riverbed's delta_ms)
  bool censored = false;
  std::optional<double> y_initial, y_final, plate_dx;
  std::optional<long long> prep_steps, shear_steps;
  std::optional<double> prep_time, shear_time;
  std::optional<double> grain_residual, plate_residual;  // max_grain_force, max_plate_force
  std::optional<double> prep_wall_s, shear_wall_s, wall_s;
  std::string result;        // JSON text; empty when a query left it out (TrialQuery)
  double finished_at = 0.0;  // unix time of the write (set by Store::put)
};

TrialRow trial_row(const protocol::TrialResult& r);
// From a protocol::to_json(TrialResult), checked as campaign import checks a dump's line (a
// missing key: nlohmann::json::exception). The text is result.dump().
TrialRow trial_row(const nlohmann::json& result);

// Which rows Store::trials() returns.
struct TrialQuery {
  std::optional<int> L;       // only this size
  bool finished = false;      // only MS and censored trials (no failed ones)
  bool with_result = true;    // with the result's JSON text
  bool stored_order = false;  // in the order they were stored (else by L, Sigma, trial)
};

// campaign status: the trials of one (L, Sigma) point.
struct PointSummary {
  int L = 0;
  double sigma = 0.0;
  long done = 0, ms = 0, censored = 0, failed = 0;
  double wall_s = 0.0;  // summed trial wall time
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
  // The trial rows (TrialQuery: which, in what order, with or without the result text).
  std::vector<TrialRow> trials(const TrialQuery& q = {}) const;
  // The same one row at a time, without holding them all (the analysis loader, the export).
  void for_each_trial(const TrialQuery& q, const std::function<void(TrialRow&&)>& f) const;
  // The sizes L with a trial, ascending.
  std::vector<int> sizes() const;
  // One summary per (L, Sigma) with a trial, by L then Sigma.
  std::vector<PointSummary> point_summaries() const;
  std::set<std::pair<int, int>> stored_packings() const;  // (L, trial)
  // The stored packing, or nothing when there is none or it is damaged (it does not decode, or
  // does not match its row): then a note on stderr names (L, trial), the row is deleted (when
  // the store is open for writing) and the caller prepares the packing again.
  std::optional<protocol::Packing> load_packing(int L, int trial);
  void put_packing(int L, int trial, const std::vector<std::uint8_t>& blob,
                   const nlohmann::json& prep);
  // A trial's result: its row (trial_row) in one transaction; a row already there is kept (the
  // same deterministic trial). Also drops the checkpoint of its shear stage.
  void put(const protocol::TrialResult& result);
  void put(const TrialRow& row);
  // Several rows in one transaction: all are stored or none (campaign import).
  void put(const std::vector<TrialRow>& rows);
  // PRAGMA wal_checkpoint(TRUNCATE), best effort (also done on open and close for writing).
  void checkpoint_wal();

  // Checkpoints of running stages: sigma NaN = the preparation of the (L, trial) packing.
  // load_checkpoint returns nothing for a checkpoint another build wrote (it would not resume
  // bitwise) or one that does not decode.
  void put_checkpoint(int L, double sigma, int trial, const protocol::Checkpoint& c);
  std::optional<protocol::Checkpoint> load_checkpoint(int L, double sigma, int trial) const;
  long checkpoint_count() const;
  double checkpoint_seconds() const { return checkpoint_s_; }

  // Time spent in writes (put_packing, put) and their count, for the run summary.
  double write_seconds() const { return write_s_; }
  long result_writes() const { return n_results_; }
  // Claims the runner lease (campaign/runner_lease.hpp) for the lifetime of this store, or
  // throws io::ConfigError naming the runner holding it.
  void claim_runner_lease();

  ~Store();

 private:
  explicit Store(std::unique_ptr<Db> db);
  void insert(const TrialRow& row);  // inside a transaction
  std::unique_ptr<Db> db_;
  bool writable_ = false;
  std::unique_ptr<RunnerLease> lease_;  // destroyed before db_
  double write_s_ = 0.0;
  double checkpoint_s_ = 0.0;
  long n_results_ = 0;
};

// For the analysis (trial_records.cpp): every trial of a campaign database (opened read-only). fields = the numeric
// scalars of the result's "micro_final" object, and of "micro_initial" with suffix "_initial".
std::vector<analysis::TrialRecord> load_trial_records(const std::string& db_path);
// The same from a store already open (db_path names it in errors).
std::vector<analysis::TrialRecord> load_trial_records(Store& store, const std::string& db_path);

}  // namespace ys::campaign
