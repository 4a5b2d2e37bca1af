#include "yieldscale/campaign/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <zlib.h>
#include <nlohmann/json.hpp>

#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {
namespace {

// Least-squares line log(y) = log_a + e log(L) over the sizes (one size: slope 2, the measured
// growth of the step counts with L below Sigma_c).
PowerLaw fit(const std::map<int, std::pair<double, long>>& by_L) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (const auto& [L, v] : by_L) {
    if (v.second == 0 || !(v.first > 0.0)) continue;
    const double x = std::log(static_cast<double>(L)),
                 y = std::log(v.first / static_cast<double>(v.second));
    sx += x, sy += y, sxx += x * x, sxy += x * y, n += 1;
  }
  PowerLaw p;
  if (n == 0) return p;
  if (n >= 2 && n * sxx - sx * sx > 1e-12) p.exponent = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  p.log_a = (sy - p.exponent * sx) / n;
  return p;
}

// The mean steps where at least kMinMeasured trials measured them.
std::map<int, double> measured(const std::map<int, std::pair<double, long>>& by_L) {
  std::map<int, double> out;
  for (const auto& [L, v] : by_L)
    if (v.second >= kMinMeasured && v.first > 0.0) out[L] = v.first / static_cast<double>(v.second);
  return out;
}

// The steps at one stored Sigma: measured at this L, else the law.
double steps_at(const PowerLaw& law, const std::map<int, double>* meas, int L) {
  if (meas) {
    if (const auto it = meas->find(L); it != meas->end()) return it->second;
  }
  return law.at(L);
}

double interpolate(const std::map<double, PowerLaw>& m,
                   const std::map<double, std::map<int, double>>& meas, double sigma, int L) {
  if (m.empty()) return 0.0;
  auto at = [&](std::map<double, PowerLaw>::const_iterator it) {
    const auto mi = meas.find(it->first);
    return steps_at(it->second, mi != meas.end() ? &mi->second : nullptr, L);
  };
  auto hi = m.lower_bound(sigma);
  if (hi == m.end()) return at(std::prev(hi));
  if (hi == m.begin() || hi->first == sigma) return at(hi);
  const auto lo = std::prev(hi);
  const double w = (sigma - lo->first) / (hi->first - lo->first);
  return (1 - w) * at(lo) + w * at(hi);
}

}  // namespace

double PowerLaw::at(double L) const { return std::exp(log_a + exponent * std::log(L)); }

CostModel::CostModel() {
  // Measured on the project's 2-core development machine with the default boundaries
  // (docs/campaigns.md "Planning"): seconds per particle-step of one thread (the machine
  // loaded, as a campaign loads it), and the step counts' growth with L, e.g. 2D L = 10: 3.5e5
  // preparation steps, 0.7-2.7e5 shear steps from Sigma = 0.05 to 0.2; 3D L = 6: 1.8e5 and
  // 0.6-1.5e5. A store's own trials replace these as soon as it has some.
  PerDim d2, d3, rb;
  d2.sec_per_particle_step = 2.5e-8;
  d2.prep = {std::log(3500.0), 2.0};
  d2.shear[0.0] = {std::log(1500.0), 2.0};
  d3.sec_per_particle_step = 4e-8;
  d3.prep = {std::log(4500.0), 2.0};
  d3.shear[0.0] = {std::log(2500.0), 2.0};
  // The riverbed (N = 5L, its depth fixed): the sedimentation's steps barely grow with L, and a
  // bed's shear steps are set by how far it moves before it stops or is capped. Step counts
  // measured with validation/campaigns/riverbed_causes/base.toml (L = 20 and 40, 50 beds per
  // point, cap 100 D): preparation 37.5e3 / 43.6e3 steps; shear 0.96e5 / 1.92e5 at Sigma' 0.30,
  // 1.79e5 / 5.72e5 at 0.35, 4.66e5 / 12.6e5 at 0.40. The rate is the 2D shear box's (the same
  // kernels). Beyond L = 40 at Sigma' >= 0.35, where most beds reach the cap, the laws overstate
  // the steps (a capped bed's steps follow the cap, not L): calibrate with --from.
  rb.sec_per_particle_step = d2.sec_per_particle_step;
  rb.prep = {std::log(19570.0), 0.217};
  rb.shear[0.30] = {std::log(4820.0), 1.00};
  rb.shear[0.35] = {std::log(1165.0), 1.68};
  rb.shear[0.40] = {std::log(6430.0), 1.43};
  dims_[{"shear", 2}] = d2;
  dims_[{"shear", 3}] = d3;
  dims_[{"riverbed", 2}] = rb;
  // Wall-free shear until its own trials exist: the walled box's constants (the same kernels,
  // the same grains; no boundary particles).
  dims_[{"periodic_shear", 2}] = d2;
  dims_[{"periodic_shear", 3}] = d3;
}

