#include "yieldscale/analysis/procedure/bootstrap.hpp"

#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"

namespace ys::analysis {

namespace {

struct OneResample {
  bool ok = false;
  bool same_window = false;
  std::array<double, 3> v{kNaN, kNaN, kNaN};
  bool hh_ok = false;
  std::array<double, 3> hh{kNaN, kNaN, kNaN};
  std::vector<std::array<double, 3>> diffs;  // per candidate window; NaN where not available
  // Without a headline: why the data's headline window was not acceptable in this resample.
  Rejection fail_code = Rejection::none;
};

OneResample resample_once(const ProcedureInputs& in, std::uint64_t seed) {
  OneResample out;
  ResampleRng rng(seed);
  std::vector<ScalingPoint> pts;
  std::vector<PointTrials> drawn;
  resample_paired(in.points, rng, drawn);
  for (const PointTrials& p : drawn) {
    ScalingPoint q;
    // A resampled point without a usable mean is left out, as the data's would have been.
    if (!p.gammas.empty() &&
        make_scaling_point(p.L, p.sigma, estimate(in.est, p.gammas, p.censored), q)) {
      if (in.correlated) {
        q.infl = point_influence(in.est, p.gammas, p.censored, p.draw_slots, in.correlation_scale,
                                 p.packing_set);
      }
      pts.push_back(q);
    }
  }
  if (pts.empty()) return out;
  std::vector<ScanEntry> scan = rescan(pts, in.scan_options, in.candidates, in.centre);
  const WindowChoice choice = choose_window(scan, pts, in.rule);
  out.diffs.assign(scan.size(), {kNaN, kNaN, kNaN});
  if (in.headline) {
    const auto h = std::find(in.candidate_index.begin(), in.candidate_index.end(), *in.headline);
    if (h != in.candidate_index.end()) {
      const ScanEntry& eh = scan[static_cast<std::size_t>(h - in.candidate_index.begin())];
      if (eh.fit.converged && eh.settled) {
        const auto vh = critical_values(eh.fit.p);
        for (std::size_t w = 0; w < scan.size(); ++w) {
          if (!scan[w].fit.converged || !scan[w].settled) continue;
          const auto vw = critical_values(scan[w].fit.p);
          for (std::size_t k = 0; k < 3; ++k) out.diffs[w][k] = vw[k] - vh[k];
        }
      }
    }
  }
  std::vector<ScalingPoint> hh_pts = pts;
  ScalingParams hh_start = in.hh_start;
  if (!choice.headline && in.headline) {
    const auto h = std::find(in.candidate_index.begin(), in.candidate_index.end(), *in.headline);
    if (h != in.candidate_index.end()) {
      out.fail_code = choice.codes[static_cast<std::size_t>(h - in.candidate_index.begin())];
    }
  }
  if (choice.headline) {
    const ScanEntry& h = scan[*choice.headline];
    out.ok = true;
    out.same_window = in.headline && in.scan[*in.headline].x_max == h.x_max &&
                      in.scan[*in.headline].L_min == h.L_min;
    out.v = critical_values(h.fit.p);
    hh_pts.clear();
    for (std::size_t i : h.selected) hh_pts.push_back(pts[i]);
    hh_start = h.fit.p;
  }
  const HHResult hh = minimise_hh(hh_pts, hh_start, in.hh_bounds, false);
  if (hh.converged) {
    out.hh_ok = true;
    out.hh = {hh.sigma_c, hh.nu, hh.beta_over_nu};
  }
  return out;
}

}  // namespace

void resample_paired(const std::vector<PointTrials>& points, ResampleRng& rng,
                     std::vector<PointTrials>& out) {
  out.assign(points.size(), {});
  // Per size and packing set, in increasing (L, set): the sorted union of the trial indices,
  // drawn once.
  using SetKey = std::pair<int, int>;
  std::map<SetKey, std::vector<int>> ids_by_size;
  for (const PointTrials& p : points) {
    if (p.trial_ids.size() != p.gammas.size()) continue;
    auto& u = ids_by_size[{p.L, p.packing_set}];
    u.insert(u.end(), p.trial_ids.begin(), p.trial_ids.end());
  }
  std::map<SetKey, std::vector<int>> draws;
  for (auto& [key, u] : ids_by_size) {
    std::sort(u.begin(), u.end());
    u.erase(std::unique(u.begin(), u.end()), u.end());
    auto& d = draws[key];
    d.resize(u.size());
    for (auto& id : d) id = u[rng.index(u.size())];
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const PointTrials& p = points[k];
    PointTrials& r = out[k];
    r.L = p.L;
    r.sigma = p.sigma;
    r.packing_set = p.packing_set;
    const std::size_t n = p.gammas.size();
    if (p.trial_ids.size() != n) {  // unpaired: its own draw
      r.gammas.resize(n);
      r.censored.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = rng.index(n);
        r.gammas[i] = p.gammas[j];
        r.censored[i] = p.censored[j];
      }
      continue;
    }
    std::map<int, std::size_t> where;
    for (std::size_t i = 0; i < n; ++i) where.emplace(p.trial_ids[i], i);
    const std::vector<int>& d = draws[{p.L, p.packing_set}];
    for (std::size_t s = 0; s < d.size(); ++s) {
      const auto it = where.find(d[s]);
      if (it == where.end()) continue;
      r.gammas.push_back(p.gammas[it->second]);
      r.censored.push_back(p.censored[it->second]);
      r.trial_ids.push_back(d[s]);
      r.draw_slots.push_back(static_cast<int>(s));
    }
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

Spread central(const std::vector<double>& v, double level) {
  Spread s;
  if (v.size() < 2) return s;
  s.lo = quantile(v, 0.5 * (1.0 - level));
  s.hi = quantile(v, 0.5 * (1.0 + level));
  s.half = 0.5 * (s.hi - s.lo);
  return s;
}

SelectionFree selection_free_interval(std::vector<double> ok, int n_total, double level) {
  SelectionFree s;
  ok.erase(std::remove_if(ok.begin(), ok.end(), [](double x) { return !std::isfinite(x); }),
           ok.end());
  s.n_ok = static_cast<int>(ok.size());
  s.n_total = std::max(n_total, s.n_ok);
  if (s.n_total < 2) return s;
  const auto need = static_cast<std::size_t>(std::ceil(level * s.n_total - 1e-9));
  if (need < 2 || ok.size() < need) return s;
  std::sort(ok.begin(), ok.end());
  const std::size_t excess = ok.size() - need;
  const std::size_t drop_lo = excess / 2;
  s.lo = ok[drop_lo];
  s.hi = ok[drop_lo + need - 1];
  s.half = 0.5 * (s.hi - s.lo);
  s.determined = true;
  return s;
}

ProcedureBootstrap bootstrap_procedure(const ProcedureInputs& in, int n_resamples,
                                       std::uint64_t seed) {
  ProcedureBootstrap res;
  res.n_resamples = n_resamples;
  if (n_resamples <= 0) return res;
  const GslErrorsReturned gsl_errors;
  // Windows with fewer than rule.min_sizes sizes at L >= L_min can be acceptable in no
  // resample; they are not refitted (the rule would reject them).
  ProcedureInputs work = in;
  work.candidates.clear();
  work.candidate_index.clear();
  for (std::size_t i = 0; i < in.scan.size(); ++i) {
    const ScanEntry& e = in.scan[i];
    std::set<int> sizes;
    for (const PointTrials& p : in.points)
      if (p.L >= e.L_min) sizes.insert(p.L);
    if (static_cast<int>(sizes.size()) >= in.rule.min_sizes) {
      work.candidates.push_back(e);
      work.candidate_index.push_back(i);
    }
  }
  res.window_diffs.assign(in.scan.size(), {});
  std::vector<OneResample> all(static_cast<std::size_t>(n_resamples));
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n_threads = std::min<unsigned>({hw, 8u, static_cast<unsigned>(n_resamples)});
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n_threads; ++t) {
    pool.emplace_back([&, t] {
      for (std::size_t b = t; b < all.size(); b += n_threads) {
        all[b] = resample_once(work, derive_seed(seed, b));
      }
    });
  }
  for (auto& th : pool) th.join();
  for (const OneResample& r : all) {
    if (!r.ok)
      ++res.failures[r.fail_code == Rejection::none ? "no_headline_window"
                                                    : rejection_code(r.fail_code)];
    if (r.ok) {
      ++res.n_ok;
      res.n_same_window += r.same_window ? 1 : 0;
      for (std::size_t k = 0; k < 3; ++k) res.values[k].push_back(r.v[k]);
    }
    if (r.hh_ok) {
      for (std::size_t k = 0; k < 3; ++k) res.hh[k].push_back(r.hh[k]);
    }
    for (std::size_t c = 0; c < r.diffs.size(); ++c) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (std::isfinite(r.diffs[c][k]))
          res.window_diffs[work.candidate_index[c]][k].push_back(r.diffs[c][k]);
      }
    }
  }
  return res;
}

}  // namespace ys::analysis
