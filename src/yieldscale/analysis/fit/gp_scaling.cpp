#include "yieldscale/analysis/fit/gp_scaling.hpp"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multimin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "yieldscale/analysis/fit/point_correlation.hpp"
#include "yieldscale/analysis/numerics/gsl_errors.hpp"

namespace ys::analysis {

namespace {

constexpr double kBad = 1e30;  // -ln L outside the bounds or where C is not positive definite
constexpr int kDim = 6;        // s, ln nu, beta/nu, ln t0, ln r, ln nugget
using Theta = std::array<double, kDim>;

// The noise covariance D R D, n x n row-major, block-diagonal by size (point_correlation.hpp).
struct Noise {
  std::vector<double> n;
  int not_pd = 0;
  bool correlated = false;
};

void fill_block(const std::vector<ScalingPoint>& pts, const std::vector<std::size_t>& idx,
                Noise& out) {
  const std::size_t m = idx.size(), n = pts.size();
  bool any = false;
  std::vector<double> rv = size_correlation(pts, idx, any);
  gsl_matrix_view rm = gsl_matrix_view_array(rv.data(), m, m);
  gsl_matrix* R = &rm.matrix;
  gsl_matrix* F = gsl_matrix_alloc(m, m);
  gsl_matrix_memcpy(F, R);
  const bool pd = gsl_linalg_cholesky_decomp1(F) == GSL_SUCCESS;
  if (any && !pd) ++out.not_pd;
  if (any && pd) {
    out.correlated = true;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
        if (a != b)
          out.n[idx[a] * n + idx[b]] = gsl_matrix_get(R, a, b) * pts[idx[a]].e * pts[idx[b]].e;
  }
  gsl_matrix_free(F);
}

Noise make_noise(const std::vector<ScalingPoint>& pts) {
  const std::size_t n = pts.size();
  Noise out;
  out.n.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) out.n[i * n + i] = pts[i].e * pts[i].e;
  std::map<int, std::vector<std::size_t>> by_size;
  for (std::size_t i = 0; i < n; ++i)
    if (pts[i].infl) by_size[pts[i].L].push_back(i);
  for (const auto& [L, idx] : by_size)
    if (idx.size() >= 2) fill_block(pts, idx, out);
  return out;
}

// The points, their noise covariance and the searched ranges.
struct Problem {
  const std::vector<ScalingPoint>& pts;
  Noise noise;
  double lo, hi;  // Sigma_c range
  const GpScalingOptions& opt;
  mutable int evaluations = 0;
};

GpScalingParams to_params(const Problem& pr, const Theta& t) {
  GpScalingParams p;
  p.sigma_c = pr.lo + t[0] * (pr.hi - pr.lo);
  p.nu = std::exp(t[1]);
  p.beta_over_nu = t[2];
  p.t0 = std::exp(t[3]);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (const auto& q : pr.pts) {
    const double x = scaled_x(p.sigma_c, p.nu, q.L, q.sigma);
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  p.t1 = std::exp(t[4]) * std::max(xmax - xmin, 1e-12);
  p.nugget = pr.opt.nugget ? std::exp(t[5]) : 0.0;
  return p;
}

bool in_bounds(const Problem& pr, const Theta& t) {
  const GpScalingOptions& o = pr.opt;
  const double nu = std::exp(t[1]), t0 = std::exp(t[3]), r = std::exp(t[4]);
  const double tn = std::exp(t[5]);
  return t[0] >= 0.0 && t[0] <= 1.0 && nu >= o.nu_min && nu <= o.nu_max && t[2] >= o.bn_min &&
         t[2] <= o.bn_max && t0 >= o.t0_min && t0 <= o.t0_max && r >= o.r_min && r <= o.r_max &&
         (!o.nugget || (tn >= o.nugget_min && tn <= o.nugget_max));
}

// The factor of C (lower, in place) for the parameters; false when not positive definite.
bool factor_c(const std::vector<ScalingPoint>& pts, const std::vector<double>& noise,
              const GpScalingParams& p, gsl_matrix* C) {
  const std::size_t n = pts.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = scaled_x(p.sigma_c, p.nu, pts[i].L, pts[i].sigma);
  const double a2 = p.t0 * p.t0, inv = 1.0 / (2.0 * p.t1 * p.t1), tn2 = p.nugget * p.nugget;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      const double d = x[i] - x[j];
      const double v = a2 * std::exp(-d * d * inv) + noise[i * n + j] + (i == j ? tn2 : 0.0);
      gsl_matrix_set(C, i, j, v);
      gsl_matrix_set(C, j, i, v);
    }
  }
  return gsl_linalg_cholesky_decomp1(C) == GSL_SUCCESS;
}

