#include "yieldscale/campaign/progress.hpp"

#include <cstdio>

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

}  // namespace

ProgressMeter::ProgressMeter(long done_before, long total, bool enabled)
    : done_before_(done_before), total_(total), enabled_(enabled), tty_(isatty(2) != 0) {}

double ProgressMeter::elapsed_s() const {
  return std::chrono::duration<double>(clock::now() - start_).count();
}

void ProgressMeter::add(const std::string& status) {
  ++ran_;
  if (status == "censored") ++censored_;
  if (status == "failed") ++failed_;
  const auto now = clock::now();
  if (now - last_print_ >= (tty_ ? std::chrono::milliseconds(250) : std::chrono::seconds(30))) {
    last_print_ = now;
    print(false);
  }
}

void ProgressMeter::set_cost(std::function<double(int, double)> cost, double pending) {
  cost_ = std::move(cost);
  pending_cost_ = pending;
}

void ProgressMeter::add(const nlohmann::json& result) {
  if (cost_) {
    const auto& p = result.at("params");
    done_cost_ += cost_(p.at("L").get<int>(), p.at("sigma").get<double>());
  }
  add(result.at("status").get<std::string>());
}

void ProgressMeter::finish() { print(true); }

void ProgressMeter::print(bool final) {
  if (!enabled_) return;
  const double t = elapsed_s();
  const double per_min = t > 0.0 ? 60.0 * static_cast<double>(ran_) / t : 0.0;
  const long left = total_ - done_before_ - ran_;
  // Cost-weighted when the run has a cost model; else every trial counts the same.
  const double eta = cost_ && done_cost_ > 0.0 && pending_cost_ > done_cost_
                         ? t * (pending_cost_ - done_cost_) / done_cost_
                     : per_min > 0.0 ? 60.0 * static_cast<double>(left) / per_min
                                     : 1e300;
  const std::string line =
      fmt::format("campaign: {}/{} trials, {} censored, {} failed, {:.1f} trials/min, {} left",
                  done_before_ + ran_, total_, censored_, failed_, per_min,
                  left > 0 ? duration(eta) : "nothing");
  if (tty_) std::fprintf(stderr, "\r%-100s%s", line.c_str(), final ? "\n" : "");
  else std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace ys::campaign
