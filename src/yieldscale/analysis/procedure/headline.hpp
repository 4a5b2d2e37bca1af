// The headline estimate of one (geometry, dim): the critical values of the window the rule
// picks (window_rule.hpp), with a statistical uncertainty (bootstrap of the whole procedure,
// bootstrap.hpp), a systematic one (the spread over acceptable windows) and both combined, and
// the warnings a reader must see (docs/analysis-json.md "headline", "warnings").
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/collapse_quality.hpp"
#include "yieldscale/analysis/fit/fss_scan.hpp"
#include "yieldscale/analysis/fit/profile_likelihood.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"
#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/procedure/curvature_sigma_c.hpp"
#include "yieldscale/analysis/procedure/warning.hpp"
#include "yieldscale/analysis/procedure/window_rule.hpp"

namespace ys::analysis {

// value +- stat (half the bootstrap's central 68 % interval, selection-free: the resamples that
// gave no headline count as outside it, bootstrap.hpp selection_free_interval, over n_total
// resamples; n_total < 0: every resample gave one), sys, err = sqrt(stat^2 + sys^2);
// interval_68 = value +- err, interval_95 = value +- sqrt(stat95^2 + (1.96 sys)^2) with stat95
// half the bootstrap's selection-free 95 % interval. `boot68`/`boot95` are the bootstrap's own
// intervals. An interval is NaN (not determined) without a bootstrap, or when too few resamples
// gave a headline for that level.
struct Uncertainty {
  double value = kNaN, stat = kNaN, stat95 = kNaN, sys = kNaN, err = kNaN;
  std::array<double, 2> i68{kNaN, kNaN}, i95{kNaN, kNaN};
  std::array<double, 2> boot68{kNaN, kNaN}, boot95{kNaN, kNaN};
  // A side that the data do not bound inside the searched range (the profile's edge, or nu's
  // physical bound 0): the interval is a one-sided bound there.
  std::array<bool, 2> open68{false, false}, open95{false, false};
};
Uncertainty combine_uncertainty(double value, const std::vector<double>& boot, double sys,
                                int n_total = -1);

// The headline interval is never narrower than the profile likelihood's (issue #32): each
// determined interval becomes the hull of itself, the bootstrap's own interval and the profile's
// (whose open sides it inherits). `lower_bound` (nu: 0) clips the lower end and opens it there.
void widen_to_profile(Uncertainty& u, const Profile1D& p, double lower_bound = -INFINITY);

// Per usable point, parallel to the scan's points: what the warnings check.
struct PointFlags {
  double censored_fraction = 0.0;
  double gof_p = kNaN;  // exponential test p-value (points[].exp_gof.p_value)
};

struct HeadlineInputs {
  std::string label;  // "fss (shear, 2)"
  const std::vector<ScalingPoint>* pts = nullptr;
  const std::vector<PointFlags>* flags = nullptr;
  const std::vector<ScanEntry>* scan = nullptr;
  const WindowChoice* choice = nullptr;
  const ProcedureBootstrap* boot = nullptr;  // null: bootstrap not run
  WindowRule rule;
  std::optional<std::array<double, 3>> reference;  // the paper's values, when there are any
  const HHResult* hh = nullptr;
  std::array<double, 3> hh_err{kNaN, kNaN, kNaN};  // bootstrap errors of the HH minimum
  // The dimension of the nu >= 2/d check (nu_below_bound): the shear cell's d; 0 (no check) for
  // the riverbed, whose size L is the bed's length at a fixed depth.
  int bound_dim = 0;
  // The profile likelihood on the headline window's points (profile_likelihood.hpp); null: none.
  const ProfileResult* profile = nullptr;
  // The model-light Sigma_c (curvature_sigma_c.hpp); null: none.
  const CurvatureEstimate* curvature = nullptr;
  // Every fixed point of the headline's window (window_fixed_points) other than the headline's
  // own; the acceptable ones enter the systematic spread beside the other acceptable windows.
  std::vector<ScanEntry> other_fixed_points;
};

// One critical value of the headline: its uncertainty, the fit's own error, the profile
// likelihood's intervals (when there is a profile) and its status (docs/analysis-plan.md step 5:
// "measured", "interval", "bounded" or "not determined").
struct ValueEstimate {
  Uncertainty u;
  double fit_err = kNaN;
  std::optional<Profile1D> profile;
  std::string status;
};

// One of the headline window's other fixed points; `rejected` is "" when it is acceptable.
struct FixedPointRow {
  ScanEntry entry;
  std::string rejected;
};

struct HeadlineBootstrap {
  int n_resamples = 0, n_ok = 0, n_same_window = 0;
  std::map<std::string, int> failures;  // by rejection code
};

// The headline window refitted with a leading correction to scaling (docs/analysis-json.md
// "correction_to_scaling"). The numbers are set only when `converged`.
struct CorrectionValue {
  double value = kNaN, err = kNaN, shift = kNaN, shift_sd = kNaN;
};
struct CorrectionResult {
  double omega = kNaN;
  int dof = 0;
  bool converged = false;
  std::string reason;  // "" when converged (correction_rejection)
  double c = kNaN, c_err = kNaN, chi2 = kNaN, scale = kNaN, delta_chi2 = kNaN, p_value = kNaN;
  bool significant = false, moves = false;
  std::array<CorrectionValue, 3> values{};
};

// The paper's critical values held fixed on the headline window's points.
struct ReferenceComparison {
  double chi2_fixed = kNaN, chi2_fit = kNaN, scale = kNaN, delta_chi2 = kNaN, p_value = kNaN;
  std::array<double, 3> reference{kNaN, kNaN, kNaN};
};

// The headline estimate (docs/analysis-json.md "headline"). Without a headline window only the
// counts, `rule`, `reason`, `rejections` and `hint` are set.
struct HeadlineEstimate {
  int n_acceptable_windows = 0, n_windows = 0;
  std::string rule;
  std::optional<std::string> reason, hint;
  std::map<std::string, int> rejections;  // without a headline: the windows' rejections by code
  std::optional<ScanEntry> window;        // the headline window
  double window_p_value = kNaN;           // chi2 probability of its fit
  bool consistent = false;
  std::array<ValueEstimate, 3> values{};  // Sigma_c, nu, beta/nu
  std::vector<FixedPointRow> other_fixed_points;
  std::optional<HeadlineBootstrap> bootstrap;
  std::array<double, 9> parameter_correlation{};
  std::optional<WindowId> drift_window;
  std::optional<CorrectionResult> correction;
  std::optional<ReferenceComparison> reference_comparison;
};

// The headline of one (geometry, dim); appends its warnings to `warnings`.
HeadlineEstimate estimate_headline(const HeadlineInputs& in, std::vector<Warning>& warnings);

// The largest correction |c| L_min^-omega a corrected fit may have (the leading term is 1).
inline constexpr double kCorrectionMaxSize = 1.0;

// Why the headline window's correction-to-scaling fit `cf` on the points `sel` is not used ("" when
// it is): not converged (or an error not finite), runaway by the window rule's ranges, or
// |c| L_min^-omega > kCorrectionMaxSize (docs/analysis-json.md "correction_to_scaling").
std::string correction_rejection(const CorrectionFit& cf, const std::vector<ScalingPoint>& sel,
                                 const SigmaRange& range, const WindowRule& rule);

// The rule in words (analysis.json "headline.rule").
std::string headline_rule_text(const WindowRule& rule);

}  // namespace ys::analysis
