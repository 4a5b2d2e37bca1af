#include "yieldscale/campaign/store.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <sqlite3.h>
#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/campaign/packing_blob.hpp"
#include "yieldscale/campaign/runner_lease.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {
namespace {

using io::ConfigError;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS packings(
  L INTEGER NOT NULL, trial INTEGER NOT NULL, dim INTEGER NOT NULL, n_grains INTEGER NOT NULL,
  data BLOB NOT NULL, prep TEXT NOT NULL, created_at REAL NOT NULL,
  PRIMARY KEY(L, trial));
CREATE TABLE IF NOT EXISTS trials(
  L INTEGER NOT NULL, sigma REAL NOT NULL, trial INTEGER NOT NULL, dim INTEGER NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('ms', 'censored', 'failed')), reason TEXT NOT NULL,
  gamma_ms REAL, censored INTEGER NOT NULL, y_initial REAL, y_final REAL, plate_dx REAL,
  prep_steps INTEGER, shear_steps INTEGER, prep_time REAL, shear_time REAL,
  grain_residual REAL, plate_residual REAL, prep_wall_s REAL, shear_wall_s REAL, wall_s REAL,
  result TEXT NOT NULL, finished_at REAL NOT NULL,
  PRIMARY KEY(L, sigma, trial));
)sql";

// Added after schema 1 was fixed; made on every open for writing.
constexpr const char* kWriterTables = R"sql(
CREATE TABLE IF NOT EXISTS checkpoints(
  L INTEGER NOT NULL, trial INTEGER NOT NULL,
  stage TEXT NOT NULL CHECK(stage IN ('prepare', 'shear')), sigma REAL NOT NULL,
  steps INTEGER NOT NULL, data BLOB NOT NULL, saved_at REAL NOT NULL,
  PRIMARY KEY(L, trial, stage, sigma));
CREATE TABLE IF NOT EXISTS runners(
  id INTEGER PRIMARY KEY CHECK(id = 1), host TEXT NOT NULL, pid INTEGER NOT NULL,
  started_at REAL NOT NULL, renewed_at REAL NOT NULL);
)sql";

// A checkpoint's row key: the preparation is (stage 'prepare', sigma 0).
std::pair<std::string, double> checkpoint_key(double sigma) {
  return std::isnan(sigma) ? std::pair<std::string, double>{"prepare", 0.0}
                           : std::pair<std::string, double>{"shear", sigma};
}

