// validation/plan_study: `campaign plan` against the uniform grid on synthetic campaigns of known
// truth (issue #34 item 3; docs/campaigns.md "Planning the next chunk").
//
//   build/validation/plan_study [--seeds 10] [--rounds 4] [--trials0 40] [--max-growth 2]
//                               [--out FILE.md]
//
// A 2D-like study: sizes 8, 12, 16 run at `trials0` trials per point at nine stresses
// 0.07-0.13, the sizes 24 and 32 candidates not run yet; one campaign per size. Trials are
// exponential with the mean of the scaling model (truth Sigma_c = 0.097, nu = 1.3, beta/nu =
// 0.45, a smooth cubic G: not the paper's values), and the trials of one packing are correlated
// across the stresses of its size by a Gaussian copula (rho = 0.7), as a campaign's are. A trial
// costs c L^4 CPU seconds per point (2D: grains ~ L^2, steps ~ L^2). Each round spends the
// initial design's cost again, either as `campaign plan` places it (plan_from_records on the
// study's records and its analysis, analysis plan v1 without bootstrap) or uniformly (every
// point of the five sizes brought to the same trials). After each round the study is analysed
// again; the table gives, per round and strategy, the CPU spent and the median and spread over
// seeds of the headline window's profile-likelihood 68 % widths of Sigma_c and nu (open
// intervals counted apart), the fraction of seeds whose profile interval holds the truth, and
// the median |Sigma_c - truth|. Packing i of size L is the same draw in both strategies, so they
// differ only in where the trials go.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/campaign/campaign_plan.hpp"

