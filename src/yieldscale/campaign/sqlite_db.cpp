#include "yieldscale/campaign/sqlite_db.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include <sqlite3.h>

namespace ys::campaign {

namespace {

// file: URI of a path (RFC 3986 percent-encoding of what a URI path may not hold).
std::string file_uri(const std::string& path, const char* query) {
  std::string abs = std::filesystem::absolute(path).string();
  std::string uri = "file:";
  for (unsigned char c : abs) {
    if (std::isalnum(c) || std::strchr("/-._~", c)) uri.push_back(static_cast<char>(c));
    else uri += fmt::format("%{:02X}", c);
  }
  return uri + "?" + query;
}

std::string full_disk_note(sqlite3* db) {
  const int code = sqlite3_extended_errcode(db) & 0xff;
  if (code == SQLITE_FULL)
    return " (the disk is full: the transaction was rolled back and every earlier one is kept; "
           "free space and run again to resume)";
  if (code == SQLITE_IOERR)
    return " (an I/O error: a full disk or a failing device; the transaction was rolled back)";
  return "";
}

}  // namespace

Db::Db(const std::string& path, Mode mode) : path_(path) {
  const int flags = mode == Mode::read_only    ? SQLITE_OPEN_READONLY
                    : mode == Mode::read_write ? SQLITE_OPEN_READWRITE
                    : mode == Mode::create     ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                               : SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
  const std::string name = mode == Mode::read_only_immutable ? file_uri(path, "immutable=1") : path;
  if (sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path + ": cannot open the database: " + msg);
  }
  // Another process (a second run, `campaign status`) may hold the write lock briefly.
  sqlite3_busy_timeout(db_, 30000);
}

Db::~Db() { sqlite3_close(db_); }

void Db::fail(const std::string& what) const {
  throw std::runtime_error(path_ + ": " + what + ": " + sqlite3_errmsg(db_) + full_disk_note(db_));
}

void Db::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error(path_ + ": " + msg + " (in: " + sql.substr(0, 60) + ")" +
                             full_disk_note(db_));
  }
}

Stmt::Stmt(const Db& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
    db.fail("cannot prepare '" + sql.substr(0, 60) + "'");
}

Stmt::~Stmt() { sqlite3_finalize(st_); }

Stmt& Stmt::bind(int i, long long v) {
  sqlite3_bind_int64(st_, i, v);
  return *this;
}
Stmt& Stmt::bind(int i, double v) {
  if (std::isnan(v)) sqlite3_bind_null(st_, i);
  else sqlite3_bind_double(st_, i, v);
  return *this;
}
Stmt& Stmt::bind(int i, const std::string& text) {
  sqlite3_bind_text(st_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  return *this;
}
Stmt& Stmt::bind_blob(int i, const std::vector<std::uint8_t>& bytes) {
  sqlite3_bind_blob(st_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  return *this;
}

bool Stmt::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail("query failed");
}
void Stmt::run() {
  while (step()) {
  }
  reset();
}
void Stmt::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

int Stmt::column_count() const { return sqlite3_column_count(st_); }
Stmt::Type Stmt::column_type(int c) const {
  switch (sqlite3_column_type(st_, c)) {
    case SQLITE_INTEGER:
      return Type::integer;
    case SQLITE_FLOAT:
      return Type::real;
    case SQLITE_TEXT:
      return Type::text;
    case SQLITE_BLOB:
      return Type::blob;
    default:
      return Type::null;
  }
}
long long Stmt::column_int(int c) const { return sqlite3_column_int64(st_, c); }
double Stmt::column_double(int c) const {
  return is_null(c) ? std::nan("") : sqlite3_column_double(st_, c);
}
std::string Stmt::column_text(int c) const {
  const auto* p = sqlite3_column_text(st_, c);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(st_, c)))
           : std::string();
}
std::vector<std::uint8_t> Stmt::column_blob(int c) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st_, c));
  return p ? std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(st_, c))
           : std::vector<std::uint8_t>();
}
std::string Stmt::column_name(int c) const { return sqlite3_column_name(st_, c); }

Transaction::Transaction(Db& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}
void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace ys::campaign
