// The progress line of `campaign run` on stderr: trials done/total, censored and failed so far,
// trials per minute (this run), estimated time left. On a terminal it rewrites one line (at most
// 4 times a second); otherwise (logs, batch jobs) it prints a line every 30 s.
#pragma once
#include <chrono>
#include <string>

namespace ys::campaign {

class ProgressMeter {
 public:
  // done_before: trials stored before this run; total: trials of the whole grid.
  ProgressMeter(long done_before, long total, bool enabled);
  void add(const std::string& status);  // one trial finished ("ms" | "censored" | "failed")
  void finish();                        // final line

  long ran() const { return ran_; }
  double elapsed_s() const;

 private:
  void print(bool final);
  using clock = std::chrono::steady_clock;
  long done_before_, total_, ran_ = 0, censored_ = 0, failed_ = 0;
  bool enabled_, tty_;
  clock::time_point start_ = clock::now(), last_print_{};
};

}  // namespace ys::campaign
