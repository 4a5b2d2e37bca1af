#include "yieldscale/campaign/store.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <sqlite3.h>
#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/campaign/packing_blob.hpp"
#include "yieldscale/campaign/runner_lease.hpp"
#include "yieldscale/campaign/sqlite_db.hpp"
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

void Store::require_creatable(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string d = dir.empty() ? "." : dir;
  std::error_code ec;
  if (!std::filesystem::is_directory(d, ec))
    throw ConfigError(fmt::format(
        "{}: cannot create the campaign database: the directory '{}' does not exist", path, d));
  if (::access(d.c_str(), W_OK) != 0)
    throw ConfigError(fmt::format(
        "{}: cannot create the campaign database: the directory '{}' is not writable (no write "
        "permission, or a read-only file system); set key 'db' to a path on a writable one",
        path, d));
}

Store::Store(std::unique_ptr<Db> db) : db_(std::move(db)) {}

Store::~Store() {
  lease_.reset();
  if (writable_) {
    // Leave no large WAL behind (a full disk needs the space): merge it into the database and
    // truncate it. Best effort: a reader holding a snapshot only delays it.
    try {
      db_->exec("PRAGMA wal_checkpoint(TRUNCATE);");
    } catch (const std::exception&) {
    }
  }
}

void Store::checkpoint_wal() {
  if (!writable_) return;
  try {
    db_->exec("PRAGMA wal_checkpoint(TRUNCATE);");
  } catch (const std::exception&) {
    // busy (a reader's snapshot) or a full disk: the autocheckpoint tries again later
  }
}

void Store::claim_runner_lease() { lease_ = std::make_unique<RunnerLease>(db_->path()); }

namespace {

// The tables and columns every reader uses (kSchema); a store without one is damaged or foreign.
const std::pair<const char*, std::vector<const char*>> kNeeded[] = {
    {"trials",
     {"L", "sigma", "trial", "dim", "status", "reason", "gamma_ms", "censored", "wall_s",
      "result"}},
    {"packings", {"L", "trial", "dim", "n_grains", "data", "prep"}}};

std::string missing_schema(Db& db) {
  for (const auto& [table, columns] : kNeeded) {
    std::vector<std::string> have;
    Stmt q(db, std::string("PRAGMA table_info(") + table + ")");
    while (q.step()) have.push_back(q.column_text(1));
    if (have.empty()) return fmt::format("table '{}'", table);
    for (const char* c : columns)
      if (std::find(have.begin(), have.end(), c) == have.end())
        return fmt::format("column '{}' of table '{}'", c, table);
  }
  return {};
}

bool directory_writable(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return ::access(dir.empty() ? "." : dir.c_str(), W_OK) == 0;
}

long long file_size_or_zero(const std::string& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<long long>(n);
}

}  // namespace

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
  auto read_meta = [&] {
    format.clear();
    schema.clear();
    sqlite_error.clear();
    try {
      Stmt q(*db, "SELECT key, value FROM meta WHERE key IN ('format', 'schema_version')");
      while (q.step()) (q.column_text(0) == "format" ? format : schema) = q.column_text(1);
    } catch (const std::runtime_error& e) {
      format.clear();  // not a database, or no meta table
      sqlite_error = e.what();
    }
  };
  read_meta();
  if (format != kFormatName && read_only &&
      sqlite_error.find("unable to open") != std::string::npos && !directory_writable(path)) {
    // A WAL database in a directory nobody may write (a read-only file system, an archive, a
    // snapshot): SQLite cannot make its -shm file. With no -wal content to merge the file alone
    // is the whole database, which opens as immutable (docs/campaigns.md "Read-only stores").
    if (file_size_or_zero(path + "-wal") > 0)
      throw ConfigError(fmt::format(
          "{}: cannot read the campaign database: it has a write-ahead log ({}-wal) that was "
          "never merged (its last run was killed) and the directory is read-only, so SQLite "
          "cannot open it; copy {} and {}-wal to a writable directory and read the copy",
          path, path, path, path));
    try {
      db = std::make_unique<Db>(path, Db::Mode::read_only_immutable);
    } catch (const std::runtime_error& e) {
      throw ConfigError(e.what());
    }
    read_meta();
  }
  if (format != kFormatName) {
    if (sqlite_error.find("unable to open") != std::string::npos)
      throw ConfigError(
          fmt::format("{}: cannot open the campaign database ({})", path, sqlite_error));
    throw ConfigError(fmt::format("{}: not a yieldscale campaign database", path));
  }
  if (schema != std::to_string(kSchemaVersion))
    throw ConfigError(
        fmt::format("{}: campaign database schema version {}, this yieldscale "
                    "reads version {} only",
                    path, schema, kSchemaVersion));
  std::string missing;
  try {
    missing = missing_schema(*db);
  } catch (const std::runtime_error& e) {
    missing = e.what();
  }
  if (!missing.empty())
    throw ConfigError(fmt::format(
        "{}: the campaign database lacks {} (damaged, or changed by hand); restore it from a "
        "copy or rebuild it from a dump with `campaign import`",
        path, missing));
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
    // The WAL is merged every ~32 pages (default 1000, about 4 MB, which alone filled a small
    // disk) and truncated to 256 kB at most after a merge; what a killed run left is merged now.
    try {
      db->exec(
          "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; "
          "PRAGMA wal_autocheckpoint = 32; PRAGMA journal_size_limit = 262144;");
      db->exec(kWriterTables);
    } catch (const std::runtime_error& e) {
      throw ConfigError(fmt::format("{}: cannot write the campaign database: {}", path, e.what()));
    }
    try {
      db->exec("PRAGMA wal_checkpoint(TRUNCATE);");
    } catch (const std::runtime_error&) {
      // a reader's snapshot: merged later
    }
  }
  auto store = std::unique_ptr<Store>(new Store(std::move(db)));
  store->writable_ = !read_only;
  return store;
}

