// yieldscale campaign plan CAMPAIGN.toml... --budget CPU_HOURS [--add-size L ...] [--step N]
// [--first N] [--max-growth F] [--write DIR]: the next chunk of a study placed where it narrows Sigma_c and nu most
// per CPU-hour (campaign/campaign_plan.hpp), beside the uniform chunk of the same budget; with
// --write, the campaign files that run it.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "yieldscale/campaign/campaign_plan.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {
namespace {

double parse_positive(const std::string& opt, const std::string& v, double hi) {
  std::size_t used = 0;
  double x = std::nan("");
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || !(x > 0.0) || !(x <= hi))
    throw io::ConfigError(fmt::format(
        "command line: {} '{}' is not allowed (allowed: a number, 0 < x <= {})", opt, v, hi));
  return x;
}

std::string sd_text(double x) { return std::isfinite(x) ? fmt::format("{:.3g}", x) : "n/a"; }

void print_plan(const campaign::StudyPlan& s) {
  const auto& p = s.plan;
  std::cout << fmt::format(
      "campaign plan: {} {}D, headline window X_max = {:g}, L >= {}: Sigma_c = {:.4g}, nu = "
      "{:.4g}, beta/nu = {:.4g} (the fit the plan linearises)\n",
      s.geometry, s.dim, s.x_max, s.L_min, s.fit.sigma_c, s.fit.nu, s.fit.beta_over_nu);
  std::cout << fmt::format("{:<28} {:>6} {:>8} {:>8} {:>9} {:>12} {:>10}\n", "campaign", "L_max",
                           "trials", "+ plan", "+ uniform", "CPU-s/trial", "in window");
  for (std::size_t u = 0; u < s.units.size(); ++u) {
    const auto& i = s.units[u];
    std::cout << fmt::format("{:<28} {:>6} {:>8} {:>8} {:>9} {:>12.4g} {:>10}\n",
                             i.name + (i.source.empty() ? " (new)" : ""), i.L_max, i.trials_now,
                             p.planned.add[u], p.uniform.add[u], i.cpu_s_per_trial,
                             i.points_in_window);
  }
  std::cout << fmt::format(
      "predicted sd        now          plan ({:.2f} CPU-h)   uniform ({:.2f} CPU-h)\n",
      p.planned.cost_s / 3600.0, p.uniform.cost_s / 3600.0);
  std::cout << fmt::format("  Sigma_c           {:<12} {:<19} {}\n", sd_text(p.now.sd_sigma_c),
                           sd_text(p.planned.sd_sigma_c), sd_text(p.uniform.sd_sigma_c));
  std::cout << fmt::format("  nu                {:<12} {:<19} {}\n", sd_text(p.now.sd_nu),
                           sd_text(p.planned.sd_nu), sd_text(p.uniform.sd_nu));
  std::cout << "(the Cramer-Rao bound of the headline model on its window; the window rule, fixed "
               "points and a model that misses the data are not in it: docs/campaigns.md "
               "\"Planning the next chunk\")\n";
}

}  // namespace

int plan_command(const std::vector<std::string>& args) {
  campaign::PlanRequest req;
  std::string write_dir;
  bool budget = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool takes = a == "--budget" || a == "--add-size" || a == "--step" || a == "--first" ||
                       a == "--write" || a == "--max-growth";
    if (takes && i + 1 >= args.size())
      throw io::ConfigError(fmt::format("command line: '{}' needs a value", a));
    if (a == "--budget") {
      req.budget_cpu_h = parse_positive(a, args[++i], 1e6);
      budget = true;
    } else if (a == "--add-size") {
      req.add_sizes.push_back(static_cast<int>(parse_positive(a, args[++i], 1000)));
    } else if (a == "--step") {
      req.options.step = static_cast<int>(parse_positive(a, args[++i], 100000));
    } else if (a == "--first") {
      req.options.first_step = static_cast<int>(parse_positive(a, args[++i], 100000));
    } else if (a == "--max-growth") {
      const std::string v = args[++i];
      req.options.max_growth = v == "0" ? 0.0 : parse_positive(a, v, 1e6);
    } else if (a == "--write") {
      write_dir = args[++i];
    } else if (a.rfind("--", 0) == 0) {
      throw io::ConfigError(fmt::format(
          "command line: 'campaign plan' has no option '{}' (allowed: --budget CPU_HOURS, "
          "--add-size L, --step N, --first N, --max-growth F, --write DIR)",
          a));
    } else {
      req.campaign_files.push_back(a);
    }
  }
  if (!budget) throw io::ConfigError("command line: 'campaign plan' needs --budget CPU_HOURS");
  const campaign::StudyPlan s = campaign::plan_study(req);
  print_plan(s);
  if (!write_dir.empty()) {
    for (const auto& f : campaign::write_plan_files(s, write_dir))
      std::cout << "run: yieldscale campaign run " << f << "\n";
  }
  return 0;
}

}  // namespace ys::cli