// -ln L with the mean profiled; alpha = C^-1 (Y - mu) in *alpha when non-null.
double neg_log_l(const std::vector<ScalingPoint>& pts, const std::vector<double>& noise,
                 const GpScalingParams& p, double* mu_out, std::vector<double>* alpha) {
  const std::size_t n = pts.size();
  const GslErrorsReturned gsl_errors;
  gsl_matrix* C = gsl_matrix_alloc(n, n);
  double f = kBad;
  if (factor_c(pts, noise, p, C)) {
    gsl_vector* a = gsl_vector_alloc(n);
    gsl_vector* u = gsl_vector_alloc(n);
    for (std::size_t i = 0; i < n; ++i) {
      gsl_vector_set(a, i, pts[i].y + p.beta_over_nu * std::log(static_cast<double>(pts[i].L)));
      gsl_vector_set(u, i, 1.0);
    }
    std::vector<double> Y(a->data, a->data + n);
    gsl_linalg_cholesky_svx(C, a);
    gsl_linalg_cholesky_svx(C, u);
    double s1y = 0.0, s11 = 0.0, logdet = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s1y += gsl_vector_get(a, i);
      s11 += gsl_vector_get(u, i);
      logdet += 2.0 * std::log(gsl_matrix_get(C, i, i));
    }
    const double mu = s1y / s11;
    double quad = 0.0;
    if (alpha) alpha->assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double ai = gsl_vector_get(a, i) - mu * gsl_vector_get(u, i);
      quad += (Y[i] - mu) * ai;
      if (alpha) (*alpha)[i] = ai;
    }
    f = 0.5 * quad + 0.5 * logdet + 0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
    if (!std::isfinite(f)) f = kBad;
    if (mu_out) *mu_out = mu;
    gsl_vector_free(u);
    gsl_vector_free(a);
  }
  gsl_matrix_free(C);
  return f;
}

double objective_theta(const Problem& pr, const Theta& t) {
  ++pr.evaluations;
  if (!in_bounds(pr, t)) return kBad;
  return neg_log_l(pr.pts, pr.noise.n, to_params(pr, t), nullptr, nullptr);
}

// Coordinate k is fitted unless it is `fixed` (-1: none) or the nugget while that is off.
bool is_free(const Problem& pr, int k, int fixed) {
  return k != fixed && (k != 5 || pr.opt.nugget);
}

// Nelder-Mead over the free coordinates.
struct NmRun {
  const Problem* pr;
  Theta base;
  int fixed;
};

double nm_f(const gsl_vector* v, void* params) {
  const NmRun& run = *static_cast<const NmRun*>(params);
  Theta t = run.base;
  for (int k = 0, j = 0; k < kDim; ++k)
    if (is_free(*run.pr, k, run.fixed)) t[k] = gsl_vector_get(v, static_cast<std::size_t>(j++));
  return objective_theta(*run.pr, t);
}

struct NmResult {
  Theta t{};
  double f = kBad;
  bool converged = false;
};

NmResult nelder_mead(const Problem& pr, const Theta& start, int fixed, int max_iter) {
  NmRun run{&pr, start, fixed};
  std::size_t dim = 0;
  for (int k = 0; k < kDim; ++k) dim += is_free(pr, k, fixed) ? 1 : 0;
  constexpr Theta kStep{0.1, 0.15, 0.15, 0.4, 0.4, 0.5};
  const GslErrorsReturned gsl_errors;
  gsl_vector* x = gsl_vector_alloc(dim);
  gsl_vector* step = gsl_vector_alloc(dim);
  for (int k = 0, j = 0; k < kDim; ++k) {
    if (!is_free(pr, k, fixed)) continue;
    gsl_vector_set(x, static_cast<std::size_t>(j), start[k]);
    gsl_vector_set(step, static_cast<std::size_t>(j++), kStep[k]);
  }
  gsl_multimin_function fn{nm_f, dim, &run};
  gsl_multimin_fminimizer* s =
      gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, dim);
  gsl_multimin_fminimizer_set(s, &fn, x, step);
  int status = GSL_CONTINUE;
  for (int it = 0; it < max_iter && status == GSL_CONTINUE; ++it) {
    if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS) break;
    status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-4);
  }
  NmResult r;
  r.t = start;
  for (int k = 0, j = 0; k < kDim; ++k)
    if (is_free(pr, k, fixed)) r.t[k] = gsl_vector_get(s->x, static_cast<std::size_t>(j++));
  r.f = s->fval;
  r.converged = status == GSL_SUCCESS && r.f < kBad;
  gsl_multimin_fminimizer_free(s);
  gsl_vector_free(step);
  gsl_vector_free(x);
  return r;
}