// PRAGMA quick_check: "ok", or up to `limit` lines naming the damage. O(N) in the file, no
// index cross-checks (docs/campaigns.md has its cost).
std::string quick_check(Db& db, const std::string& path) {
  std::string report;
  try {
    Stmt q(db, "PRAGMA quick_check(5)");
    while (q.step()) {
      const std::string line = q.column_text(0);
      if (line == "ok") continue;
      report += (report.empty() ? "" : "; ") + line;
    }
  } catch (const std::runtime_error& e) {
    report = e.what();
  }
  if (!report.empty() && report.size() > 300) report = report.substr(0, 300) + "...";
  (void)path;
  return report;
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

double num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

struct WriteTimer {
  double& total;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~WriteTimer() {
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

}  // namespace

void Store::require_writable(const std::string& path, bool known_read_only) {
  // Writing needs the file and its directory (SQLite puts -wal and -shm files beside it).
  const std::string dir = std::filesystem::path(path).parent_path().string();
  if (known_read_only || ::access(path.c_str(), W_OK) != 0 ||
      ::access(dir.empty() ? "." : dir.c_str(), W_OK) != 0)
    throw ConfigError(fmt::format(
        "{}: the campaign database is read-only (no write permission on the file or its "
        "directory, or a read-only file system); `campaign status`/`export`/`analyze` can read it",
        path));
}

Store::Store(std::unique_ptr<Db> db) : db_(std::move(db)) {}
Store::~Store() = default;

void Store::claim_runner_lease() { lease_ = std::make_unique<RunnerLease>(db_->path()); }

std::unique_ptr<Store> Store::open(const std::string& path, bool read_only) {
  if (std::filesystem::is_directory(path))
    throw ConfigError(fmt::format("{}: is a directory, not a campaign database file", path));
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(fmt::format("{}: no such campaign database", path));
  std::unique_ptr<Db> db;
  try {
    db = std::make_unique<Db>(path, read_only ? Db::Mode::read_only : Db::Mode::read_write);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  if (!read_only) {
    require_writable(path, sqlite3_db_readonly(db->handle(), "main") == 1);
  }
  std::string format, schema, sqlite_error;
  try {
    Stmt q(*db, "SELECT key, value FROM meta WHERE key IN ('format', 'schema_version')");
    while (q.step()) (q.column_text(0) == "format" ? format : schema) = q.column_text(1);
  } catch (const std::runtime_error& e) {
    format.clear();  // not a database, or no meta table
    sqlite_error = e.what();
  }
  if (format != kFormatName) {
    // A WAL database in a directory this user cannot write cannot be opened (no -shm file).
    if (sqlite_error.find("unable to open") != std::string::npos)
      throw ConfigError(
          fmt::format("{}: cannot open the campaign database ({}; a database in WAL "
                      "mode needs a writable directory for its -shm file)",
                      path, sqlite_error));
    throw ConfigError(fmt::format("{}: not a yieldscale campaign database", path));
  }
  if (schema != std::to_string(kSchemaVersion))
    throw ConfigError(
        fmt::format("{}: campaign database schema version {}, this yieldscale "
                    "reads version {} only",
                    path, schema, kSchemaVersion));
  if (!read_only) {
    const std::string damage = quick_check(*db, path);
    if (!damage.empty())
      throw ConfigError(fmt::format(
          "{}: the campaign database is damaged (SQLite quick_check: {}); nothing was written. "
          "Restore it from a copy, or rescue the readable rows with `campaign export` and start "
          "a new database",
          path, damage));
    // WAL: readers (status, analysis) never block the writer. synchronous = NORMAL: a commit
    // survives kill -9 (the WAL is in the OS cache); only an OS crash may lose the last ones.
    try {
      db->exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
      db->exec(kWriterTables);
    } catch (const std::runtime_error& e) {
      throw ConfigError(fmt::format("{}: cannot write the campaign database: {}", path, e.what()));
    }
  }
  return std::unique_ptr<Store>(new Store(std::move(db)));
}

std::unique_ptr<Store> Store::create(const std::string& path, const nlohmann::json& config,
                                     const std::string& name) {
  // Built beside the target and linked into place: a kill during creation leaves no half-made
  // database that a rerun would refuse.
  const std::string tmp = fmt::format("{}.creating-{}", path, getpid());
  try {
    Db db(tmp, Db::Mode::create);
    db.exec("PRAGMA journal_mode = WAL;");
    Transaction tx(db);
    db.exec(kSchema);
    Stmt ins(db, "INSERT INTO meta(key, value) VALUES (?, ?)");
    const std::pair<std::string, std::string> rows[] = {
        {"format", kFormatName},
        {"schema_version", std::to_string(kSchemaVersion)},
        {"code_version", protocol::version_string()},
        {"name", name},
        {"config", config.dump()},
        {"created_at", fmt::format("{:.3f}", unix_now())}};
    for (const auto& [k, v] : rows) ins.bind(1, k).bind(2, v).run();
    tx.commit();
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(tmp);
    throw ConfigError(fmt::format("cannot create the campaign database: {}", e.what()));
  }
  // link(), unlike rename(), never replaces a database another run created meanwhile.
  const bool linked = ::link(tmp.c_str(), path.c_str()) == 0;
  std::filesystem::remove(tmp);
  if (!linked)
    throw ConfigError(
        fmt::format("{}: cannot create the campaign database (created by another "
                    "run meanwhile? run again)",
                    path));
  return open(path, false);
}

std::string Store::meta(const std::string& key) const {
  Stmt q(*db_, "SELECT value FROM meta WHERE key = ?");
  q.bind(1, key);
  return q.step() ? q.column_text(0) : std::string();
}

void Store::set_meta(const std::string& key, const std::string& value) {
  Transaction tx(*db_);
  Stmt(*db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)")
      .bind(1, key)
      .bind(2, value)
      .run();
  tx.commit();
}

std::set<TrialKey> Store::done_trials() const {
  std::set<TrialKey> done;
  Stmt q(*db_, "SELECT L, sigma, trial FROM trials");
  while (q.step())
    done.insert(
        {static_cast<int>(q.column_int(0)), q.column_double(1), static_cast<int>(q.column_int(2))});
  return done;
}

std::set<std::pair<int, int>> Store::stored_packings() const {
  std::set<std::pair<int, int>> s;
  Stmt q(*db_, "SELECT L, trial FROM packings");
  while (q.step()) s.insert({static_cast<int>(q.column_int(0)), static_cast<int>(q.column_int(1))});
  return s;
}

std::optional<protocol::Packing> Store::load_packing(int L, int trial) const {
  Stmt q(*db_, "SELECT data, prep FROM packings WHERE L = ? AND trial = ?");
  q.bind(1, static_cast<long long>(L)).bind(2, static_cast<long long>(trial));
  if (!q.step()) return std::nullopt;
  return decode_packing(q.column_blob(0), nlohmann::json::parse(q.column_text(1)));
}

void Store::put_packing(int L, int trial, const std::vector<std::uint8_t>& blob,
                        const nlohmann::json& prep) {
  WriteTimer timer{write_s_};
  const protocol::Packing k = decode_packing(blob, prep);  // refuse to store a bad blob
  Transaction tx(*db_);
  Stmt(*db_,
       "INSERT OR IGNORE INTO packings(L, trial, dim, n_grains, data, prep, created_at) "
       "VALUES (?, ?, ?, ?, ?, ?, ?)")
      .bind(1, static_cast<long long>(L))
      .bind(2, static_cast<long long>(trial))
      .bind(3, static_cast<long long>(k.dim))
      .bind(4, static_cast<long long>(k.n_grains()))
      .bind_blob(5, blob)
      .bind(6, prep.dump())
      .bind(7, unix_now())
      .run();
  Stmt(*db_, "DELETE FROM checkpoints WHERE L = ? AND trial = ? AND stage = 'prepare'")
      .bind(1, static_cast<long long>(L))
      .bind(2, static_cast<long long>(trial))
      .run();
  tx.commit();
}

void Store::put_result(const nlohmann::json& r) {
  WriteTimer timer{write_s_};
  const auto& par = r.at("params");
  const auto& prep = r.at("prepare");
  const auto& sh = r.at("shear");
  Transaction tx(*db_);
  // OR IGNORE: a row already there came from the same deterministic trial (a concurrent run).
  Stmt(*db_,
       "INSERT OR IGNORE INTO trials(L, sigma, trial, dim, status, reason, gamma_ms, censored, "
       "y_initial, y_final, plate_dx, prep_steps, shear_steps, prep_time, shear_time, "
       "grain_residual, plate_residual, prep_wall_s, shear_wall_s, wall_s, result, finished_at) "
       "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)")
      .bind(1, par.at("L").get<long long>())
      .bind(2, par.at("sigma").get<double>())
      .bind(3, par.at("trial").get<long long>())
      .bind(4, par.at("dim").get<long long>())
      .bind(5, r.at("status").get<std::string>())
      .bind(6, r.at("reason").get<std::string>())
      .bind(7, num(protocol::strain_ms_of(r)))  // gamma_ms or delta_ms
      .bind(8, static_cast<long long>(r.at("censored").get<bool>()))
      .bind(9, num(r.at("y_initial")))
      .bind(10, num(r.at("y_final")))
      .bind(11, num(r.at("plate_dx")))
      .bind(12, prep.at("steps").get<long long>())
      .bind(13, sh.at("steps").get<long long>())
      .bind(14, num(prep.at("time")))
      .bind(15, num(sh.at("time")))
      .bind(16, num(r.at("max_grain_force")))
      .bind(17, num(r.at("max_plate_force")))
      .bind(18, num(prep.at("wall_s")))
      .bind(19, num(sh.at("wall_s")))
      .bind(20, num(r.at("wall_s")))
      .bind(21, r.dump())
      .bind(22, unix_now())
      .run();
  Stmt(*db_, "DELETE FROM checkpoints WHERE L = ? AND trial = ? AND stage = 'shear' AND sigma = ?")
      .bind(1, par.at("L").get<long long>())
      .bind(2, par.at("trial").get<long long>())
      .bind(3, par.at("sigma").get<double>())
      .run();
  tx.commit();
  ++n_results_;
}

void Store::put_checkpoint(int L, double sigma, int trial, const protocol::Checkpoint& c) {
  WriteTimer timer{checkpoint_s_};
  const auto [stage, s] = checkpoint_key(sigma);
  const auto blob = protocol::encode_checkpoint(c);
  Transaction tx(*db_);
  Stmt(*db_,
       "INSERT OR REPLACE INTO checkpoints(L, trial, stage, sigma, steps, data, saved_at) "
       "VALUES (?, ?, ?, ?, ?, ?, ?)")
      .bind(1, static_cast<long long>(L))
      .bind(2, static_cast<long long>(trial))
      .bind(3, stage)
      .bind(4, s)
      .bind(5, static_cast<long long>(c.steps))
      .bind_blob(6, blob)
      .bind(7, unix_now())
      .run();
  tx.commit();
}

std::optional<protocol::Checkpoint> Store::load_checkpoint(int L, double sigma, int trial) const {
  const auto [stage, s] = checkpoint_key(sigma);
  std::optional<protocol::Checkpoint> c;
  try {
    Stmt q(*db_,
           "SELECT data FROM checkpoints WHERE L = ? AND trial = ? AND stage = ? AND sigma = ?");
    q.bind(1, static_cast<long long>(L))
        .bind(2, static_cast<long long>(trial))
        .bind(3, stage)
        .bind(4, s);
    if (q.step()) c = protocol::decode_checkpoint(q.column_blob(0));
  } catch (const std::runtime_error&) {
    return std::nullopt;  // no table (read-only store of an earlier build) or a foreign blob
  }
  if (c && (c->stage != stage || c->code_version != protocol::version_string()))
    return std::nullopt;
  return c;
}

long Store::checkpoint_count() const {
  try {
    Stmt q(*db_, "SELECT COUNT(*) FROM checkpoints");
    return q.step() ? static_cast<long>(q.column_int(0)) : 0;
  } catch (const std::runtime_error&) {
    return 0;
  }
}

}  // namespace ys::campaign
