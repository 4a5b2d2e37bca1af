#include "yieldscale/analysis/fit/trial_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"

namespace ys::analysis {
namespace {

constexpr int P = kScalingParams;
using Info = std::array<double, P * P>;

// The information of one more trial at every point of `pts` (one size): J~^T R^-1 J~, with
// J~_i = J_i / cv_i and R^-1 = (I - rho/(1 - rho + m rho) 1 1^T) / (1 - rho) for the compound
// symmetric correlation of m points.
Info size_information(const ScalingParams& p, const std::vector<const PlanPoint*>& pts,
                      double rho) {
  Info g{};
  const double m = static_cast<double>(pts.size());
  rho = std::clamp(rho, 0.0, 0.999);
  const double c = rho / (1.0 - rho + m * rho);
  std::array<double, P> sum{};
  for (const PlanPoint* q : pts) {
    const auto j = scaling_gradient(p, q->L, q->sigma);
    for (int a = 0; a < P; ++a) {
      const double ja = j[a] / q->cv;
      sum[a] += ja;
      for (int b = 0; b < P; ++b) g[a * P + b] += ja * j[b] / q->cv;
    }
  }
  for (int a = 0; a < P; ++a)
    for (int b = 0; b < P; ++b) g[a * P + b] = (g[a * P + b] - c * sum[a] * sum[b]) / (1.0 - rho);
  return g;
}

// Per unit, the information of one more trial per point (its sizes summed).
std::vector<Info> unit_information(const ScalingParams& p, const std::vector<PlanUnit>& units) {
  std::vector<Info> out;
  for (const PlanUnit& u : units) {
    std::map<int, std::vector<const PlanPoint*>> by_size;
    for (const PlanPoint& q : u.points) by_size[q.L].push_back(&q);
    Info g{};
    for (const auto& [L, pts] : by_size) {
      const auto r = u.rho.find(L);
      const Info s = size_information(p, pts, r == u.rho.end() ? 0.0 : r->second);
      for (int k = 0; k < P * P; ++k) g[k] += s[k];
    }
    out.push_back(g);
  }
  return out;
}

// sd of Sigma_c and nu from the information F (NaN when F is not positive definite).
std::pair<double, double> sds(const Info& f) {
  const GslErrorsReturned gsl_errors;
  Info a = f;
  gsl_matrix_view m = gsl_matrix_view_array(a.data(), P, P);
  if (gsl_linalg_cholesky_decomp1(&m.matrix) != GSL_SUCCESS ||
      gsl_linalg_cholesky_invert(&m.matrix) != GSL_SUCCESS)
    return {kNaN, kNaN};
  const double v0 = gsl_matrix_get(&m.matrix, 0, 0), v1 = gsl_matrix_get(&m.matrix, 1, 1);
  if (!(v0 > 0.0) || !(v1 > 0.0)) return {kNaN, kNaN};
  return {std::sqrt(v0), std::sqrt(v1)};
}

Info total_information(const std::vector<PlanUnit>& units, const std::vector<Info>& g,
                       const std::vector<int>& add) {
  Info f{};
  for (std::size_t u = 0; u < units.size(); ++u) {
    const double n = units[u].trials + add[u];
    for (int k = 0; k < P * P; ++k) f[k] += n * g[u][k];
  }
  return f;
}

// phi = Var(Sigma_c)/Sigma_c^2 + Var(nu)/nu^2; +inf where F is singular.
double objective(const ScalingParams& p, const Info& f) {
  const auto [s0, s1] = sds(f);
  if (!std::isfinite(s0) || !std::isfinite(s1)) return std::numeric_limits<double>::infinity();
  return s0 * s0 / (p.sigma_c * p.sigma_c) + s1 * s1 / (p.nu * p.nu);
}

int next_step(const PlanUnit& u, int added, const PlanOptions& opt) {
  return u.trials + added == 0 ? opt.first_step : opt.step;
}

// Whether `d` more trials keep the unit within the plan's growth limit.
bool within_growth(const PlanUnit& u, int added, int d, const PlanOptions& opt) {
  if (!(opt.max_growth > 0.0)) return true;
  const double cap = opt.max_growth * (u.trials > 0 ? u.trials : opt.first_step);
  return u.trials + added + d <= cap + 1e-9;
}

PlanPrediction prediction(const std::vector<PlanUnit>& units, const std::vector<Info>& g,
                          const std::vector<int>& add) {
  PlanPrediction out;
  out.add = add;
  for (std::size_t u = 0; u < units.size(); ++u) out.cost_s += add[u] * units[u].cost_per_trial_s;
  std::tie(out.sd_sigma_c, out.sd_nu) = sds(total_information(units, g, add));
  return out;
}

// Greedy: the step that lowers phi most per CPU second, until none fits the budget.
std::vector<int> greedy(const ScalingParams& p, const std::vector<PlanUnit>& units,
                        const std::vector<Info>& g, const PlanOptions& opt) {
  std::vector<int> add(units.size(), 0);
  double left = opt.budget_s;
  for (;;) {
    const double now = objective(p, total_information(units, g, add));
    int best = -1;
    double best_gain = -std::numeric_limits<double>::infinity();
    for (std::size_t u = 0; u < units.size(); ++u) {
      const int d = next_step(units[u], add[u], opt);
      const double cost = d * units[u].cost_per_trial_s;
      if (!(cost > 0.0) || cost > left || !within_growth(units[u], add[u], d, opt)) continue;
      std::vector<int> trial = add;
      trial[u] += d;
      const double after = objective(p, total_information(units, g, trial));
      // From a singular design every step that makes it regular wins, the cheapest first.
      const double gain =
          std::isinf(now) ? (std::isinf(after) ? 0.0 : 1e300 / cost) : (now - after) / cost;
      if (gain > best_gain) best_gain = gain, best = static_cast<int>(u);
    }
    if (best < 0 || !(best_gain > 0.0)) break;
    const int d = next_step(units[best], add[best], opt);
    add[best] += d;
    left -= d * units[best].cost_per_trial_s;
  }
  return add;
}

// Uniform: the unit with the fewest trials per point next, a step at a time, so that every point
// ends with the same number of trials (to within a step); it stops when that unit's step no longer
// fits the budget.
std::vector<int> uniform(const std::vector<PlanUnit>& units, const PlanOptions& opt) {
  std::vector<int> add(units.size(), 0);
  double left = opt.budget_s;
  for (;;) {
    int pick = -1;
    for (std::size_t u = 0; u < units.size(); ++u) {
      if (!(units[u].cost_per_trial_s > 0.0)) continue;
      if (pick < 0 || units[u].trials + add[u] < units[pick].trials + add[pick])
        pick = static_cast<int>(u);
    }
    if (pick < 0) break;
    const int d = next_step(units[pick], add[pick], opt);
    if (d * units[pick].cost_per_trial_s > left) break;
    add[pick] += d;
    left -= d * units[pick].cost_per_trial_s;
  }
  return add;
}

}  // namespace

std::array<double, kScalingParams> scaling_gradient(const ScalingParams& p, int L, double sigma) {
  const double lnL = std::log(static_cast<double>(L));
  const double scale = std::pow(static_cast<double>(L), 1.0 / p.nu);
  const double x = (sigma - p.sigma_c) * scale;
  const auto& a = p.poly;
  const double dpdx = a[1] + 2.0 * a[2] * x + 3.0 * a[3] * x * x;
  return {-dpdx * scale, -dpdx * x * lnL / (p.nu * p.nu), -lnL, 1.0, x, x * x, x * x * x};
}

PlanPrediction predict_design(const ScalingParams& p, const std::vector<PlanUnit>& units,
                              const std::vector<int>& add) {
  return prediction(units, unit_information(p, units), add);
}

TrialPlan plan_trials(const ScalingParams& p, const std::vector<PlanUnit>& units,
                      const PlanOptions& opt) {
  const std::vector<Info> g = unit_information(p, units);
  TrialPlan out;
  out.now = prediction(units, g, std::vector<int>(units.size(), 0));
  out.planned = prediction(units, g, greedy(p, units, g, opt));
  out.uniform = prediction(units, g, uniform(units, opt));
  return out;
}

}  // namespace ys::analysis
