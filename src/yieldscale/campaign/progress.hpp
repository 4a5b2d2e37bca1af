// The progress line of `campaign run` on stderr: trials done/total, censored and failed so far,
// trials per minute (this run), estimated time left. With a cost function (set_cost; the
// campaign's cost model, campaign/cost_model.hpp) the time left is the elapsed time scaled by
// the predicted cost still to run over the predicted cost of what ran, so a run whose trials
// differ a thousandfold in cost (L, Sigma above Sigma_c) is not estimated as if all cost alike. On a terminal it rewrites one line (at most
// 4 times a second); otherwise (logs, batch jobs) it prints a line every 30 s.
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace ys::campaign {

class ProgressMeter {
 public:
  // done_before: trials stored before this run; total: trials of the whole grid.
  ProgressMeter(long done_before, long total, bool enabled);
  void add(const std::string& status);  // one trial finished ("ms" | "censored" | "failed")
  // One trial finished, given its result JSON (status, params.L, params.sigma for the cost).
  void add(const nlohmann::json& result);
  // cost(L, sigma): predicted seconds of one trial; pending: the predicted seconds of the run.
  void set_cost(std::function<double(int, double)> cost, double pending);
  void finish();  // final line

  long ran() const { return ran_; }
  double elapsed_s() const;

 private:
  void print(bool final);
  using clock = std::chrono::steady_clock;
  long done_before_, total_, ran_ = 0, censored_ = 0, failed_ = 0;
  std::function<double(int, double)> cost_;
  double pending_cost_ = 0.0, done_cost_ = 0.0;
  bool enabled_, tty_;
  clock::time_point start_ = clock::now(), last_print_{};
};

}  // namespace ys::campaign
