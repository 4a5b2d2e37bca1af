#include "yieldscale/analysis/fss_scan.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace ys::analysis {

namespace {

std::vector<ScalingPoint> subset(const std::vector<ScalingPoint>& pts,
                                 const std::vector<std::size_t>& idx) {
  std::vector<ScalingPoint> out;
  out.reserve(idx.size());
  for (std::size_t i : idx) out.push_back(pts[i]);
  return out;
}

ValueErr combine(const std::vector<ScanEntry>& entries, double ScalingParams::*value) {
  ValueErr r;
  double sum = 0.0, err_sum = 0.0, lo = INFINITY, hi = -INFINITY;
  int n = 0;
  for (const auto& e : entries) {
    if (!e.good) continue;
    const double v = e.fit.p.*value;
    sum += v;
    err_sum += e.fit.err.*value;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++n;
  }
  if (n == 0) return r;
  r.value = sum / n;
  r.err = 0.5 * (hi - lo) + err_sum / n;
  return r;
}

}  // namespace

std::vector<std::size_t> select_points(const std::vector<ScalingPoint>& pts, double sigma_c,
                                       double x_max, int L_min) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double X = std::abs(pts[i].sigma - sigma_c) / std::abs(sigma_c);
    if (pts[i].L >= L_min && X <= x_max * (1.0 + 1e-12)) idx.push_back(i);
  }
  return idx;
}

bool is_good(const ScalingFit& f, double good_chi2_max) {
  const double r = reduced_chi2(f.chi2, f.n_points, kScalingParams);
  return f.converged && f.dof >= 1 && std::isfinite(r) && r < good_chi2_max;
}

ScanEntry fit_configuration(const std::vector<ScalingPoint>& pts, double x_max, int L_min,
                            double sigma_c0, const ScanOptions& opt,
                            const std::optional<ScalingParams>& start) {
  ScanEntry e;
  e.x_max = x_max;
  e.L_min = L_min;
  if (!std::isfinite(sigma_c0) || sigma_c0 == 0.0) return e;
  e.selected = select_points(pts, sigma_c0, x_max, L_min);
  for (int it = 0; it < opt.max_iterations; ++it) {
    const std::vector<ScalingPoint> sel = subset(pts, e.selected);
    const ScalingParams p0 = start ? *start : grid_start(sel, opt.grid);
    e.fit = fit_scaling(sel, p0);
    if (!e.fit.converged || e.fit.p.sigma_c == 0.0) return e;
    const std::vector<std::size_t> next = select_points(pts, e.fit.p.sigma_c, x_max, L_min);
    if (next == e.selected) {
      e.stable = true;
      return e;
    }
    if (it + 1 < opt.max_iterations) e.selected = next;  // keep `selected` = the fitted set
  }
  return e;
}

std::vector<ScanEntry> fss_scan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt) {
  std::set<int> sizes;
  for (const auto& q : pts) sizes.insert(q.L);
  std::vector<ScanEntry> out;
  if (sizes.size() < 2) return out;
  sizes.erase(std::prev(sizes.end()));  // L_min must leave at least 2 sizes
  const ScalingParams g = grid_start(pts, opt.grid);
  const ScalingFit global = fit_scaling(pts, g);
  // The windows are centred on the global fit's Sigma_c; one outside the sampled Sigma range
  // (an unconstrained fit of weak data) would leave the windows empty, so the grid start's is
  // used then.
  const auto [lo, hi] = std::minmax_element(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.sigma < b.sigma;
  });
  const bool inside = global.converged && global.p.sigma_c >= lo->sigma && global.p.sigma_c <= hi->sigma;
  const double sc0 = inside ? global.p.sigma_c : g.sigma_c;
  for (int L_min : sizes) {
    for (double x_max : opt.x_max) out.push_back(fit_configuration(pts, x_max, L_min, sc0, opt));
  }
  return out;
}

ScanSummary summarize_scan(std::vector<ScanEntry>& entries, double good_chi2_max) {
  ScanSummary s;
  double best_dist = INFINITY;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    ScanEntry& e = entries[i];
    e.good = is_good(e.fit, good_chi2_max);
    if (!e.good) continue;
    ++s.n_good;
    const double dist = std::abs(reduced_chi2(e.fit.chi2, e.fit.n_points, kScalingParams) - 1.0);
    if (dist < best_dist) {
      best_dist = dist;
      s.best = i;
    }
  }
  s.sigma_c = combine(entries, &ScalingParams::sigma_c);
  s.nu = combine(entries, &ScalingParams::nu);
  s.beta_over_nu = combine(entries, &ScalingParams::beta_over_nu);
  return s;
}

}  // namespace ys::analysis
