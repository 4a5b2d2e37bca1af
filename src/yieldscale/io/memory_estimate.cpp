#include "yieldscale/io/memory_estimate.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/io/key_table.hpp"

namespace ys::io {
namespace {

// /proc/meminfo's MemAvailable in bytes (0 if absent).
double mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0.0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// cgroup v2 memory.max minus memory.current (0 if unlimited or absent).
double cgroup_room() {
  std::ifstream max_in("/sys/fs/cgroup/memory.max"), cur_in("/sys/fs/cgroup/memory.current");
  std::string max_text;
  double cur = 0.0;
  if (!(max_in >> max_text) || max_text == "max") return 0.0;
  cur_in >> cur;
  try {
    const double m = std::stod(max_text);
    return m > cur ? m - cur : 1.0;
  } catch (const std::exception&) {
    return 0.0;
  }
}

}  // namespace

double estimated_trial_bytes(const Params& p) {
  const double n = static_cast<double>(p.n_grains());
  const double boundary = 2.0 * std::pow(static_cast<double>(p.L), p.dim - 1);  // wall + plate
  const double per_grain = p.dim == 2 ? 450.0 : 600.0;  // measured, +40 % (header)
  return n * per_grain + boundary * 300.0 + 32e6;
}

double available_memory_bytes() {
  const double a = mem_available(), c = cgroup_room();
  if (a > 0.0 && c > 0.0) return std::min(a, c);
  return a > 0.0 ? a : c;
}

std::string format_bytes(double b) {
  if (b >= 1e12) return fmt::format("{:.1f} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.0f} MB", b / 1e6);
  return fmt::format("{:.0f} kB", b / 1e3);
}

void check_memory(const Params& p, const std::string& where, int copies) {
  const double n =
      static_cast<double>(p.n_grains()) + 2.0 * std::pow(static_cast<double>(p.L), p.dim - 1);
  if (n >= 4294967295.0)
    throw ConfigError(fmt::format(
        "{}: key 'L' = {} in {}D gives {:.3g} particles, beyond the engine's 32-bit particle "
        "indices (allowed: fewer than 4.29e9 particles, e.g. L <= 1624 in 3D)",
        where, p.L, p.dim, n));
  const double need = estimated_trial_bytes(p) * copies;
  const double have = available_memory_bytes();
  if (have > 0.0 && need > have)
    throw ConfigError(fmt::format(
        "{}: key 'L' = {} in {}D ({:.3g} grains{}) needs about {} of memory, this machine has {} "
        "available (allowed: a smaller L{})",
        where, p.L, p.dim, static_cast<double>(p.n_grains()),
        copies > 1 ? fmt::format(", {} trials at once", copies) : "", format_bytes(need),
        format_bytes(have), copies > 1 ? " or fewer --jobs" : ""));
}

}  // namespace ys::io