std::unique_ptr<Store> Store::create(const std::string& path, const nlohmann::json& config,
                                     const std::string& name) {
  // Built beside the target and linked into place: a kill during creation leaves no half-made
  // database that a rerun would refuse.
  require_creatable(path);
  const std::string tmp = fmt::format("{}.creating-{}", path, getpid());
  std::error_code ec;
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
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(tmp + suffix, ec);
    throw ConfigError(fmt::format("{}: cannot create the campaign database: {}", path, e.what()));
  }
  // link(), unlike rename(), never replaces a database another run created meanwhile.
  const bool linked = ::link(tmp.c_str(), path.c_str()) == 0;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(tmp + suffix, ec);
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

std::optional<protocol::Packing> Store::load_packing(int L, int trial) {
  std::string why;
  {
    Stmt q(*db_, "SELECT data, prep, dim, n_grains FROM packings WHERE L = ? AND trial = ?");
    q.bind(1, static_cast<long long>(L)).bind(2, static_cast<long long>(trial));
    if (!q.step()) return std::nullopt;
    try {
      protocol::Packing k =
          decode_packing(q.column_blob(0), nlohmann::json::parse(q.column_text(1)));
      bool finite = true;
      for (double x : k.pos) finite = finite && std::isfinite(x);
      for (double d : k.diameter) finite = finite && std::isfinite(d) && d > 0.0;
      if (k.L != L || k.dim != q.column_int(2) ||
          static_cast<long long>(k.n_grains()) != q.column_int(3))
        why = fmt::format("it holds L {}, dim {}, {} grains where the row says L {}, dim {}, {}",
                          k.L, k.dim, k.n_grains(), L, q.column_int(2), q.column_int(3));
      else if (!finite) why = "a position or diameter is not finite";
      else return k;
    } catch (const std::exception& e) {  // a truncated or foreign blob, a damaged prep JSON
      why = e.what();
    }
  }
  // A packing is a deterministic cache of (seed, dim, L, trial): a damaged one is prepared again,
  // bitwise the same as the one that was lost (docs/campaigns.md "Damaged packings").
  std::cerr << fmt::format(
      "note: {}: the stored packing of (L {}, trial {}) is damaged ({}); it is discarded and "
      "prepared again\n",
      db_->path(), L, trial, why);
  if (writable_) {
    Transaction tx(*db_);
    Stmt(*db_, "DELETE FROM packings WHERE L = ? AND trial = ?")
        .bind(1, static_cast<long long>(L))
        .bind(2, static_cast<long long>(trial))
        .run();
    tx.commit();
  }
  return std::nullopt;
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

namespace {

std::optional<double> opt_num(const nlohmann::json& j) {
  const double x = num(j);
  return std::isnan(x) ? std::nullopt : std::optional<double>(x);
}

// A REAL column (NaN: NULL, as SQLite stores a NaN anyway).
double real_or_nan(const std::optional<double>& x) { return x ? *x : std::nan(""); }
std::optional<double> real_column(const Stmt& q, int c) {
  return q.is_null(c) ? std::nullopt : std::optional<double>(q.column_double(c));
}
std::optional<long long> int_column(const Stmt& q, int c) {
  return q.is_null(c) ? std::nullopt : std::optional<long long>(q.column_int(c));
}

}  // namespace

TrialRow trial_row(const protocol::TrialResult& r) {
  auto real = [](double x) { return std::isnan(x) ? std::nullopt : std::optional<double>(x); };
  TrialRow row;
  row.key = {r.params.L, r.params.sigma, r.params.trial};
  row.dim = r.params.dim;
  row.status = protocol::to_string(r.outcome);
  row.reason = r.reason;
  row.gamma_ms = real(r.strain_ms);
  row.censored = r.censored();
  row.y_initial = real(r.y_initial);
  row.y_final = real(r.y_final);
  row.plate_dx = real(r.plate_dx);
  row.prep_steps = r.prep.steps;
  row.shear_steps = r.shear.steps;
  row.prep_time = real(r.prep.time);
  row.shear_time = real(r.shear.time);
  row.grain_residual = real(r.max_grain_force());
  row.plate_residual = real(r.max_plate_force());
  row.prep_wall_s = real(r.prep.wall_s);
  row.shear_wall_s = real(r.shear.wall_s);
  row.wall_s = real(r.wall_s);
  row.result = protocol::to_json(r).dump();
  return row;
}

TrialRow trial_row(const nlohmann::json& r) {
  const auto& par = r.at("params");
  const auto& prep = r.at("prepare");
  const auto& sh = r.at("shear");
  TrialRow row;
  row.key = {par.at("L").get<int>(), par.at("sigma").get<double>(), par.at("trial").get<int>()};
  row.dim = par.at("dim").get<int>();
  row.status = r.at("status").get<std::string>();
  row.reason = r.at("reason").get<std::string>();
  row.gamma_ms = opt_num(protocol::strain_ms_of(r));  // gamma_ms or delta_ms
  row.censored = r.at("censored").get<bool>();
  row.y_initial = opt_num(r.value("y_initial", nlohmann::json()));
  row.y_final = opt_num(r.value("y_final", nlohmann::json()));
  row.plate_dx = opt_num(r.value("plate_dx", nlohmann::json()));
  row.prep_steps = prep.at("steps").get<long long>();
  row.shear_steps = sh.at("steps").get<long long>();
  row.prep_time = opt_num(prep.value("time", nlohmann::json()));
  row.shear_time = opt_num(sh.value("time", nlohmann::json()));
  row.grain_residual = opt_num(r.value("max_grain_force", nlohmann::json()));
  row.plate_residual = opt_num(r.value("max_plate_force", nlohmann::json()));
  row.prep_wall_s = opt_num(prep.value("wall_s", nlohmann::json()));
  row.shear_wall_s = opt_num(sh.value("wall_s", nlohmann::json()));
  row.wall_s = opt_num(r.value("wall_s", nlohmann::json()));
  row.result = r.dump();
  return row;
}

void Store::insert(const TrialRow& r) {
  auto integer = [](const std::optional<long long>& v) { return v ? *v : 0LL; };
  // OR IGNORE: a row already there came from the same deterministic trial (a concurrent run).
  Stmt ins(*db_,
           "INSERT OR IGNORE INTO trials(L, sigma, trial, dim, status, reason, gamma_ms, censored, "
           "y_initial, y_final, plate_dx, prep_steps, shear_steps, prep_time, shear_time, "
           "grain_residual, plate_residual, prep_wall_s, shear_wall_s, wall_s, result, "
           "finished_at) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  ins.bind(1, static_cast<long long>(r.key.L))
      .bind(2, r.key.sigma)
      .bind(3, static_cast<long long>(r.key.trial))
      .bind(4, static_cast<long long>(r.dim))
      .bind(5, r.status)
      .bind(6, r.reason)
      .bind(7, real_or_nan(r.gamma_ms))
      .bind(8, static_cast<long long>(r.censored))
      .bind(9, real_or_nan(r.y_initial))
      .bind(10, real_or_nan(r.y_final))
      .bind(11, real_or_nan(r.plate_dx))
      .bind(12, integer(r.prep_steps))
      .bind(13, integer(r.shear_steps))
      .bind(14, real_or_nan(r.prep_time))
      .bind(15, real_or_nan(r.shear_time))
      .bind(16, real_or_nan(r.grain_residual))
      .bind(17, real_or_nan(r.plate_residual))
      .bind(18, real_or_nan(r.prep_wall_s))
      .bind(19, real_or_nan(r.shear_wall_s))
      .bind(20, real_or_nan(r.wall_s))
      .bind(21, r.result)
      .bind(22, unix_now())
      .run();
  Stmt(*db_, "DELETE FROM checkpoints WHERE L = ? AND trial = ? AND stage = 'shear' AND sigma = ?")
      .bind(1, static_cast<long long>(r.key.L))
      .bind(2, static_cast<long long>(r.key.trial))
      .bind(3, r.key.sigma)
      .run();
}

void Store::put(const protocol::TrialResult& result) { put(trial_row(result)); }

void Store::put(const TrialRow& row) {
  WriteTimer timer{write_s_};
  Transaction tx(*db_);
  insert(row);
  tx.commit();
  ++n_results_;
}

void Store::put(const std::vector<TrialRow>& rows) {
  WriteTimer timer{write_s_};
  Transaction tx(*db_);
  for (const TrialRow& r : rows) insert(r);
  tx.commit();
  n_results_ += static_cast<long>(rows.size());
}

std::vector<TrialRow> Store::trials(const TrialQuery& q) const {
  std::vector<TrialRow> out;
  for_each_trial(q, [&](TrialRow&& r) { out.push_back(std::move(r)); });
  return out;
}

void Store::for_each_trial(const TrialQuery& tq, const std::function<void(TrialRow&&)>& f) const {
  std::string sql =
      "SELECT L, sigma, trial, dim, status, reason, gamma_ms, censored, y_initial, y_final, "
      "plate_dx, prep_steps, shear_steps, prep_time, shear_time, grain_residual, plate_residual, "
      "prep_wall_s, shear_wall_s, wall_s, finished_at";
  if (tq.with_result) sql += ", result";
  sql += " FROM trials";
  std::string where;
  if (tq.L) where = "L = ?";
  if (tq.finished) where += std::string(where.empty() ? "" : " AND ") + "status != 'failed'";
  if (!where.empty()) sql += " WHERE " + where;
  if (!tq.stored_order) sql += " ORDER BY L, sigma, trial";
  Stmt q(*db_, sql);
  if (tq.L) q.bind(1, static_cast<long long>(*tq.L));
  while (q.step()) {
    TrialRow r;
    r.key = {static_cast<int>(q.column_int(0)), q.column_double(1),
             static_cast<int>(q.column_int(2))};
    r.dim = static_cast<int>(q.column_int(3));
    r.status = q.column_text(4);
    r.reason = q.column_text(5);
    r.gamma_ms = real_column(q, 6);
    r.censored = q.column_int(7) != 0;
    r.y_initial = real_column(q, 8);
    r.y_final = real_column(q, 9);
    r.plate_dx = real_column(q, 10);
    r.prep_steps = int_column(q, 11);
    r.shear_steps = int_column(q, 12);
    r.prep_time = real_column(q, 13);
    r.shear_time = real_column(q, 14);
    r.grain_residual = real_column(q, 15);
    r.plate_residual = real_column(q, 16);
    r.prep_wall_s = real_column(q, 17);
    r.shear_wall_s = real_column(q, 18);
    r.wall_s = real_column(q, 19);
    r.finished_at = q.column_double(20);
    if (tq.with_result) r.result = q.column_text(21);
    f(std::move(r));
  }
}

std::vector<int> Store::sizes() const {
  std::vector<int> out;
  Stmt q(*db_, "SELECT DISTINCT L FROM trials ORDER BY L");
  while (q.step()) out.push_back(static_cast<int>(q.column_int(0)));
  return out;
}

std::vector<PointSummary> Store::point_summaries() const {
  std::vector<PointSummary> out;
  Stmt q(*db_,
         "SELECT L, sigma, COUNT(*), SUM(status = 'ms'), SUM(status = 'censored'), "
         "SUM(status = 'failed'), TOTAL(wall_s) FROM trials GROUP BY L, sigma");
  while (q.step())
    out.push_back({static_cast<int>(q.column_int(0)), q.column_double(1), q.column_int(2),
                   q.column_int(3), q.column_int(4), q.column_int(5), q.column_double(6)});
  std::sort(out.begin(), out.end(), [](const PointSummary& a, const PointSummary& b) {
    return std::pair(a.L, a.sigma) < std::pair(b.L, b.sigma);
  });
  return out;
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
