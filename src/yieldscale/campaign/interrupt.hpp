// SIGINT (Ctrl-C) and SIGTERM (scancel, kill) during a long command. Every store write is one
// SQLite transaction, so what is stored survives any kill; what is lost is the work in flight.
// While an InterruptExit lives, the two signals are blocked in the thread that made it and in
// every thread started after it (make it before any thread), and a watcher thread waits for
// them: on one it takes `lock` (if given: then no store write is half done and the count is
// exact), prints the blank line a terminal's status line needs and message(signal name) on
// stderr, and ends the process with exit status 128 + signal (130 for SIGINT, 143 for SIGTERM)
// without waiting for the trials in flight (no destructors run: the store's runner lease is
// released by the pid check of the next run on this host, campaign/runner_lease.hpp).
#pragma once
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <signal.h>

namespace ys::campaign {

class InterruptExit {
 public:
  explicit InterruptExit(std::function<std::string(const char* signal_name)> message,
                         std::mutex* lock = nullptr);
  ~InterruptExit();  // a signal that came meanwhile is handled here; then the mask is restored
  InterruptExit(const InterruptExit&) = delete;
  InterruptExit& operator=(const InterruptExit&) = delete;
  // Takes effect for the next signal (e.g. once the store's mutex exists).
  void set_lock(std::mutex* lock) { lock_ = lock; }

 private:
  [[noreturn]] void exit_on(int sig);
  std::function<std::string(const char*)> message_;
  std::atomic<std::mutex*> lock_;
  std::atomic<bool> stop_{false};
  sigset_t set_{}, old_{};
  std::thread watcher_;
};

}  // namespace ys::campaign