// Nelder-Mead, then once more from its end point (a fresh simplex).
NmResult minimise(const Problem& pr, const Theta& start, int fixed, int max_iter) {
  const NmResult a = nelder_mead(pr, start, fixed, max_iter);
  if (!(a.f < kBad)) return a;
  NmResult b = nelder_mead(pr, a.t, fixed, max_iter);
  if (b.f > a.f) return a;
  b.converged = b.converged || a.converged;
  return b;
}

double lerp_log(double lo, double hi, int i, int n) {
  return n > 1 ? std::log(lo) + (std::log(hi) - std::log(lo)) * i / (n - 1.0)
               : 0.5 * (std::log(lo) + std::log(hi));
}
double lerp(double lo, double hi, int i, int n) {
  return n > 1 ? lo + (hi - lo) * i / (n - 1.0) : 0.5 * (lo + hi);
}

// The spread of Y (the t0 start) at (beta/nu).
double spread_y(const std::vector<ScalingPoint>& pts, double bn) {
  double s = 0.0, s2 = 0.0;
  for (const auto& q : pts) {
    const double Y = q.y + bn * std::log(static_cast<double>(q.L));
    s += Y;
    s2 += Y * Y;
  }
  const double n = static_cast<double>(pts.size());
  return std::sqrt(std::max(s2 / n - (s / n) * (s / n), 1e-6));
}

