// Progress on stderr. StatusLine is the one line every long command (trial, campaign run) keeps
// up to date: on a terminal it rewrites itself in place ('\r', at most 4 times a second);
// otherwise (a file, a pipe, a Slurm log) it prints whole newline-terminated lines, never a '\r':
// the first update at once, then at most one every `log_every_s` (30 s; the environment variable
// YS_PROGRESS_EVERY_S overrides it) or when the fraction done has passed another 5 %.
//
// ProgressMeter is the line of `campaign run`: trials done/total, censored and failed so far,
// trials per minute (this run), estimated time left. With a cost function (set_cost; the
// campaign's cost model, campaign/cost_model.hpp) the time left is the elapsed time scaled by
// the predicted cost still to run over the predicted cost of what ran, so a run whose trials
// differ a thousandfold in cost (L, Sigma above Sigma_c) is not estimated as if all cost alike.
#pragma once
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

namespace ys::campaign {

class StatusLine {
 public:
  // tty: whether stderr is a terminal (default: isatty(2)).
  explicit StatusLine(bool enabled);
  StatusLine(bool enabled, bool tty);
  // Shows line if it is due (force: always). fraction: the part done in [0, 1], negative if
  // unknown (then only the time limits the log lines).
  void update(const std::string& line, double fraction = -1.0, bool force = false);
  // Ends the line: on a terminal the last line stays (newline) or, with clear, is erased; in a
  // log nothing more is printed.
  void finish(bool clear = false);
  bool tty() const { return tty_; }
  bool enabled() const { return enabled_; }

 private:
  using clock = std::chrono::steady_clock;
  bool enabled_, tty_, shown_ = false, open_ = false;
  double log_every_s_;
  double last_fraction_ = -1.0;
  std::string last_line_;
  clock::time_point last_{};
};

class ProgressMeter {
 public:
  // done_before: trials stored before this run; total: trials of the whole grid.
  ProgressMeter(long done_before, long total, bool enabled);
  void add(const std::string& status);  // one trial finished ("ms" | "censored" | "failed")
  // One trial finished, given its (L, Sigma) for the cost and its status.
  void add(int L, double sigma, const std::string& status);
  // cost(L, sigma): predicted seconds of one trial; pending: the predicted seconds of the run.
  void set_cost(std::function<double(int, double)> cost, double pending);
  void finish();  // final line

  long ran() const { return ran_; }
  long stored() const { return done_before_ + ran_; }  // trials in the store now
  long total() const { return total_; }
  double elapsed_s() const;
  // The mutex the runner holds around every store write and add(): whoever takes it (the
  // interrupt handler, campaign/interrupt.hpp) sees stored() equal to what the store holds.
  std::mutex& store_mutex() { return store_mutex_; }
  // Ends a half-written terminal line (before another message goes to stderr).
  void break_line();

 private:
  std::string line() const;
  using clock = std::chrono::steady_clock;
  long done_before_, total_, ran_ = 0, censored_ = 0, failed_ = 0;
  std::function<double(int, double)> cost_;
  double pending_cost_ = 0.0, done_cost_ = 0.0;
  StatusLine status_;
  clock::time_point start_ = clock::now();
  std::mutex store_mutex_;
};

}  // namespace ys::campaign
