#include "yieldscale/analysis/procedure/window_rule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace ys::analysis {

namespace {

int n_sizes(const std::vector<ScalingPoint>& pts, const std::vector<std::size_t>& idx) {
  std::set<int> s;
  for (std::size_t i : idx) s.insert(pts[i].L);
  return static_cast<int>(s.size());
}

bool agree(const ScanEntry& a, const ScanEntry& b, double k) {
  const auto va = critical_values(a.fit.p), vb = critical_values(b.fit.p);
  const auto ea = critical_values(a.fit.err), eb = critical_values(b.fit.err);
  for (std::size_t j = 0; j < 3; ++j) {
    if (!(std::abs(va[j] - vb[j]) <= k * std::max(ea[j], eb[j]))) return false;
  }
  return true;
}

}  // namespace

std::array<double, 3> critical_values(const ScalingParams& p) {
  return {p.sigma_c, p.nu, p.beta_over_nu};
}

SigmaRange sigma_range(const std::vector<ScalingPoint>& pts) {
  SigmaRange r;
  if (pts.empty()) return r;
  r.lo = r.hi = pts[0].sigma;
  for (const auto& q : pts) {
    r.lo = std::min(r.lo, q.sigma);
    r.hi = std::max(r.hi, q.sigma);
  }
  return r;
}

bool is_runaway(const ScalingFit& f, const SigmaRange& range, const WindowRule& rule) {
  const ScalingParams& p = f.p;
  return !(p.sigma_c >= range.lo && p.sigma_c <= range.hi) ||
         !(p.nu >= rule.nu_min && p.nu <= rule.nu_max) ||
         !(p.beta_over_nu >= rule.bn_min && p.beta_over_nu <= rule.bn_max);
}

const char* rejection_code(Rejection r) {
  switch (r) {
    case Rejection::none:
      return "";
    case Rejection::not_fitted:
      return "not_fitted";
    case Rejection::not_converged:
      return "not_converged";
    case Rejection::errors_not_finite:
      return "errors_not_finite";
    case Rejection::not_settled:
      return "not_settled";
    case Rejection::too_few_sizes:
      return "too_few_sizes";
    case Rejection::too_few_dof:
      return "too_few_dof";
    case Rejection::chi2_too_large:
      return "chi2_too_large";
    case Rejection::runaway_sigma_c:
      return "runaway_sigma_c";
    case Rejection::runaway_nu:
      return "runaway_nu";
    case Rejection::runaway_beta_over_nu:
      return "runaway_beta_over_nu";
  }
  return "";
}

const char* rejection_phrase(Rejection r) {
  switch (r) {
    case Rejection::none:
      return "are acceptable";
    case Rejection::not_fitted:
      return "have dof < 1 (not fitted)";
    case Rejection::not_converged:
      return "did not converge";
    case Rejection::errors_not_finite:
      return "have fit errors that are not finite";
    case Rejection::not_settled:
      return "have a point selection that did not settle";
    case Rejection::too_few_sizes:
      return "span too few sizes";
    case Rejection::too_few_dof:
      return "have too few dof";
    case Rejection::chi2_too_large:
      return "have chi2/n too large";
    case Rejection::runaway_sigma_c:
    case Rejection::runaway_nu:
    case Rejection::runaway_beta_over_nu:
      return "ran away";
  }
  return "";
}

bool is_runaway(Rejection r) {
  return r == Rejection::runaway_sigma_c || r == Rejection::runaway_nu ||
         r == Rejection::runaway_beta_over_nu;
}

Verdict judge_window(const ScanEntry& e, const std::vector<ScalingPoint>& pts,
                     const SigmaRange& range, const WindowRule& rule) {
  const ScalingFit& f = e.fit;
  if (f.dof < 1) return {Rejection::not_fitted, fmt::format("dof = {} < 1: not fitted", f.dof)};
  if (!f.converged) return {Rejection::not_converged, "fit did not converge"};
  const auto err = critical_values(f.err);
  for (double x : err)
    if (!std::isfinite(x)) return {Rejection::errors_not_finite, "fit errors not finite"};
  if (!e.settled) return {Rejection::not_settled, "point selection did not settle"};
  const int ns = n_sizes(pts, e.selected);
  if (ns < rule.min_sizes) {
    return {Rejection::too_few_sizes, fmt::format("{} sizes < {}", ns, rule.min_sizes)};
  }
  if (f.dof < rule.min_dof) {
    return {Rejection::too_few_dof, fmt::format("dof = {} < {}", f.dof, rule.min_dof)};
  }
  const double r = reduced_chi2(f.chi2, f.n_points, kScalingParams);
  if (!(r < rule.good_chi2_max)) {
    return {Rejection::chi2_too_large, fmt::format("chi2/n = {:.3g} >= {}", r, rule.good_chi2_max)};
  }
  if (!(f.p.sigma_c >= range.lo && f.p.sigma_c <= range.hi)) {
    return {Rejection::runaway_sigma_c,
            fmt::format("runaway: Sigma_c = {:.4g} outside the sampled [{:.4g}, {:.4g}]",
                        f.p.sigma_c, range.lo, range.hi)};
  }
  if (!(f.p.nu >= rule.nu_min && f.p.nu <= rule.nu_max)) {
    return {Rejection::runaway_nu,
            fmt::format("runaway: nu = {:.4g} outside [{}, {}]", f.p.nu, rule.nu_min, rule.nu_max)};
  }
  if (!(f.p.beta_over_nu >= rule.bn_min && f.p.beta_over_nu <= rule.bn_max)) {
    return {Rejection::runaway_beta_over_nu,
            fmt::format("runaway: beta/nu = {:.4g} outside [{}, {}]", f.p.beta_over_nu, rule.bn_min,
                        rule.bn_max)};
  }
  return {};
}

