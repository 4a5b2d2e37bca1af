// One `campaign run` at a time per database: the runner holds a lease (table `runners`, one row:
// host, pid, renewed_at) that a background thread renews every 20 s on its own connection.
// A second runner is refused with exit 2, naming the holder. A lease whose holder is gone is
// taken over: at once when the holder ran on this host and its process no longer exists
// (kill -9, then rerun), otherwise once it is 120 s old (a killed job on another node of a
// cluster). docs/campaigns.md "Several runners".
#pragma once
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace ys::campaign {

class Db;

class RunnerLease {
 public:
  static constexpr double kExpireS = 120.0;
  static constexpr double kRenewS = 20.0;

  // Claims the lease of the database at db_path or throws io::ConfigError naming the holder.
  explicit RunnerLease(const std::string& db_path);
  ~RunnerLease();  // stops renewing and gives the lease back
  RunnerLease(const RunnerLease&) = delete;
  RunnerLease& operator=(const RunnerLease&) = delete;

 private:
  void renew_loop();
  std::unique_ptr<Db> db_;
  std::string host_;
  long long pid_ = 0;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread renewer_;
};

}  // namespace ys::campaign
