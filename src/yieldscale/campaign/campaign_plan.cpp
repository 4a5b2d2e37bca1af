#include "yieldscale/campaign/campaign_plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/cost_model.hpp"
#include "yieldscale/campaign/store_union.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

namespace fs = std::filesystem;
using analysis::TrialRecord;
using analysis::TrialStatus;
using io::ConfigError;

// The strains of each (L, Sigma) point by trial index (MS and censored trials; failed are not data).
using PointTrials = std::map<std::pair<int, double>, std::map<int, double>>;

PointTrials group_trials(const std::vector<TrialRecord>& records) {
  PointTrials out;
  for (const auto& r : records)
    if (r.status != TrialStatus::failed) out[{r.L, r.sigma}][r.trial] = r.strain;
  return out;
}

double coefficient_of_variation(const std::map<int, double>& g) {
  if (g.size() < 2) return 1.0;  // an exponential's
  double m = 0.0, s = 0.0;
  for (const auto& [i, x] : g) m += x;
  m /= static_cast<double>(g.size());
  for (const auto& [i, x] : g) s += (x - m) * (x - m);
  const double sd = std::sqrt(s / static_cast<double>(g.size() - 1));
  return m > 0.0 && sd > 0.0 ? sd / m : 1.0;
}

double pearson(const std::map<int, double>& a, const std::map<int, double>& b) {
  std::vector<std::pair<double, double>> xy;
  for (const auto& [i, x] : a)
    if (const auto j = b.find(i); j != b.end()) xy.emplace_back(x, j->second);
  if (xy.size() < 3) return analysis::kNaN;
  double mx = 0, my = 0;
  for (auto [x, y] : xy) mx += x, my += y;
  const double n = static_cast<double>(xy.size());
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (auto [x, y] : xy)
    sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx), syy += (y - my) * (y - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : analysis::kNaN;
}

// The median correlation between two stresses of one size (their strains paired by packing).
double size_correlation(const PointTrials& pts, int L, const std::vector<double>& sigmas) {
  std::vector<double> r;
  for (std::size_t i = 0; i < sigmas.size(); ++i)
    for (std::size_t j = i + 1; j < sigmas.size(); ++j) {
      const auto a = pts.find({L, sigmas[i]}), b = pts.find({L, sigmas[j]});
      if (a == pts.end() || b == pts.end()) continue;
      const double c = pearson(a->second, b->second);
      if (std::isfinite(c)) r.push_back(c);
    }
  if (r.empty()) return 0.0;
  std::sort(r.begin(), r.end());
  return std::clamp(r[r.size() / 2], 0.0, 0.99);
}

bool in_window(const StudyPlan& s, int L, double sigma) {
  return L >= s.L_min && std::abs(sigma - s.fit.sigma_c) <= s.x_max * s.fit.sigma_c * (1 + 1e-12);
}

// CPU seconds of one more trial at every point of `spec` at the sizes `sizes`, stresses `sigmas`.
double unit_cost(const CostModel& m, const CampaignSpec& spec, const std::vector<int>& sizes,
                 const std::vector<double>& sigmas) {
  double t = 0.0;
  for (int L : sizes) {
    t += m.prep_seconds(spec.trial_params(L, sigmas.front(), 0));
    for (double sg : sigmas) t += m.shear_seconds(spec.trial_params(L, sg, 0));
  }
  return t;
}

// A stored campaign as a unit: its points inside the window, their cv, its sizes' correlation.
analysis::PlanUnit stored_unit(const StudyPlan& s, const UnitGrid& g, const PointTrials& pts,
                               PlannedUnit& info) {
  analysis::PlanUnit u;
  u.name = g.name;
  double n = 0.0;
  int counted = 0;
  for (int L : g.sizes) {
    std::vector<double> window;
    for (double sg : g.sigmas) {
      const auto p = pts.find({L, sg});
      if (p != pts.end()) n += static_cast<double>(p->second.size()), ++counted;
      if (!in_window(s, L, sg) || p == pts.end()) continue;
      u.points.push_back({L, sg, coefficient_of_variation(p->second)});
      window.push_back(sg);
    }
    u.rho[L] = size_correlation(pts, L, window);
  }
  u.trials = counted ? static_cast<int>(std::lround(n / counted)) : 0;
  u.cost_per_trial_s = g.cpu_s_per_trial;
  info.name = g.name;
  info.source = g.source;
  info.db_path = g.db_path;
  info.L_max = *std::max_element(g.sizes.begin(), g.sizes.end());
  info.trials_now = u.trials;
  info.points_in_window = static_cast<int>(u.points.size());
  info.cpu_s_per_trial = g.cpu_s_per_trial;
  return u;
}

