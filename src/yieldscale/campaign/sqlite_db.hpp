// A thin RAII layer over the SQLite C API: one connection (Db) and prepared statements (Stmt).
// Every SQLite error throws std::runtime_error naming the file; the store turns those that mean
// bad input (not a database, cannot create) into io::ConfigError. A full disk (SQLITE_FULL) says
// so, and that the failed transaction was rolled back.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace ys::campaign {

class Db {
 public:
  // read_only_immutable: the file is opened as a URI with immutable=1 (no -shm, no locks, the
  // -wal ignored): only for a store in a directory nobody can write, whose -wal is empty.
  enum class Mode { read_only, read_only_immutable, read_write, create };
  Db(const std::string& path, Mode mode);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(const std::string& sql);
  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Stmt {
 public:
  Stmt(const Db& db, const std::string& sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& bind(int i, long long v);
  Stmt& bind(int i, double v);  // NaN is stored as NULL (SQLite has no NaN)
  Stmt& bind(int i, const std::string& text);
  Stmt& bind_blob(int i, const std::vector<std::uint8_t>& bytes);
  bool step();  // true: a row is available
  void run();   // step to completion (statements without rows)
  void reset();

  enum class Type { integer, real, text, blob, null };
  int column_count() const;
  Type column_type(int c) const;
  bool is_null(int c) const { return column_type(c) == Type::null; }
  long long column_int(int c) const;
  double column_double(int c) const;
  std::string column_text(int c) const;
  std::vector<std::uint8_t> column_blob(int c) const;
  std::string column_name(int c) const;

 private:
  const Db& db_;
  sqlite3_stmt* st_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back if destroyed without commit() (exception unwinding).
class Transaction {
 public:
  explicit Transaction(Db& db);
  ~Transaction();
  void commit();

 private:
  Db& db_;
  bool done_ = false;
};

}  // namespace ys::campaign
