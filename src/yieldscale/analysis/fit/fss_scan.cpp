#include "yieldscale/analysis/fit/fss_scan.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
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

ValueErr combine(const std::vector<ScanEntry>& entries, const std::vector<bool>& use,
                 double ScalingParams::*value) {
  ValueErr r;
  double sum = 0.0, err_sum = 0.0, lo = INFINITY, hi = -INFINITY;
  int n = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScanEntry& e = entries[i];
    if (!use[i]) continue;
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

// A configuration's fit is self-consistent when it converged, its point selection settled, it
// has dof >= 1 and its Sigma_c lies inside the sampled Sigma range.
bool self_consistent(const ScanEntry& e, const std::vector<ScalingPoint>& pts) {
  if (!e.fit.converged || !e.settled || e.fit.dof < 1) return false;
  const auto [lo, hi] = std::minmax_element(
      pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.sigma < b.sigma; });
  return e.fit.p.sigma_c >= lo->sigma && e.fit.p.sigma_c <= hi->sigma;
}

bool better_fixed_point(const ScanEntry& t, const ScanEntry& best,
                        const std::vector<ScalingPoint>& pts) {
  if (!self_consistent(best, pts)) return true;
  if (t.fit.dof != best.fit.dof) return t.fit.dof > best.fit.dof;
  return t.fit.chi2 < best.fit.chi2;
}

// The sampled Sigma values, nearest to the global centre first (the start of the fixed-point
// search of a window the global centre leaves without a self-consistent fit).
std::vector<double> centre_candidates(const std::vector<ScalingPoint>& pts, double sc0) {
  std::set<double> s;
  for (const auto& q : pts) s.insert(q.sigma);
  std::vector<double> c(s.begin(), s.end());
  std::stable_sort(c.begin(), c.end(),
                   [sc0](double a, double b) { return std::abs(a - sc0) < std::abs(b - sc0); });
  return c;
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
  std::vector<std::vector<std::size_t>> seen;
  auto fit = [&](const std::vector<std::size_t>& idx) {
    const std::vector<ScalingPoint> sel = subset(pts, idx);
    if (sel.size() <= static_cast<std::size_t>(kScalingParams)) {  // dof < 1: nothing to fit
      ScalingFit f;
      f.n_points = static_cast<int>(sel.size());
      f.dof = f.n_points - kScalingParams;
      return f;
    }
    if (start) {
      // A warm start (a bootstrap refit from the data's fit) that fails to converge is retried
      // from the grid, as the data's own fit was made: an optimiser's failure is not a
      // property of the resample.
      ScalingFit f = fit_scaling(sel, *start);
      if (f.converged) return f;
    }
    return fit_scaling(sel, grid_start(sel, opt.grid));
  };
  for (int it = 0; it < opt.max_iterations; ++it) {
    e.fit = fit(e.selected);
    if (!e.fit.converged || e.fit.p.sigma_c == 0.0) return e;
    const std::vector<std::size_t> next = select_points(pts, e.fit.p.sigma_c, x_max, L_min);
    if (next == e.selected) {
      e.settled = true;
      return e;
    }
    seen.push_back(e.selected);
    const auto cycle = std::find(seen.begin(), seen.end(), next);
    if (cycle != seen.end()) {
      // The selection oscillates (a point on the window's edge moves Sigma_c across it). The
      // points common to every set of the cycle settle when their own fit keeps them all
      // inside its window; the marginal points are left out.
      std::vector<std::size_t> common = *cycle;
      for (auto c = cycle + 1; c != seen.end(); ++c) {
        std::vector<std::size_t> both;
        std::set_intersection(common.begin(), common.end(), c->begin(), c->end(),
                              std::back_inserter(both));
        common = both;
      }
      const ScalingFit f = fit(common);
      if (f.converged && f.p.sigma_c != 0.0) {
        // A fixed point (issue #32): the window its own fit selects is exactly this set, so no
        // point that belongs inside the window at the fitted Sigma_c is left out.
        const std::vector<std::size_t> own = select_points(pts, f.p.sigma_c, x_max, L_min);
        if (own == common) {
          e.selected = common;
          e.fit = f;
          e.settled = true;
          e.settled_by_intersection = true;
          return e;
        }
      }
      return e;
    }
    if (it + 1 < opt.max_iterations) e.selected = next;  // keep `selected` = the fitted set
  }
  return e;
}