// A new size at the window's stresses, with the largest stored size's spread and correlation.
analysis::PlanUnit new_size_unit(const StudyPlan& s, int L, int L_ref, const PointTrials& pts,
                                 const std::map<int, double>& rho_by_L) {
  analysis::PlanUnit u;
  u.name = fmt::format("L{}", L);
  for (double sg : s.window_sigmas) {
    const auto p = pts.find({L_ref, sg});
    u.points.push_back({L, sg, p == pts.end() ? 1.0 : coefficient_of_variation(p->second)});
  }
  const auto r = rho_by_L.find(L_ref);
  u.rho[L] = r == rho_by_L.end() ? 0.0 : r->second;
  return u;
}

}  // namespace

PlanFit headline_fit(const nlohmann::json& a, const std::string& geometry, int dim) {
  const nlohmann::json* found = nullptr;
  for (const auto& f : a.at("fss"))
    if (f.value("dim", 0) == dim && f.value("geometry", "") == geometry) found = &f;
  const auto fail = [&](const std::string& why) {
    throw ConfigError(
        fmt::format("campaign plan: {}: nothing to place the trials by (run a uniform chunk first: "
                    "`campaign run` with more trials)",
                    why));
  };
  if (!found) fail(fmt::format("the study has no {} {}D fit", geometry, dim));
  const nlohmann::json h = found->value("headline", nlohmann::json());
  if (!h.is_object() || !h.contains("window") || !h["window"].is_object())
    fail("the analysis has no headline window");
  const nlohmann::json& w = h["window"];
  if (!w.value("converged", false) || !w["poly"].is_array())
    fail("the headline fit did not converge");
  PlanFit out;
  out.fit.sigma_c = w["sigma_c"].get<double>();
  out.fit.nu = w["nu"].get<double>();
  out.fit.beta_over_nu = w["beta_over_nu"].get<double>();
  for (std::size_t k = 0; k < 4; ++k) out.fit.poly[k] = w["poly"][k].get<double>();
  out.x_max = w["x_max"].get<double>();
  out.L_min = w["L_min"].get<int>();
  return out;
}

StudyPlan plan_from_records(const std::vector<TrialRecord>& records, const PlanFit& fit,
                            const std::string& geometry, int dim,
                            const std::vector<UnitGrid>& stored, const std::vector<int>& add_sizes,
                            const NewSizeCost& new_size_cost,
                            const analysis::PlanOptions& options) {
  StudyPlan s;
  s.geometry = geometry;
  s.dim = dim;
  s.fit = fit.fit;
  s.x_max = fit.x_max;
  s.L_min = fit.L_min;
  const PointTrials pts = group_trials(records);
  std::map<int, double> rho_by_L;
  int L_ref = 0;
  for (const UnitGrid& g : stored) {
    PlannedUnit info;
    s.plan_units.push_back(stored_unit(s, g, pts, info));
    for (const auto& [L, r] : s.plan_units.back().rho) rho_by_L[L] = r;
    for (const auto& q : s.plan_units.back().points)
      if (std::find(s.window_sigmas.begin(), s.window_sigmas.end(), q.sigma) ==
          s.window_sigmas.end())
        s.window_sigmas.push_back(q.sigma);
    if (info.L_max > L_ref) L_ref = info.L_max, s.template_file = g.source;
    s.units.push_back(info);
  }
  std::sort(s.window_sigmas.begin(), s.window_sigmas.end());
  for (int L : add_sizes) {
    for (const UnitGrid& g : stored)
      if (std::find(g.sizes.begin(), g.sizes.end(), L) != g.sizes.end())
        throw ConfigError(fmt::format("campaign plan: --add-size {}: {} already has it", L,
                                      g.source.empty() ? g.name : g.source));
    if (s.window_sigmas.empty())
      throw ConfigError("campaign plan: the headline window holds no stored stress");
    s.plan_units.push_back(new_size_unit(s, L, L_ref, pts, rho_by_L));
    PlannedUnit info;
    info.name = fmt::format("{}-L{}", s.units.empty() ? "plan" : s.units.back().name, L);
    for (const auto& u : s.units)
      if (u.L_max == L_ref) info.name = fmt::format("{}-L{}", u.name, L);
    info.db_path = info.name + ".db";
    info.L_max = L;
    info.points_in_window = static_cast<int>(s.window_sigmas.size());
    info.cpu_s_per_trial = new_size_cost(L, s.window_sigmas);
    s.plan_units.back().cost_per_trial_s = info.cpu_s_per_trial;
    s.units.push_back(info);
  }
  s.plan = analysis::plan_trials(s.fit, s.plan_units, options);
  return s;
}

