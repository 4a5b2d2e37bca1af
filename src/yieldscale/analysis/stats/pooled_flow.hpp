// The displacement profile by height of an ensemble of simple-shear trials, and the slips it
// shows (docs/boundaries.md). Each trial records disp[b], the mean x displacement of a grain in
// height band b = floor(bands y/h), and the plate's displacement (protocol/flow_profile.hpp).
// Pooled: u_b = sum_trials disp[b] / sum_trials plate_dx (a displacement-weighted mean, so
// trials that barely moved add little noise). A linear no-slip profile is u_b = y_b = (b+1/2)/bands.
// The slips, as fractions of the plate's displacement, from the two bands next to each boundary
// extrapolated to it (local, so the profile's curvature in flow, from the drag on absolute
// velocities, does not enter them):
//   wall_slip  = u_0 - (u_1 - u_0)/2          (> 0: grains at the wall move, the wall slips),
//   plate_slip = 1 - (u_n + (u_n - u_n-1)/2)  (> 0: the plate moves past the grains under it);
// <= 0 means the boundary carries the grains next to it along (no slip). A straight line fitted
// to all u_b gives nonlinearity = max_b |u_b - line|; deviation = max_b |u_b - y_b|.
#pragma once
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace ys::analysis {

struct FlowSample {
  std::vector<double> disp;  // per band; NaN where no grain was
  double plate_dx = 0.0;
};

struct PooledProfile {
  std::vector<double> y, u;  // band centres y/h, pooled u_b / U
  double wall_slip = 0.0, plate_slip = 0.0, nonlinearity = 0.0, deviation = 0.0;
  double plate_dx = 0.0;  // summed over trials
  int n = 0;              // trials pooled
};

// Empty when no sample has bands or the plate did not move in sum.
std::optional<PooledProfile> pool_profiles(const std::vector<const FlowSample*>& samples);
// Reads a result's "flow_profile" object (protocol::to_json(TrialResult)); false if absent.
bool read_flow_sample(const nlohmann::json& j, FlowSample& out);

}  // namespace ys::analysis