std::string rejection(const ScanEntry& e, const std::vector<ScalingPoint>& pts,
                      const SigmaRange& range, const WindowRule& rule) {
  return judge_window(e, pts, range, rule).message;
}

WindowChoice choose_window(const std::vector<ScanEntry>& scan, const std::vector<ScalingPoint>& pts,
                           const WindowRule& rule) {
  WindowChoice c;
  const SigmaRange range = sigma_range(pts);
  std::vector<double> xs;
  std::vector<int> ls;
  for (const auto& e : scan) {
    Verdict v = judge_window(e, pts, range, rule);
    c.codes.push_back(v.code);
    c.reasons.push_back(std::move(v.message));
    if (c.codes.back() == Rejection::none) c.accepted.push_back(c.reasons.size() - 1);
    xs.push_back(e.x_max);
    ls.push_back(e.L_min);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ls.begin(), ls.end());
  ls.erase(std::unique(ls.begin(), ls.end()), ls.end());
  auto pos_x = [&](double x) { return std::lower_bound(xs.begin(), xs.end(), x) - xs.begin(); };
  auto pos_l = [&](int l) { return std::lower_bound(ls.begin(), ls.end(), l) - ls.begin(); };

  // Better: more dof, then larger X_max, then smaller L_min.
  auto better = [&](std::size_t a, std::size_t b) {
    const ScanEntry &ea = scan[a], &eb = scan[b];
    if (ea.fit.dof != eb.fit.dof) return ea.fit.dof > eb.fit.dof;
    if (ea.x_max != eb.x_max) return ea.x_max > eb.x_max;
    return ea.L_min < eb.L_min;
  };
  std::optional<std::size_t> best_any, best_consistent;
  for (std::size_t a : c.accepted) {
    if (!best_any || better(a, *best_any)) best_any = a;
    int neighbours = 0;
    bool all_agree = true;
    for (std::size_t b : c.accepted) {
      if (a == b) continue;
      const auto dx = std::abs(pos_x(scan[a].x_max) - pos_x(scan[b].x_max));
      const auto dl = std::abs(pos_l(scan[a].L_min) - pos_l(scan[b].L_min));
      if (dx + dl != 1) continue;
      ++neighbours;
      all_agree = all_agree && agree(scan[a], scan[b], rule.agree_sigmas);
    }
    if (neighbours > 0 && all_agree && (!best_consistent || better(a, *best_consistent))) {
      best_consistent = a;
    }
  }
  c.consistent = best_consistent.has_value();
  c.headline = best_consistent ? best_consistent : best_any;
  return c;
}

std::array<double, 3> systematic_spread(const std::vector<ScanEntry>& scan, const WindowChoice& c,
                                        const std::vector<std::array<double, 3>>& diff_spread) {
  if (!c.headline) return {kNaN, kNaN, kNaN};
  const auto vh = critical_values(scan[*c.headline].fit.p);
  const auto eh = critical_values(scan[*c.headline].fit.err);
  std::array<double, 3> excess{0.0, 0.0, 0.0}, weight{0.0, 0.0, 0.0};
  for (std::size_t w : c.accepted) {
    if (w == *c.headline) continue;
    const auto v = critical_values(scan[w].fit.p), e = critical_values(scan[w].fit.err);
    for (std::size_t j = 0; j < 3; ++j) {
      const double d = v[j] - vh[j];
      const double s2 = w < diff_spread.size() && std::isfinite(diff_spread[w][j])
                            ? diff_spread[w][j] * diff_spread[w][j]
                            : std::abs(e[j] * e[j] - eh[j] * eh[j]);
      if (!(s2 > 0.0)) continue;  // identical windows: nothing to learn
      excess[j] += (d * d - s2) / s2;
      weight[j] += 1.0 / s2;
    }
  }
  std::array<double, 3> sys{0.0, 0.0, 0.0};
  for (std::size_t j = 0; j < 3; ++j) {
    if (weight[j] > 0.0) sys[j] = std::sqrt(std::max(0.0, excess[j] / weight[j]));
  }
  return sys;
}

}  // namespace ys::analysis
