// Synthetic finite-size-scaling data for the analysis tests: exponential trials with
// <g>^-1 = L^(-b) exp(a0 + a1 x + a2 x^2 + a3 x^3) (1 + corr_c L^-corr_omega),
// x = (Sigma - Sigma_c) L^(1/nu); corr_c = 0 (the default) is the exact fitted model.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "yieldscale/analysis/fit/scaling_fit.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"
#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::analysis::testing {

struct Truth {
  double sigma_c, nu, b;
  std::vector<int> sizes{8, 12, 16, 24, 32};
  std::vector<double> X{-0.25, -0.18, -0.11, -0.04, 0.04, 0.11, 0.18, 0.25};
  int trials = 200;
  double corr_c = 0.0, corr_omega = 1.0;  // a correction to scaling, none by default
};

// Polynomial scaled to the data's x range (|x| <= span) so that log<g> changes by ~6 over it.
inline std::array<double, 4> truth_poly(const Truth& t) {
  const double span = 0.25 * t.sigma_c * std::pow(32.0, 1.0 / t.nu);
  return {0.3, -3.0 / span, 0.5 / (span * span), 0.3 / (span * span * span)};
}

inline ScalingParams truth_params(const Truth& t) { return {t.sigma_c, t.nu, t.b, truth_poly(t)}; }

inline std::vector<TrialRecord> synth_records(const Truth& t, std::uint64_t seed,
                                              const char* geometry = "shear", int dim = 2) {
  ResampleRng rng(seed);
  const ScalingParams p = truth_params(t);
  std::vector<TrialRecord> out;
  for (int L : t.sizes) {
    for (double X : t.X) {
      const double sigma = t.sigma_c * (1.0 + X);
      const double mean = std::exp(-correction_model(p, t.corr_c, t.corr_omega, L, sigma));
      for (int i = 0; i < t.trials; ++i) {
        TrialRecord r;
        r.geometry = geometry;
        r.dim = dim;
        r.L = L;
        r.sigma = sigma;
        r.trial = i;
        r.strain = rng.exponential(mean);
        out.push_back(r);
      }
    }
  }
  return out;
}

// The per-point data the fit sees (mean_mle estimator, nothing censored).
inline std::vector<ScalingPoint> synth_points(const Truth& t, std::uint64_t seed) {
  const std::vector<TrialRecord> recs = synth_records(t, seed);
  std::vector<ScalingPoint> pts;
  const std::size_t per = static_cast<std::size_t>(t.trials);
  for (std::size_t k = 0; k < recs.size(); k += per) {
    std::vector<double> g;
    for (std::size_t i = k; i < k + per; ++i) g.push_back(recs[i].strain);
    ScalingPoint q;
    make_scaling_point(recs[k].L, recs[k].sigma,
                       estimate(Estimator::mean_mle, g, std::vector<bool>(per, false)), q);
    pts.push_back(q);
  }
  return pts;
}

}  // namespace ys::analysis::testing
