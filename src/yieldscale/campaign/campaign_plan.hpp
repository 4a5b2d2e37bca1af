// `yieldscale campaign plan`: the next chunk of a study, placed where it informs (issue #34).
// The study is the campaign files given (their databases analysed as one study, as `analyze`
// does with the defaults but no bootstrap); the headline window's fit gives the scaling model,
// the stored trials each point's spread (cv) and each size's correlation between stresses (the
// median Pearson correlation of the strains of one packing at two stresses), the cost model
// (campaign/cost_model.hpp, fitted to the stores) each campaign's CPU seconds per trial per
// point. A campaign file is a unit: raising its `trials` runs one more trial at every one of its
// points, inside the window or not. A new size (--add-size) is a unit of its own, at the
// window's stresses, with the spread and correlation of the largest stored size and the
// preparation and shear costs the model predicts. analysis/trial_plan.hpp places the budget.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/fit/trial_plan.hpp"
#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::campaign {

struct PlanRequest {
  std::vector<std::string> campaign_files;
  double budget_cpu_h = 0.0;
  std::vector<int> add_sizes;  // new sizes, each a new campaign file
  analysis::PlanOptions options;
};

struct PlannedUnit {
  std::string name;     // campaign name (new size: <template>-L<L>)
  std::string source;   // its campaign file ("" for a new size)
  std::string db_path;  // its database
  int L_max = 0;        // its largest size (what the table shows)
  int trials_now = 0;   // trials per point now (new size: 0)
  int points_in_window = 0;
  double cpu_s_per_trial = 0.0;
};

struct StudyPlan {
  std::string geometry;
  int dim = 2;
  analysis::ScalingParams fit;  // the headline window's fit the plan linearises
  double x_max = 0.0;
  int L_min = 0;
  std::vector<double> window_sigmas;  // the stored stresses inside the window
  std::vector<PlannedUnit> units;
  std::vector<analysis::PlanUnit> plan_units;  // what trial_plan saw (parallel to units)
  analysis::TrialPlan plan;
  std::string template_file;  // the campaign file a new size's file is written from
};

// Throws io::ConfigError naming the problem: a campaign whose database does not exist, a study
// without a headline window (nothing to linearise: run a uniform chunk first), a new size already
// in the study.
StudyPlan plan_study(const PlanRequest& req);

// The headline window's fit of an analysis (analysis::analyze's result) for (geometry, dim), or
// io::ConfigError saying there is none to plan from.
struct PlanFit {
  analysis::ScalingParams fit;
  double x_max = 0.0;
  int L_min = 0;
};
PlanFit headline_fit(const nlohmann::json& analysis, const std::string& geometry, int dim);

// What plan_study places, without files: the study's trials and headline fit, each stored unit's
// grid and CPU seconds per trial per point, and the CPU seconds of one trial per point of a new
// size L at the given stresses. Used by plan_study and by validation/plan_study (synthetic
// campaigns of known truth).
struct UnitGrid {
  std::string name, source, db_path;
  std::vector<int> sizes;
  std::vector<double> sigmas;
  double cpu_s_per_trial = 0.0;
};
using NewSizeCost = std::function<double(int L, const std::vector<double>& sigmas)>;
StudyPlan plan_from_records(const std::vector<analysis::TrialRecord>& records, const PlanFit& fit,
                            const std::string& geometry, int dim,
                            const std::vector<UnitGrid>& stored, const std::vector<int>& add_sizes,
                            const NewSizeCost& new_size_cost, const analysis::PlanOptions& options);

// The plan's campaign files: for a campaign with trials to add, its file with `trials = N`
// raised; for a new size, the template's file with name, L, sigma, trials and db set. Written
// to out_dir (created), each through io::AtomicFile; returns the paths.
std::vector<std::string> write_plan_files(const StudyPlan& s, const std::string& out_dir);

}  // namespace ys::campaign
