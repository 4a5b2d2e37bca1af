// What a trial costs, for planning (`campaign estimate`) and for the progress line's time left
// (docs/campaigns.md "Planning"). A trial's CPU time is
//   t = c_d * (N + n_boundary) * (steps_prep + steps_shear)   [c_d: seconds per particle-step]
// with the step counts modelled as power laws in L, per dimension and Sigma:
//   steps_prep  = a_d L^q_d,
//   steps_shear = b_d(Sigma) L^r_d(Sigma) * (censoring at gamma_max: a stored censored trial's
//                 steps scale with gamma_max / its own gamma_max, an MS trial's are cut at
//                 gamma_max / gamma_ms),
// fitted to stored trials (a campaign database or dump of the same geometry, dimension and
// boundaries; the riverbed and simple shear are separate models, as their step counts grow
// differently with L):
// per stored Sigma a least-squares line of log(mean steps) against log L, linear interpolation
// in Sigma between stored values and the nearest outside them. Where a (Sigma, L) point (or,
// for the preparation, a size) has at least kMinMeasured stored trials, their mean steps are
// used instead of the line: above Sigma_c the steps grow faster than a power law (the largest
// stored size sat 1.6x above the line fitted over L = 4-8 in 3D at Sigma = 0.2), and a campaign
// resumed at a size it has begun should be predicted from what that size measured. The line is
// for sizes not run yet. Without calibration data the model is the built-in one measured on
// this project's reference machine (cost_model.cpp).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "yieldscale/io/params.hpp"

namespace ys::campaign {

struct CostSample {                // one stored trial, as the model reads it
  std::string geometry = "shear";  // Params::geometry
  int dim = 2, L = 10;
  double sigma = 0.1, gamma = 0.0, gamma_max = 10.0;
  bool censored = false;
  long particles = 0, prep_steps = 0, shear_steps = 0;
  double cpu_s = 0.0;     // the trial's wall time on one thread
  double dt_frac = 0.05;  // the time step it ran with (steps scale as 1/dt_frac)
};

// Stored trials a (Sigma, L) point needs before its own mean steps replace the power law.
inline constexpr long kMinMeasured = 5;

struct PowerLaw {
  double log_a = 0.0, exponent = 2.0;
  double at(double L) const;
};

class CostModel {
 public:
  // The built-in model (no data): measured constants of docs/campaigns.md "Planning".
  CostModel();
  // Fitted to stored trials, for trials censored at gamma_max and run at dt_frac (each sample's
  // shear steps are rescaled to that cap, and all its steps by its dt_frac / dt_frac: the
  // strain to MS does not depend on the step, docs/validation.md, so the steps go as 1/dt).
  CostModel(const std::vector<CostSample>& samples, double gamma_max, double dt_frac = 0.05);

  // Predicted CPU seconds of one trial with these parameters (including its preparation, which a
  // campaign does once per (L, trial) and shares between the Sigma values: see prep_seconds).
  double trial_seconds(const Params& p) const;
  double prep_seconds(const Params& p) const;
  double shear_seconds(const Params& p) const;
  // Number of stored trials the model was fitted to, for the geometry and dimension of p
  // (0: built-in).
  long samples(const Params& p) const;
  std::string describe(const Params& p) const;  // one line: the fitted constants

 private:
  struct PerDim {
    double sec_per_particle_step = 2e-8;
    PowerLaw prep;
    std::map<double, PowerLaw> shear;  // by Sigma (built-in: one law, the riverbed three)
    // Mean steps where measured (>= kMinMeasured trials): preparation by L, shear by (Sigma, L).
    std::map<int, double> prep_measured;
    std::map<double, std::map<int, double>> shear_measured;
    long n = 0;
  };
  using Kind = std::pair<std::string, int>;  // (geometry, dim)
  static Kind kind(const Params& p) { return {p.geometry, p.dim}; }
  const PerDim& at(const Kind& k) const;
  double particles(const Params& p) const;
  std::map<Kind, PerDim> dims_;
};

// Trials of a campaign database or dump file as cost samples.
std::vector<CostSample> load_cost_samples(const std::string& path);
class Store;
// The trials of an open store (its columns and configuration, no result JSON is parsed).
std::vector<CostSample> store_cost_samples(const Store& store);

}  // namespace ys::campaign