namespace {

using namespace ys;
using analysis::ScalingParams;
using analysis::TrialRecord;

constexpr double kTruthSigmaC = 0.097, kTruthNu = 1.3, kTruthBn = 0.45;
const std::vector<double> kSigmas{0.07, 0.08, 0.09, 0.095, 0.10, 0.105, 0.11, 0.12, 0.13};
const std::vector<int> kStart{8, 12, 16}, kNew{20, 24};
constexpr double kRho = 0.7, kCostC = 1e-4;

ScalingParams truth() {
  const double span = 0.3 * kTruthSigmaC * std::pow(32.0, 1.0 / kTruthNu);
  return {kTruthSigmaC,
          kTruthNu,
          kTruthBn,
          {3.2, -3.0 / span, 0.5 / (span * span), 0.3 / (span * span * span)}};
}

double cost_per_trial(int L) {
  return kCostC * std::pow(L, 4.0) * static_cast<double>(kSigmas.size());
}

// The standard normal quantile's inverse: Phi(z), for the copula.
double phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Packing i of size L, the same in every strategy: its strain at every stress.
std::vector<double> packing(std::uint64_t seed, int L, int i) {
  analysis::ResampleRng rng(
      analysis::derive_seed(seed * 1000003 + static_cast<std::uint64_t>(L), i));
  const auto normal = [&] {  // Box-Muller
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  };
  const double common = normal();
  const ScalingParams p = truth();
  std::vector<double> g;
  for (double s : kSigmas) {
    const double z = std::sqrt(kRho) * common + std::sqrt(1.0 - kRho) * normal();
    const double mean = std::exp(-analysis::scaling_model(p, L, s));
    g.push_back(-mean * std::log1p(-std::min(phi(z), 1.0 - 1e-16)));
  }
  return g;
}

std::vector<TrialRecord> records(std::uint64_t seed, const std::map<int, int>& trials) {
  std::vector<TrialRecord> out;
  for (const auto& [L, n] : trials)
    for (int i = 0; i < n; ++i) {
      const auto g = packing(seed, L, i);
      for (std::size_t k = 0; k < kSigmas.size(); ++k) {
        TrialRecord r;
        r.L = L;
        r.sigma = kSigmas[k];
        r.trial = i;
        r.strain = g[k];
        out.push_back(r);
      }
    }
  return out;
}

struct Outcome {
  double cpu_h = 0.0;
  double w_sc = NAN, w_nu = NAN;  // profile 68 % widths (NaN: open or none)
  bool holds = false;             // the profile 68 % interval of Sigma_c holds the truth
  double err_sc = NAN;
  bool fit = false;
};

double width(const nlohmann::json& u, bool& holds, double truth_value) {
  const auto& iv = u["profile_interval_68"];
  const auto& op = u["profile_open_68"];
  if (!iv.is_array() || iv[0].is_null() || iv[1].is_null()) return NAN;
  holds = iv[0].get<double>() <= truth_value && truth_value <= iv[1].get<double>();
  if (op.is_array() && (op[0].get<bool>() || op[1].get<bool>())) return NAN;
  return iv[1].get<double>() - iv[0].get<double>();
}

nlohmann::json analyse(const std::vector<TrialRecord>& recs) {
  analysis::AnalysisOptions opt;
  opt.bootstrap_resamples = 0;
  opt.gof_resamples = 0;
  return analysis::analyze(recs, opt);
}

Outcome measure(const nlohmann::json& a, double cpu_s) {
  Outcome o;
  o.cpu_h = cpu_s / 3600.0;
  const auto& h = a["fss"][0]["headline"];
  if (!h.is_object() || !h["window"].is_object()) return o;
  o.fit = true;
  bool dummy = false;
  o.w_sc = width(h["sigma_c"], o.holds, kTruthSigmaC);
  o.w_nu = width(h["nu"], dummy, kTruthNu);
  if (h["sigma_c"]["value"].is_number())
    o.err_sc = std::abs(h["sigma_c"]["value"].get<double>() - kTruthSigmaC);
  return o;
}

double design_cost(const std::map<int, int>& trials) {
  double c = 0.0;
  for (const auto& [L, n] : trials) c += n * cost_per_trial(L);
  return c;
}

// Uniform: the size with the fewest trials next, a step at a time (a new size 20 at once),
// until the next step does not fit (trial_plan.hpp's uniform design, without needing a fit).
void add_uniform(std::map<int, int>& trials, double budget, int step, int first) {
  for (;;) {
    auto lo = std::min_element(trials.begin(), trials.end(),
                               [](const auto& a, const auto& b) { return a.second < b.second; });
    const int d = lo->second == 0 ? first : step;
    if (d * cost_per_trial(lo->first) > budget) return;
    budget -= d * cost_per_trial(lo->first);
    lo->second += d;
  }
}

void add_planned(std::map<int, int>& trials, const std::vector<TrialRecord>& recs,
                 const nlohmann::json& a, double budget, int step, int first, double max_growth,
                 bool& planned) {
  std::vector<campaign::UnitGrid> grids;
  std::vector<int> fresh;
  for (const auto& [L, n] : trials) {
    if (n == 0) {
      fresh.push_back(L);
      continue;
    }
    grids.push_back({fmt::format("L{}", L), "", "", {L}, kSigmas, cost_per_trial(L)});
  }
  campaign::PlanFit fit;
  try {
    fit = campaign::headline_fit(a, "shear", 2);
  } catch (const std::exception&) {
    planned = false;
    add_uniform(trials, budget, step, first);
    return;
  }
  analysis::PlanOptions po;
  po.budget_s = budget;
  po.step = step;
  po.first_step = first;
  po.max_growth = max_growth;
  const auto cost = [](int L, const std::vector<double>& s) {
    return kCostC * std::pow(L, 4.0) * static_cast<double>(s.size());
  };
  const campaign::StudyPlan s =
      campaign::plan_from_records(recs, fit, "shear", 2, grids, fresh, cost, po);
  planned = true;
  for (std::size_t u = 0; u < s.units.size(); ++u)
    trials[s.units[u].L_max] += s.plan.planned.add[u];
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10, rounds = 4, trials0 = 40;
  double max_growth = 2.0;
  std::string out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::stoi(argv[i + 1]);
    else if (a == "--rounds") rounds = std::stoi(argv[i + 1]);
    else if (a == "--trials0") trials0 = std::stoi(argv[i + 1]);
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--max-growth") max_growth = std::stod(argv[i + 1]);
    else {
      std::cerr << "plan_study: unknown option " << a << "\n";
      return 2;
    }
  }
  std::map<int, int> start;
  for (int L : kStart) start[L] = trials0;
  for (int L : kNew) start[L] = 0;
  const double budget = 2.0 * design_cost(start);
  // results[strategy][round][seed]
  std::vector<std::vector<std::vector<Outcome>>> res(2,
                                                     std::vector<std::vector<Outcome>>(rounds + 1));
  int fallback = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (int strat = 0; strat < 2; ++strat) {
      std::map<int, int> t = start;
      for (int r = 0; r <= rounds; ++r) {
        const auto recs = records(static_cast<std::uint64_t>(seed), t);
        const nlohmann::json a = analyse(recs);
        res[strat][r].push_back(measure(a, design_cost(t)));
        if (r == rounds) break;
        if (strat == 0) {
          bool planned = false;
          add_planned(t, recs, a, budget, 10, 20, max_growth, planned);
          fallback += !planned;
        } else {
          add_uniform(t, budget, 10, 20);
        }
      }
      std::cerr << fmt::format("plan_study: seed {} {} done; trials", seed,
                               strat ? "uniform" : "plan");
      for (const auto& [L, n] : t) std::cerr << fmt::format(" L{}:{}", L, n);
      std::cerr << "\n";
    }
  }
  const auto median = [](std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  std::string md = fmt::format(
      "# campaign plan against the uniform grid (validation/plan_study --seeds {} --rounds {} "
      "--trials0 {} --max-growth {})\n\nTruth Sigma_c {}, nu {}, beta/nu {}; start L = 8, 12, 16 "
      "at {} trials, "
      "candidates 20, 24; each round spends twice the start's {:.3g} CPU-h again (cost 1e-4 L^4 s "
      "per "
      "trial per point). Widths: the headline window's profile-likelihood 68 % interval, median "
      "over the seeds where it is closed (closed / seeds). The plan fell back to uniform (no "
      "headline window) in {} of {} rounds.\n\n"
      "| round | strategy | CPU-h | Sigma_c width (closed) | nu width (closed) | profile 68 % "
      "holds "
      "Sigma_c | median abs(Sigma_c - truth) |\n|---|---|---|---|---|---|---|\n",
      seeds, rounds, trials0, max_growth, kTruthSigmaC, kTruthNu, kTruthBn, trials0,
      budget / 3600.0, fallback, seeds * rounds);
  for (int r = 0; r <= rounds; ++r)
    for (int strat = 0; strat < 2; ++strat) {
      const auto& v = res[strat][r];
      std::vector<double> cpu, wsc, wnu, err;
      int closed_sc = 0, closed_nu = 0, holds = 0;
      for (const auto& o : v) {
        cpu.push_back(o.cpu_h);
        wsc.push_back(o.w_sc);
        wnu.push_back(o.w_nu);
        err.push_back(o.err_sc);
        closed_sc += std::isfinite(o.w_sc);
        closed_nu += std::isfinite(o.w_nu);
        holds += o.holds;
      }
      md += fmt::format("| {} | {} | {:.3g} | {:.3g} ({}/{}) | {:.3g} ({}/{}) | {}/{} | {:.3g} |\n",
                        r, strat ? "uniform" : "plan", median(cpu), median(wsc), closed_sc,
                        v.size(), median(wnu), closed_nu, v.size(), holds, v.size(), median(err));
    }
  std::cout << md;
  if (!out.empty()) std::ofstream(out) << md;
  return 0;
}