// The grid of starts, the n_starts best ones minimised.
NmResult global_max(const Problem& pr) {
  const GpScalingOptions& o = pr.opt;
  std::vector<double> e;
  for (const auto& q : pr.pts) e.push_back(q.e);
  std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
  const double ln_tn = std::log(std::clamp(0.5 * e[e.size() / 2], o.nugget_min, o.nugget_max));
  std::vector<std::pair<double, Theta>> nodes;
  for (int i = 0; i < o.start_sigma_c; ++i) {
    for (int j = 0; j < o.start_nu; ++j) {
      for (int k = 0; k < o.start_bn; ++k) {
        const double bn = lerp(o.bn_min, o.bn_max, k, o.start_bn);
        const double t0 = std::clamp(spread_y(pr.pts, bn), o.t0_min, o.t0_max);
        for (double r : {0.3, 1.0}) {
          const Theta t{lerp(0.0, 1.0, i, o.start_sigma_c),
                        lerp_log(o.nu_min, o.nu_max, j, o.start_nu),
                        bn,
                        std::log(t0),
                        std::log(std::clamp(r, o.r_min, o.r_max)),
                        ln_tn};
          nodes.emplace_back(objective_theta(pr, t), t);
        }
      }
    }
  }
  std::stable_sort(nodes.begin(), nodes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  NmResult best;
  const std::size_t m = std::min(nodes.size(), static_cast<std::size_t>(std::max(o.n_starts, 1)));
  for (std::size_t i = 0; i < m; ++i) {
    const NmResult r = minimise(pr, nodes[i].second, -1, o.max_iter);
    if (r.f < best.f) best = r;
  }
  return best;
}

// Parameter k (0: Sigma_c, 1: nu, 2: beta/nu): its internal range and natural value.
std::array<double, 2> internal_range(const Problem& pr, int k) {
  if (k == 0) return {0.0, 1.0};
  if (k == 1) return {std::log(pr.opt.nu_min), std::log(pr.opt.nu_max)};
  return {pr.opt.bn_min, pr.opt.bn_max};
}

double from_internal(const Problem& pr, int k, double v) {
  if (k == 0) return pr.lo + v * (pr.hi - pr.lo);
  if (k == 1) return std::exp(v);
  return v;
}

struct Node {
  double t, f;  // internal coordinate, -ln L_profile
};

// The maximum over the other parameters at t[k] = v, started from `from`.
NmResult profile_node(const Problem& pr, int k, double v, const Theta& from) {
  Theta a = from;
  a[k] = v;
  return nelder_mead(pr, a, k, pr.opt.max_iter);
}

// One side (dir = +1, -1) of a profile, outward from the maximum `ml` in steps of h (doubled
// after 8 nodes), each node warm-started from its neighbour's optimum, until delta exceeds
// profile_stop, the range's edge is reached (the last node is the edge) or profile_nodes.
void sweep_side(const Problem& pr, int k, int dir, double h, const NmResult& ml, NmResult& best,
                std::vector<Node>& out) {
  const auto [lo, hi] = internal_range(pr, k);
  Theta prev = ml.t;
  double v = ml.t[k];
  for (int n = 0; n < pr.opt.profile_nodes; ++n) {
    const double last = v;
    v = std::clamp(v + dir * h, lo, hi);
    if (std::abs(v - last) < 1e-12) break;
    const bool edge = v == lo || v == hi;
    const NmResult r = profile_node(pr, k, v, prev);
    if (r.f < kBad) {
      out.push_back({v, r.f});
      prev = r.t;
      if (r.f < best.f) best = r;
    }
    if (edge || (r.f < kBad && 2.0 * (r.f - ml.f) > pr.opt.profile_stop)) break;
    if (n >= 7) h *= 2.0;
  }
}

// A node next to the maximum at offset h (internal, toward the inside of the range), added to
// `nodes`; returns its delta (NaN when it failed).
double probe(const Problem& pr, int k, double h, const NmResult& ml, NmResult& best,
             std::vector<Node>& nodes) {
  const double hi = internal_range(pr, k)[1];
  const double v = ml.t[k] + h <= hi ? ml.t[k] + h : ml.t[k] - h;
  const NmResult r = profile_node(pr, k, v, ml.t);
  if (!(r.f < kBad)) return kNaN;
  nodes.push_back({v, r.f});
  if (r.f < best.f) best = r;
  return std::max(2.0 * (r.f - ml.f), 1e-6);
}

// The profile of parameter k: the maximum, a probe at 0.01 (internal) whose rise sets the
// step (half the quadratic standard deviation; a probe beyond 3 of them is repeated at about 2),
// and both sides. Nodes sorted by value.
std::vector<Node> profile_nodes(const Problem& pr, int k, NmResult& best) {
  const NmResult ml = best;
  const auto [lo, hi] = internal_range(pr, k);
  std::vector<Node> nodes{{ml.t[k], ml.f}};
  double h = 0.01, d = probe(pr, k, h, ml, best, nodes);
  if (d > 9.0) {
    h *= 2.0 / std::sqrt(d);
    d = probe(pr, k, h, ml, best, nodes);
  }
  const double step = std::isfinite(d) ? std::clamp(0.5 * h / std::sqrt(d), 1e-5, 0.25 * (hi - lo))
                                       : 0.25 * (hi - lo);
  sweep_side(pr, k, +1, step, ml, best, nodes);
  sweep_side(pr, k, -1, step, ml, best, nodes);
  std::stable_sort(nodes.begin(), nodes.end(),
                   [](const Node& a, const Node& b) { return a.t < b.t; });
  return nodes;
}

void fill_profile(Profile1D& p, const std::vector<double>& f, double f_min) {
  p.delta.resize(f.size());
  for (std::size_t j = 0; j < f.size(); ++j)
    p.delta[j] = std::isfinite(f[j]) ? std::max(0.0, 2.0 * (f[j] - f_min)) : kNaN;
  set_profile_intervals(p);
}

void profiles(const Problem& pr, NmResult& best, GpScalingResult& r) {
  Profile1D* prof[3] = {&r.sigma_c, &r.nu, &r.beta_over_nu};
  std::vector<double> f[3];
  for (int k = 0; k < 3; ++k) {
    for (const Node& n : profile_nodes(pr, k, best)) {
      prof[k]->x.push_back(from_internal(pr, k, n.t));
      f[k].push_back(n.f);
    }
  }
  const Theta& t = best.t;
  for (int k = 0; k < 3; ++k) {
    fill_profile(*prof[k], f[k], best.f);
    prof[k]->best = from_internal(pr, k, t[static_cast<std::size_t>(k)]);
  }
}

void fill_ml(const Problem& pr, const NmResult& best, GpScalingResult& r) {
  r.ml = to_params(pr, best.t);
  r.log_likelihood = -neg_log_l(pr.pts, pr.noise.n, r.ml, &r.ml.mu, nullptr);
  const GpScalingOptions& o = pr.opt;
  auto near = [](double v, double lo, double hi) {
    return std::abs(v - lo) <= 1e-6 * std::max(1.0, std::abs(lo)) ||
           std::abs(v - hi) <= 1e-6 * std::max(1.0, std::abs(hi));
  };
  r.at_bound_sigma_c = near(best.t[0], 0.0, 1.0);
  r.at_bound_nu = near(std::log(r.ml.nu), std::log(o.nu_min), std::log(o.nu_max));
  r.at_bound_bn = near(r.ml.beta_over_nu, o.bn_min, o.bn_max);
  r.at_bound_t0 = near(best.t[3], std::log(o.t0_min), std::log(o.t0_max));
  r.at_bound_t1 = near(best.t[4], std::log(o.r_min), std::log(o.r_max));
  r.at_bound_nugget = o.nugget && near(best.t[5], std::log(o.nugget_min), std::log(o.nugget_max));
}

}  // namespace

