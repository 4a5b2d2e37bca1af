// Which scan windows may carry the headline estimate, and which one does (issue #13;
// docs/analysis-json.md "headline"). The rule replaces "the good fit with chi2/n closest to 1",
// which picked two-size windows with dof 1-3 whose chi2/n is noise.
//
// A window (X_max, L_min) is acceptable when its fit converged with finite errors, its point
// selection settled, it spans at least `min_sizes` sizes, has at least `min_dof` degrees of
// freedom (as many as the 7 parameters), chi2/n < good_chi2_max, and did not run away
// (Sigma_c inside the sampled Sigma range, nu and beta/nu inside the physical ranges below).
// The headline window is the acceptable window with the most degrees of freedom among those
// that agree with every acceptable neighbour (adjacent X_max at the same L_min, adjacent L_min
// at the same X_max) within `agree_sigmas` standard errors of the less precise of the two, for
// all three critical values; ties go to the larger X_max, then the smaller L_min. When no
// acceptable window has an agreeing acceptable neighbour, the acceptable window with the most
// degrees of freedom is the headline and `consistent` is false (a warning says so).
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/fss_scan.hpp"

namespace ys::analysis {

struct WindowRule {
  int min_sizes = 3;
  int min_dof = kScalingParams;
  double good_chi2_max = 2.5;
  double nu_min = 0.2, nu_max = 10.0;   // outside: nu ran away
  double bn_min = -5.0, bn_max = 10.0;  // outside: beta/nu ran away
  double agree_sigmas = 2.0;
};

struct SigmaRange {
  double lo = kNaN, hi = kNaN;
};
SigmaRange sigma_range(const std::vector<ScalingPoint>& pts);

// Sigma_c outside the sampled range, or nu, beta/nu outside the rule's ranges.
bool is_runaway(const ScalingFit& f, const SigmaRange& range, const WindowRule& rule);

// Why a window is not acceptable, as a code the counts and the report use (issue #33: logic never
// runs on message text); the message is for analysis.json "scan[].rejected".
enum class Rejection {
  none,
  not_fitted,  // dof < 1
  not_converged,
  errors_not_finite,
  not_settled,  // the point selection is not a fixed point
  too_few_sizes,
  too_few_dof,
  chi2_too_large,
  runaway_sigma_c,
  runaway_nu,
  runaway_beta_over_nu,
};
const char* rejection_code(Rejection r);  // "too_few_dof", ...; "" for none
// The counts' phrase: "have too few dof", "ran away", ... (plural subject, "N windows ...").
const char* rejection_phrase(Rejection r);
bool is_runaway(Rejection r);

struct Verdict {
  Rejection code = Rejection::none;
  std::string message;  // "" when acceptable
};
Verdict judge_window(const ScanEntry& e, const std::vector<ScalingPoint>& pts,
                     const SigmaRange& range, const WindowRule& rule);

// "" when the window is acceptable, else why not (judge_window's message).
std::string rejection(const ScanEntry& e, const std::vector<ScalingPoint>& pts,
                      const SigmaRange& range, const WindowRule& rule);

struct WindowChoice {
  std::vector<std::string> reasons;   // per scan entry; "" = acceptable
  std::vector<Rejection> codes;       // per scan entry, parallel to reasons
  std::vector<std::size_t> accepted;  // indices of the acceptable entries
  std::optional<std::size_t> headline;
  bool consistent =
      false;  // the headline agrees with at least one acceptable neighbour, all of them
};

WindowChoice choose_window(const std::vector<ScanEntry>& scan, const std::vector<ScalingPoint>& pts,
                           const WindowRule& rule);

// Systematic part (the spread over the acceptable windows beyond what statistics explains), per
// critical value (Sigma_c, nu, beta/nu):
//   sys^2 = max(0, sum_w (d_w^2 - s_w^2)/s_w^2 / sum_w 1/s_w^2)
// over the other acceptable windows w, with d_w = v_w - v_h the difference from the headline's
// value and s_w its statistical spread: `diff_spread[w][k]` when given (the bootstrap's standard
// deviation of the difference, both windows refitted on every resample), else
// sqrt(|e_w^2 - e_h^2|) from the fit errors (for nested data sets the difference of two fits has
// that variance; Barlow, "Systematic errors: facts and fictions", 2002). Under the model the
// expected excess d_w^2 - s_w^2 is zero, so windows that differ only by noise add nothing on
// average (the excess is not clipped per window, which would bias sys upwards), and precise
// windows weigh more than noisy ones. Zero when the headline is the only acceptable window.
std::array<double, 3> systematic_spread(const std::vector<ScanEntry>& scan, const WindowChoice& c,
                                        const std::vector<std::array<double, 3>>& diff_spread = {});

// The three critical values of a fit, in the order (Sigma_c, nu, beta/nu).
std::array<double, 3> critical_values(const ScalingParams& p);

}  // namespace ys::analysis