StudyPlan plan_study(const PlanRequest& req) {
  if (req.campaign_files.empty()) throw ConfigError("campaign plan: needs campaign files");
  if (!(req.budget_cpu_h > 0.0)) throw ConfigError("campaign plan: --budget CPU_HOURS must be > 0");
  std::vector<CampaignSpec> specs;
  std::vector<std::string> dbs;
  for (const auto& f : req.campaign_files) {
    specs.push_back(load_campaign(f));
    if (!fs::exists(specs.back().db_path))
      throw ConfigError(
          fmt::format("campaign plan: {}: its database '{}' does not exist (run it "
                      "first, or import its dump)",
                      f, specs.back().db_path));
    dbs.push_back(specs.back().db_path);
  }
  const StoreUnion study = load_store_union(dbs);
  analysis::AnalysisOptions opt;
  opt.source = study.source;
  opt.sources = study.sources;
  opt.bootstrap_resamples = 0;  // the plan needs the headline fit, not its uncertainty
  const std::string geometry = specs[0].base.geometry;
  const int dim = specs[0].base.dim;
  const PlanFit fit = headline_fit(analysis::analyze(study.records, opt), geometry, dim);
  std::vector<CostSample> samples;
  for (const auto& db : dbs) {
    auto c = load_cost_samples(db);
    samples.insert(samples.end(), c.begin(), c.end());
  }
  const CostModel model(samples, specs[0].base.gamma_max, specs[0].base.dt_frac);
  std::vector<UnitGrid> grids;
  std::size_t largest = 0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const CampaignSpec& sp = specs[i];
    grids.push_back({sp.name, sp.source, sp.db_path, sp.sizes, sp.sigmas,
                     unit_cost(model, sp, sp.sizes, sp.sigmas)});
    if (*std::max_element(sp.sizes.begin(), sp.sizes.end()) >
        *std::max_element(specs[largest].sizes.begin(), specs[largest].sizes.end()))
      largest = i;
  }
  const NewSizeCost cost = [&](int L, const std::vector<double>& sigmas) {
    return unit_cost(model, specs[largest], {L}, sigmas);
  };
  analysis::PlanOptions po = req.options;
  po.budget_s = req.budget_cpu_h * 3600.0;
  return plan_from_records(study.records, fit, geometry, dim, grids, req.add_sizes, cost, po);
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("campaign plan: cannot read '{}'", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text with the top-level `key = ...` line replaced (or, absent, put first).
std::string set_key(const std::string& text, const std::string& key, const std::string& value,
                    const std::string& file) {
  const std::regex line("^" + key + "[ \\t]*=.*$", std::regex::multiline);
  const auto n =
      std::distance(std::sregex_iterator(text.begin(), text.end(), line), std::sregex_iterator());
  if (n > 1)
    throw ConfigError(fmt::format("campaign plan: {}: key '{}' is on {} lines", file, key, n));
  if (n == 0) return key + " = " + value + "\n" + text;
  return std::regex_replace(text, line, key + " = " + value,
                            std::regex_constants::format_first_only);
}

std::string toml_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format("{}", v[i]);
  return s + "]";
}

}  // namespace

std::vector<std::string> write_plan_files(const StudyPlan& s, const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw ConfigError(fmt::format("campaign plan: cannot create the directory '{}'", out_dir));
  std::vector<std::string> written;
  for (std::size_t u = 0; u < s.units.size(); ++u) {
    const int add = s.plan.planned.add[u];
    if (add <= 0) continue;
    const PlannedUnit& info = s.units[u];
    const bool is_new = info.source.empty();
    const std::string from = is_new ? s.template_file : info.source;
    std::string text = read_text(from);
    const std::string trials = std::to_string(info.trials_now + add);
    text = set_key(text, "trials", trials, from);
    if (is_new) {  // the template's comments describe the template, not this file
      text = std::regex_replace(text, std::regex("^#.*\n", std::regex::multiline), "");
      text = set_key(text, "name", fmt::format("\"{}\"", info.name), from);
      text = set_key(text, "L", fmt::format("[{}]", info.L_max), from);
      text = set_key(text, "sigma", toml_list(s.window_sigmas), from);
      text = set_key(text, "db", fmt::format("\"{}\"", info.db_path), from);
    } else {
      text = set_key(text, "db", fmt::format("\"{}\"", fs::absolute(info.db_path).string()), from);
    }
    const std::string path = (fs::path(out_dir) / (info.name + ".toml")).string();
    io::AtomicFile f(path);
    f.stream() << fmt::format("# campaign plan: {} trials per point ({} now + {}), from {}\n",
                              trials, info.trials_now, add, from)
               << text;
    f.commit();
    written.push_back(path);
  }
  return written;
}

}  // namespace ys::campaign
