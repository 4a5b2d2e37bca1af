#include "yieldscale/campaign/runner_lease.hpp"

#include <cerrno>
#include <chrono>

#include <signal.h>
#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/campaign/sqlite_db.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

bool process_exists(long long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

RunnerLease::RunnerLease(const std::string& db_path)
    : db_(std::make_unique<Db>(db_path, Db::Mode::read_write)),
      host_(host_name()),
      pid_(static_cast<long long>(getpid())) {
  {
    Transaction tx(*db_);  // BEGIN IMMEDIATE: two runners claiming at once are serialised
    Stmt q(*db_, "SELECT host, pid, started_at, renewed_at FROM runners WHERE id = 1");
    if (q.step()) {
      const std::string host = q.column_text(0);
      const long long pid = q.column_int(1);
      const double age = unix_now() - q.column_double(3);
      const bool here = host == host_;
      const bool alive = here ? process_exists(pid) && pid != pid_ : age < kExpireS;
      if (alive)
        throw io::ConfigError(fmt::format(
            "{}: another `campaign run` is writing this database (host {}, pid {}, lease renewed "
            "{:.0f} s ago); one runner per database: wait for it, or stop it{}",
            db_path, host, pid, age,
            here ? ""
                 : fmt::format(" (its lease expires {:.0f} s after its last renewal if it "
                               "was killed)",
                               kExpireS)));
    }
    Stmt(*db_,
         "INSERT OR REPLACE INTO runners(id, host, pid, started_at, renewed_at) "
         "VALUES (1, ?, ?, ?, ?)")
        .bind(1, host_)
        .bind(2, pid_)
        .bind(3, unix_now())
        .bind(4, unix_now())
        .run();
    tx.commit();
  }
  renewer_ = std::thread([this] { renew_loop(); });
}

void RunnerLease::renew_loop() {
  std::unique_lock lock(mu_);
  while (!cv_.wait_for(lock, std::chrono::duration<double>(kRenewS), [this] { return stop_; })) {
    try {
      Stmt(*db_, "UPDATE runners SET renewed_at = ? WHERE id = 1 AND host = ? AND pid = ?")
          .bind(1, unix_now())
          .bind(2, host_)
          .bind(3, pid_)
          .run();
    } catch (const std::exception&) {
      // Busy beyond the 30 s timeout: try again at the next renewal (the lease lasts 120 s).
    }
  }
}

RunnerLease::~RunnerLease() {
  {
    const std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (renewer_.joinable()) renewer_.join();
  try {
    Stmt(*db_, "DELETE FROM runners WHERE id = 1 AND host = ? AND pid = ?")
        .bind(1, host_)
        .bind(2, pid_)
        .run();
  } catch (const std::exception&) {
    // The row then expires like a killed runner's.
  }
}

}  // namespace ys::campaign