CostModel::CostModel(const std::vector<CostSample>& samples, double gamma_max, double dt_frac)
    : CostModel() {
  std::map<Kind, std::vector<const CostSample*>> by_kind;
  for (const auto& s : samples) by_kind[{s.geometry, s.dim}].push_back(&s);
  for (const auto& [kind, ss] : by_kind) {
    PerDim d = dims_.count(kind) ? dims_[kind] : PerDim{};
    double cpu = 0.0, work = 0.0;  // seconds and particle-steps of the samples
    std::map<int, std::pair<double, long>> prep;
    std::map<double, std::map<int, std::pair<double, long>>> shear;
    for (const CostSample* s : ss) {
      const double steps = static_cast<double>(s->prep_steps + s->shear_steps);
      if (steps > 0 && s->particles > 0 && s->cpu_s > 0) {
        cpu += s->cpu_s;
        work += steps * static_cast<double>(s->particles);
      }
      const double dt_scale = s->dt_frac > 0.0 && dt_frac > 0.0 ? s->dt_frac / dt_frac : 1.0;
      prep[s->L].first += static_cast<double>(s->prep_steps) * dt_scale;
      ++prep[s->L].second;
      // Shear steps at the target cap: a censored trial keeps flowing (steps ~ strain); an MS
      // trial beyond the cap would have been stopped at it.
      double sh = static_cast<double>(s->shear_steps) * dt_scale;
      if (s->censored && s->gamma_max > 0) sh *= gamma_max / s->gamma_max;
      else if (!s->censored && std::abs(s->gamma) > gamma_max) sh *= gamma_max / std::abs(s->gamma);
      auto& cell = shear[s->sigma][s->L];
      cell.first += std::max(sh, 1.0);
      ++cell.second;
    }
    // The ratio of the sums, so the model reproduces the samples' total time (a median would
    // miss the slow tail of a loaded machine).
    if (work > 0.0) d.sec_per_particle_step = cpu / work;
    d.prep = fit(prep);
    d.prep_measured = measured(prep);
    d.shear.clear();
    d.shear_measured.clear();
    for (const auto& [sigma, by_L] : shear) {
      d.shear[sigma] = fit(by_L);
      d.shear_measured[sigma] = measured(by_L);
    }
    d.n = static_cast<long>(ss.size());
    dims_[kind] = d;
  }
}

const CostModel::PerDim& CostModel::at(const Kind& k) const {
  const auto it = dims_.find(k);
  return it != dims_.end() ? it->second : dims_.begin()->second;
}

double CostModel::particles(const Params& p) const { return static_cast<double>(p.n_particles()); }

double CostModel::prep_seconds(const Params& p) const {
  const PerDim& d = at(kind(p));
  return d.sec_per_particle_step * particles(p) * steps_at(d.prep, &d.prep_measured, p.L);
}

double CostModel::shear_seconds(const Params& p) const {
  const PerDim& d = at(kind(p));
  return d.sec_per_particle_step * particles(p) *
         interpolate(d.shear, d.shear_measured, p.sigma, p.L);
}

double CostModel::trial_seconds(const Params& p) const {
  return prep_seconds(p) + shear_seconds(p);
}

long CostModel::samples(const Params& p) const {
  const auto it = dims_.find(kind(p));
  return it != dims_.end() ? it->second.n : 0;
}

std::string CostModel::describe(const Params& p) const {
  const PerDim& d = at(kind(p));
  std::string s = fmt::format(
      "{}D{}: {:.3g} us per particle-step; preparation {:.3g} L^{:.2f} steps; "
      "shear steps",
      p.dim, p.geometry == "shear" ? "" : " " + p.geometry, 1e6 * d.sec_per_particle_step,
      std::exp(d.prep.log_a), d.prep.exponent);
  for (const auto& [sigma, law] : d.shear)
    s += fmt::format(" {}{:.3g} L^{:.2f}",
                     d.shear.size() > 1 ? fmt::format("[Sigma {:g}] ", sigma) : "",
                     std::exp(law.log_a), law.exponent);
  long n_meas = 0;
  for (const auto& [sigma, by_L] : d.shear_measured) n_meas += static_cast<long>(by_L.size());
  if (n_meas)
    s += fmt::format("; the measured mean steps at the {} (Sigma, L) points with >= {} trials",
                     n_meas, kMinMeasured);
  s += d.n ? fmt::format(" (fitted to {} stored trials)", d.n) : " (built-in)";
  return s;
}