std::vector<ScanEntry> window_fixed_points(const std::vector<ScalingPoint>& pts, double x_max,
                                           int L_min, const ScanOptions& opt) {
  std::vector<ScanEntry> out;
  std::set<std::vector<std::size_t>> starts, found;
  std::set<double> sigmas;
  for (const auto& q : pts) sigmas.insert(q.sigma);
  for (double s0 : sigmas) {
    if (!starts.insert(select_points(pts, s0, x_max, L_min)).second) continue;
    ScanEntry e = fit_configuration(pts, x_max, L_min, s0, opt);
    if (!e.fit.converged || !e.settled || e.fit.dof < 1) continue;
    if (!found.insert(e.selected).second) continue;
    e.started_at = s0;
    out.push_back(std::move(e));
  }
  return out;
}

double scan_centre(const std::vector<ScalingPoint>& pts, const ScanOptions& opt) {
  const ScalingParams g = grid_start(pts, opt.grid);
  const ScalingFit global = fit_scaling(pts, g);
  // The windows are centred on the global fit's Sigma_c; one outside the sampled Sigma range
  // (an unconstrained fit of weak data) would leave the windows empty, so the grid start's is
  // used then.
  const auto [lo, hi] = std::minmax_element(
      pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.sigma < b.sigma; });
  const bool inside =
      global.converged && global.p.sigma_c >= lo->sigma && global.p.sigma_c <= hi->sigma;
  return inside ? global.p.sigma_c : g.sigma_c;
}

std::vector<ScanEntry> fss_scan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt) {
  std::set<int> sizes;
  for (const auto& q : pts) sizes.insert(q.L);
  std::vector<ScanEntry> out;
  if (sizes.size() < 2) return out;
  sizes.erase(std::prev(sizes.end()));  // L_min must leave at least 2 sizes
  const double sc0 = scan_centre(pts, opt);
  const std::vector<double> starts = centre_candidates(pts, sc0);
  for (int L_min : sizes) {
    for (double x_max : opt.x_max) {
      ScanEntry e = fit_configuration(pts, x_max, L_min, sc0, opt);
      if (!self_consistent(e, pts)) {
        // The global centre gives this window no self-consistent fit (too few points around it,
        // no convergence, or a selection that never settled): search the window's fixed points
        // from every sampled Sigma and keep the one with the most dof, then the lowest chi2.
        for (double c : starts) {
          ScanEntry t = fit_configuration(pts, x_max, L_min, c, opt);
          t.started_at = c;
          if (self_consistent(t, pts) && better_fixed_point(t, e, pts)) e = std::move(t);
        }
      }
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<ScanEntry> rescan(const std::vector<ScalingPoint>& pts, const ScanOptions& opt,
                              const std::vector<ScanEntry>& like, double centre) {
  std::vector<ScanEntry> out;
  out.reserve(like.size());
  for (const ScanEntry& e : like) {
    if (e.fit.converged) {
      out.push_back(fit_configuration(pts, e.x_max, e.L_min, e.fit.p.sigma_c, opt, e.fit.p));
    } else {
      out.push_back(fit_configuration(pts, e.x_max, e.L_min, centre, opt));
    }
  }
  return out;
}

ScanSummary summarize_scan(std::vector<ScanEntry>& entries, double good_chi2_max,
                           const std::vector<bool>& runaway) {
  ScanSummary s;
  std::vector<bool> use(entries.size(), false);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    ScanEntry& e = entries[i];
    e.good = is_good(e.fit, good_chi2_max);
    if (!e.good) continue;
    if (i < runaway.size() && runaway[i]) {
      ++s.n_runaway;
      continue;
    }
    use[i] = true;
    ++s.n_good;
  }
  s.sigma_c = combine(entries, use, &ScalingParams::sigma_c);
  s.nu = combine(entries, use, &ScalingParams::nu);
  s.beta_over_nu = combine(entries, use, &ScalingParams::beta_over_nu);
  return s;
}

}  // namespace ys::analysis
