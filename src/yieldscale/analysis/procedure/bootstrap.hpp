// Bootstrap of the whole finite-size-scaling procedure (issue #13): resample the trials with
// replacement, paired by packing across the Sigma of each size (resample_paired), recompute
// each point's mean and error with the same estimator, rerun the X_max / L_min scan (every
// window refitted, its point selection iterated, each LM fit started from the data's fit of
// that window) and the window rule (window_rule.hpp), and record the headline (Sigma_c, nu,
// beta/nu) it picks, so the window choice is part of the spread. The Houdayer-Hartmann minimum
// is rerun on each resample's headline window too. Resample b draws from its own stream
// derive_seed(seed, b), so the result depends only on the seed, not on the number of threads.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "yieldscale/analysis/fit/collapse_quality.hpp"
#include "yieldscale/analysis/fit/fss_scan.hpp"
#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/procedure/window_rule.hpp"
#include "yieldscale/analysis/stats/estimator.hpp"

namespace ys::analysis {

struct PointTrials {
  int L;
  double sigma;
  std::vector<double> gammas;
  std::vector<bool> censored;
  // The trial index of each entry (the packing: a campaign shears packing (L, trial) at every
  // Sigma, so the gammas of one trial at neighbouring Sigma are correlated). Empty: unpaired.
  std::vector<int> trial_ids;
  // In a resample (resample_paired): each entry's position in its size's draw, unique, the same
  // for the entries of one draw at every Sigma, so it pairs the points' influences
  // (point_correlation.hpp) where trial_ids repeat. Empty otherwise.
  std::vector<int> draw_slots;
  // Whose packings trial_ids name (TrialRecord::packing_set): points of one size pair only when
  // it is the same.
  int packing_set = 0;
};

// One bootstrap resample of the points' trials, paired by packing: for each size L (and packing
// set), the trial indices present at that L are drawn with replacement once, and every point of
// that L takes
// the draws it has (a point lacking a drawn trial skips it), so the resample keeps the
// correlation between points sheared from the same packings. Points whose trial_ids do not
// match their gammas (none given) are resampled on their own. `out` gets one entry per point.
void resample_paired(const std::vector<PointTrials>& points, ResampleRng& rng,
                     std::vector<PointTrials>& out);

struct ProcedureInputs {
  std::vector<PointTrials> points;  // the usable points of the data, as fitted
  Estimator est = Estimator::mean_mle;
  bool correlated = true;          // each resample's points carry their influences (as the data's)
  double correlation_scale = 1.0;  // ... with this shrinkage (AnalysisOptions)
  ScanOptions scan_options;
  WindowRule rule;
  std::vector<ScanEntry> scan;               // the data's scan (starting values of every window)
  std::vector<ScanEntry> candidates;         // filled by bootstrap_procedure: the windows refitted
  std::vector<std::size_t> candidate_index;  // ... and their indices in `scan`
  double centre = kNaN;                      // the data's scan centre (scan_centre)
  std::optional<std::size_t> headline;       // the data's headline window (index into scan)
  ScalingParams hh_start;                    // used when a resample has no headline
  HHBounds hh_bounds;
};

struct ProcedureBootstrap {
  int n_resamples = 0;
  int n_ok = 0;                               // resamples in which the procedure gave a headline
  int n_same_window = 0;                      // ... in the data's headline window
  std::array<std::vector<double>, 3> values;  // headline (Sigma_c, nu, beta/nu) per ok resample
  // Resamples without a headline, by why the data's headline window was not acceptable in them
  // (rejection_code; "no_headline_window" when the data have none).
  std::map<std::string, int> failures;
  std::array<std::vector<double>, 3> hh;  // HH minimum per resample where it converged
  // Per scan window w (index into the data's scan): v_w - v_h of each resample in which both w
  // and the data's headline window h converged with a settled selection, per critical value.
  // Its spread is the statistical spread of the difference between the two windows.
  std::vector<std::array<std::vector<double>, 3>> window_diffs;
};

ProcedureBootstrap bootstrap_procedure(const ProcedureInputs& in, int n_resamples,
                                       std::uint64_t seed);

// Linear-interpolated quantile (q in [0, 1]) of the values; NaN when empty.
double quantile(std::vector<double> v, double q);

// Central interval at `level` of the values and its half-width.
struct Spread {
  double lo = kNaN, hi = kNaN, half = kNaN;
};
Spread central(const std::vector<double>& v, double level);

// The central interval at `level` of a bootstrap in which `n_total` resamples were drawn and only
// `ok` gave a value (issue #32: no selection in the uncertainty). A resample that gave no value
// counts as lying outside every finite interval, so the interval must hold ceil(level n_total)
// of the ok values: the excess n_ok - that is split between the two tails (the larger half on
// the upper side when it is odd). `determined` is false, and the bounds NaN, when fewer than
// ceil(level n_total) resamples gave a value: then no finite interval has the coverage. With
// every resample ok this is the order-statistic central interval.
struct SelectionFree {
  double lo = kNaN, hi = kNaN, half = kNaN;
  bool determined = false;
  int n_ok = 0, n_total = 0;
};
SelectionFree selection_free_interval(std::vector<double> ok, int n_total, double level);

}  // namespace ys::analysis