std::vector<CostSample> store_cost_samples(const Store& store) {
  std::vector<CostSample> out;
  const nlohmann::json config = store.config();
  Params q;
  for (const char* k : {"geometry", "dim"})
    if (config.contains(k)) {
      if (config[k].is_string()) io::set_param(q, k, config[k].get<std::string>(), "store");
      else io::set_param(q, k, config[k].get<long long>(), "store");
    }
  // Stores made before the spacing keys ran with touching lattices (KeySpec::legacy).
  q.plate_spacing = config.value("plate_spacing", 1.0);
  q.wall_spacing = config.value("wall_spacing", 1.0);
  const double gamma_max = config.value("gamma_max", 10.0);
  const double dt_frac = config.value("dt_frac", 0.05);
  // The MS and censored trials in the order they were stored (the order the fit sums them in).
  TrialQuery which;
  which.finished = true;
  which.with_result = false;
  which.stored_order = true;
  for (const TrialRow& row : store.trials(which)) {
    CostSample s;
    s.dim = row.dim;
    s.L = row.key.L;
    s.sigma = row.key.sigma;
    s.censored = row.censored;
    s.gamma = row.gamma_ms.value_or(std::nan(""));
    s.prep_steps = row.prep_steps.value_or(0);
    s.shear_steps = row.shear_steps.value_or(0);
    s.cpu_s = row.wall_s.value_or(std::nan(""));
    s.gamma_max = gamma_max;
    s.dt_frac = dt_frac;
    s.geometry = q.geometry;
    q.L = s.L;
    q.dim = s.dim;
    s.particles = q.n_particles();
    out.push_back(s);
  }
  return out;
}

std::vector<CostSample> load_cost_samples(const std::string& path) {
  std::vector<CostSample> out;
  auto add = [&](const nlohmann::json& r) {
    const auto& p = r.at("params");
    CostSample s;
    s.dim = p.at("dim").get<int>();
    s.L = p.at("L").get<int>();
    s.sigma = p.at("sigma").get<double>();
    s.gamma_max = p.value("gamma_max", 10.0);
    s.dt_frac = p.value("dt_frac", 0.05);
    s.censored = r.value("censored", false);
    const nlohmann::json g = protocol::strain_ms_of(r);  // gamma_ms or delta_ms
    s.gamma = g.is_number() ? g.get<double>() : 0.0;
    s.prep_steps = r.at("prepare").value("steps", 0L);
    s.shear_steps = r.at("shear").value("steps", 0L);
    s.cpu_s = r.value("wall_s", 0.0);
    Params q;
    for (const char* k : {"dim", "L", "geometry"})
      if (p.contains(k)) {
        if (p[k].is_string()) io::set_param(q, k, p[k].get<std::string>(), path);
        else io::set_param(q, k, p[k].get<long long>(), path);
      }
    for (const char* k : {"plate_spacing", "wall_spacing"})
      if (p.contains(k)) io::set_param(q, k, p[k].get<double>(), path);
      else io::set_param(q, k, 1.0, path);  // stores made before the keys: touching lattices
    s.particles = q.n_particles();
    s.geometry = q.geometry;
    out.push_back(s);
  };
  // A dump (gzip or plain JSONL) or a campaign database.
  std::string head;
  {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) throw io::ConfigError(fmt::format("{}: cannot read", path));
    char buf[16] = {};
    gzread(f, buf, 15);
    head = buf;
    gzclose(f);
  }
  if (head.rfind("SQLite format", 0) == 0) return store_cost_samples(*Store::open(path, true));
  gzFile f = gzopen(path.c_str(), "rb");
  std::string line;
  char buf[65536];
  long n = 0;
  while (gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (line.back() != '\n') continue;
    try {
      const auto r = nlohmann::json::parse(line);
      if (++n == 1 && r.value("format", "") != "yieldscale-dump")
        throw io::ConfigError(
            fmt::format("{}: neither a campaign database nor a dump "
                        "(yieldscale campaign dump)",
                        path));
      if (n > 1 && r.value("status", "") != "failed") add(r);
    } catch (const nlohmann::json::exception& e) {
      gzclose(f);
      throw io::ConfigError(fmt::format("{}:{}: not a dump line ({})", path, n, e.what()));
    }
    line.clear();
  }
  gzclose(f);
  return out;
}

}  // namespace ys::campaign
