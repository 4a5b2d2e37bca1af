#include "yieldscale/campaign/progress.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>
#include <unistd.h>

namespace ys::campaign {
namespace {

std::string duration(double s) {
  if (!(s < 1e9)) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, t / 60 % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

// Seconds between log lines: 30, or YS_PROGRESS_EVERY_S (a non-negative number) if set.
double log_every_s() {
  const char* env = std::getenv("YS_PROGRESS_EVERY_S");
  if (!env || !*env) return 30.0;
  char* end = nullptr;
  const double v = std::strtod(env, &end);
  return end && *end == '\0' && v >= 0.0 && std::isfinite(v) ? v : 30.0;
}

}  // namespace

StatusLine::StatusLine(bool enabled) : StatusLine(enabled, isatty(2) != 0) {}

StatusLine::StatusLine(bool enabled, bool tty)
    : enabled_(enabled), tty_(tty), log_every_s_(log_every_s()) {}

void StatusLine::update(const std::string& line, double fraction, bool force) {
  if (!enabled_) return;
  const auto now = clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  bool due = force || !shown_;
  if (tty_) {
    due = due || since >= 0.25;
  } else {
    // Another 5 % done, or log_every_s since the last line.
    const bool step =
        fraction >= 0.0 && std::floor(20.0 * fraction) > std::floor(20.0 * last_fraction_);
    due = due || since >= log_every_s_ || step;
  }
  if (!due || (shown_ && line == last_line_)) return;  // a log never repeats a line
  shown_ = true;
  last_line_ = line;
  last_ = now;
  if (fraction >= 0.0) last_fraction_ = fraction;
  if (tty_) {
    std::fprintf(stderr, "\r%-100s", line.c_str());
    open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void StatusLine::finish(bool clear) {
  if (!enabled_ || !tty_ || !open_) return;
  if (clear) std::fprintf(stderr, "\r%-100s\r", "");
  else std::fprintf(stderr, "\n");
  std::fflush(stderr);
  open_ = false;
}

ProgressMeter::ProgressMeter(long done_before, long total, bool enabled)
    : done_before_(done_before), total_(total), status_(enabled) {}

double ProgressMeter::elapsed_s() const {
  return std::chrono::duration<double>(clock::now() - start_).count();
}

void ProgressMeter::add(const std::string& status) {
  ++ran_;
  if (status == "censored") ++censored_;
  if (status == "failed") ++failed_;
  status_.update(line(),
                 total_ > 0 ? static_cast<double>(stored()) / static_cast<double>(total_) : -1.0);
}

void ProgressMeter::set_cost(std::function<double(int, double)> cost, double pending) {
  cost_ = std::move(cost);
  pending_cost_ = pending;
}

void ProgressMeter::add(int L, double sigma, const std::string& status) {
  if (cost_) done_cost_ += cost_(L, sigma);
  add(status);
}

void ProgressMeter::finish() {
  status_.update(line(), 1.0, true);
  status_.finish();
}

void ProgressMeter::break_line() { status_.finish(); }

std::string ProgressMeter::line() const {
  const double t = elapsed_s();
  const double per_min = t > 0.0 ? 60.0 * static_cast<double>(ran_) / t : 0.0;
  const long left = total_ - done_before_ - ran_;
  // Cost-weighted when the run has a cost model; else every trial counts the same.
  const double eta = cost_ && done_cost_ > 0.0 && pending_cost_ > done_cost_
                         ? t * (pending_cost_ - done_cost_) / done_cost_
                     : per_min > 0.0 ? 60.0 * static_cast<double>(left) / per_min
                                     : 1e300;
  return fmt::format("campaign: {}/{} trials, {} censored, {} failed, {:.1f} trials/min, {} left",
                     done_before_ + ran_, total_, censored_, failed_, per_min,
                     left > 0 ? duration(eta) : "nothing");
}

}  // namespace ys::campaign