double gp_log_likelihood(const std::vector<ScalingPoint>& pts, const GpScalingParams& p,
                         double* mu_out) {
  if (pts.empty() || !(p.t0 > 0.0) || !(p.t1 > 0.0))
    return -std::numeric_limits<double>::infinity();
  const Noise noise = make_noise(pts);
  const double f = neg_log_l(pts, noise.n, p, mu_out, nullptr);
  return f < kBad ? -f : -std::numeric_limits<double>::infinity();
}

GpScalingResult gp_scaling_fit(const std::vector<ScalingPoint>& pts, const GpScalingOptions& opt) {
  GpScalingResult r;
  r.n_points = static_cast<int>(pts.size());
  std::set<int> sizes;
  double smin = std::numeric_limits<double>::infinity(), smax = -smin;
  for (const auto& q : pts) {
    sizes.insert(q.L);
    smin = std::min(smin, q.sigma);
    smax = std::max(smax, q.sigma);
  }
  r.n_sizes = static_cast<int>(sizes.size());
  const double lo = std::isfinite(opt.sigma_c_lo) ? opt.sigma_c_lo : smin;
  const double hi = std::isfinite(opt.sigma_c_hi) ? opt.sigma_c_hi : smax;
  r.sigma_c_range = {lo, hi};
  if (r.n_sizes < 2 || r.n_points < 6 || !(hi > lo) || !(opt.nu_min > 0.0)) return r;
  Problem pr{pts, make_noise(pts), lo, hi, opt};
  r.not_positive_definite = pr.noise.not_pd;
  r.correlated = pr.noise.correlated;
  NmResult best = global_max(pr);
  if (!(best.f < kBad)) return r;
  r.converged = best.converged;
  if (opt.profiles) profiles(pr, best, r);
  fill_ml(pr, best, r);
  r.n_evaluations = pr.evaluations;
  return r;
}

double gp_scaling_predict(const std::vector<ScalingPoint>& pts, const GpScalingParams& p, double x,
                          double* sd) {
  const std::size_t n = pts.size();
  const Noise noise = make_noise(pts);
  std::vector<double> alpha;
  double mu = kNaN;
  if (!(neg_log_l(pts, noise.n, p, &mu, &alpha) < kBad)) return kNaN;
  const double inv = 1.0 / (2.0 * p.t1 * p.t1), a2 = p.t0 * p.t0;
  std::vector<double> k(n);
  double mean = mu;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = x - scaled_x(p.sigma_c, p.nu, pts[i].L, pts[i].sigma);
    k[i] = a2 * std::exp(-d * d * inv);
    mean += k[i] * alpha[i];
  }
  if (sd) {
    const GslErrorsReturned gsl_errors;
    gsl_matrix* C = gsl_matrix_alloc(n, n);
    *sd = kNaN;
    if (factor_c(pts, noise.n, p, C)) {
      gsl_vector* v = gsl_vector_alloc(n);
      for (std::size_t i = 0; i < n; ++i) gsl_vector_set(v, i, k[i]);
      gsl_linalg_cholesky_svx(C, v);
      double q = 0.0;
      for (std::size_t i = 0; i < n; ++i) q += k[i] * gsl_vector_get(v, i);
      *sd = std::sqrt(std::max(a2 - q, 0.0));
      gsl_vector_free(v);
    }
    gsl_matrix_free(C);
  }
  return mean;
}

}  // namespace ys::analysis
