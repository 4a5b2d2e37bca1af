#include "yieldscale/analysis/fit/gp_scaling.hpp"
#include "yieldscale/analysis/output/json_util.hpp"

namespace ys::analysis {

namespace {

nlohmann::json profile_block(const Profile1D& p) {
  return {{"grid", num_array(p.x)},
          {"delta_m2lnL", num_array(p.delta)},
          {"best", num(p.best)},
          {"interval_68", {num(p.i68[0]), num(p.i68[1])}},
          {"interval_95", {num(p.i95[0]), num(p.i95[1])}},
          {"open_68", {p.open_lo68, p.open_hi68}},
          {"open_95", {p.open_lo95, p.open_hi95}}};
}

}  // namespace

nlohmann::json gp_scaling_json(const GpScalingResult& r) {
  return {{"method",
           "Gaussian-process Bayesian scaling (Harada 2011): F ~ GP(mu, t0^2 exp(-dx^2/2t1^2)), "
           "C = K + D R D, mu profiled; profile likelihood of ln L (68 %: delta <= 1, 95 %: "
           "delta <= 3.84)"},
          {"converged", r.converged},
          {"n_points", r.n_points},
          {"n_sizes", r.n_sizes},
          {"correlated", r.correlated},
          {"not_positive_definite", r.not_positive_definite},
          {"sigma_c_range", {num(r.sigma_c_range[0]), num(r.sigma_c_range[1])}},
          {"sigma_c", num(r.ml.sigma_c)},
          {"nu", num(r.ml.nu)},
          {"beta_over_nu", num(r.ml.beta_over_nu)},
          {"hyper",
           {{"t0", num(r.ml.t0)},
            {"t1", num(r.ml.t1)},
            {"mu", num(r.ml.mu)},
            {"nugget", num(r.ml.nugget)}}},
          {"log_likelihood", num(r.log_likelihood)},
          {"at_bound",
           {{"sigma_c", r.at_bound_sigma_c},
            {"nu", r.at_bound_nu},
            {"beta_over_nu", r.at_bound_bn},
            {"t0", r.at_bound_t0},
            {"t1", r.at_bound_t1},
            {"nugget", r.at_bound_nugget}}},
          {"profile",
           {{"sigma_c", profile_block(r.sigma_c)},
            {"nu", profile_block(r.nu)},
            {"beta_over_nu", profile_block(r.beta_over_nu)}}},
          {"n_evaluations", r.n_evaluations}};
}

}  // namespace ys::analysis
