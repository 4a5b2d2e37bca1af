#include "yieldscale/analysis/stats/pooled_flow.hpp"

#include <algorithm>
#include <cmath>

namespace ys::analysis {

std::optional<PooledProfile> pool_profiles(const std::vector<const FlowSample*>& samples) {
  std::size_t bands = 0;
  for (const FlowSample* s : samples) bands = std::max(bands, s->disp.size());
  if (bands == 0) return std::nullopt;
  PooledProfile p;
  std::vector<double> sum(bands, 0.0);
  for (const FlowSample* s : samples) {
    if (s->disp.size() != bands || !std::isfinite(s->plate_dx)) continue;
    for (std::size_t b = 0; b < bands; ++b)
      if (std::isfinite(s->disp[b])) sum[b] += s->disp[b];
    p.plate_dx += s->plate_dx;
    ++p.n;
  }
  if (p.n == 0 || p.plate_dx == 0.0) return std::nullopt;
  const double nb = static_cast<double>(bands);
  double sy = 0, su = 0, syy = 0, syu = 0;
  for (std::size_t b = 0; b < bands; ++b) {
    const double y = (static_cast<double>(b) + 0.5) / nb, u = sum[b] / p.plate_dx;
    p.y.push_back(y);
    p.u.push_back(u);
    sy += y, su += u, syy += y * y, syu += y * u;
  }
  const double c1 = (nb * syu - sy * su) / (nb * syy - sy * sy), c0 = (su - c1 * sy) / nb;
  const std::size_t n = bands - 1;
  p.wall_slip = bands > 1 ? p.u[0] - 0.5 * (p.u[1] - p.u[0]) : c0;
  p.plate_slip = bands > 1 ? 1.0 - (p.u[n] + 0.5 * (p.u[n] - p.u[n - 1])) : 1.0 - c0 - c1;
  for (std::size_t b = 0; b < bands; ++b) {
    p.nonlinearity = std::max(p.nonlinearity, std::abs(p.u[b] - c0 - c1 * p.y[b]));
    p.deviation = std::max(p.deviation, std::abs(p.u[b] - p.y[b]));
  }
  return p;
}

bool read_flow_sample(const nlohmann::json& j, FlowSample& out) {
  if (!j.is_object() || !j.contains("disp") || !j["disp"].is_array()) return false;
  out.disp.clear();
  for (const auto& v : j["disp"])
    out.disp.push_back(v.is_number() ? v.get<double>() : std::nan(""));
  out.plate_dx = j.value("plate_dx", 0.0);
  return true;
}

}  // namespace ys::analysis
