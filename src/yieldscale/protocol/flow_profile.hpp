// The shear stage's displacement profile by height (docs/boundaries.md), recorded by every
// simple-shear trial: every kSample steps each grain adds kSample dt v_x to the band of its
// height y/h (h the plate's height then) and kSample dt to that band's grain-time. Then
// disp[b] = flux[b] T / count[b] is the mean x displacement of a grain in band b over the stage,
// whatever grain is there (identity-free: the engine swaps identical grains at neighbour
// rebuilds), and disp[b] / plate_dx the profile a linear no-slip flow gives as (b + 1/2)/bands.
// Only reads the state: trajectories are bitwise those of a trial without it.
#pragma once
#include <algorithm>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/protocol/shear_sim.hpp"

namespace ys::protocol {

// A shear stage's profile as a trial records it (TrialResult::flow_profile): the mean x
// displacement of a grain per band over the stage (empty where no grain ever was) and the plate's.
struct FlowProfileRecord {
  int bands = 0;
  std::vector<std::optional<double>> disp;
  double plate_dx = 0.0;
};

// {"bands": 8, "disp": [...], "plate_dx": dx}; disp[b] null where no grain ever was.
inline nlohmann::json to_json(const FlowProfileRecord& f) {
  nlohmann::json d = nlohmann::json::array();
  for (const auto& v : f.disp) d.push_back(v ? nlohmann::json(*v) : nlohmann::json());
  return {{"bands", f.bands}, {"disp", d}, {"plate_dx", f.plate_dx}};
}

class FlowProfile {
 public:
  static constexpr int kBands = 8;
  static constexpr long kSample = 16;  // steps between samples

  template <int D>
  void sample(const ShearSim<D>& s) {
    const auto& sys = s.system();
    const double h = s.plate()->x[1], w = static_cast<double>(kSample) * s.dt();
    if (!(h > 0.0)) return;
    for (std::size_t i = 0; i < sys.n_grains; ++i) {
      const int b = std::clamp(static_cast<int>(kBands * sys.pos[i][1] / h), 0, kBands - 1);
      flux_[b] += w * sys.vel[i][0];
      count_[b] += w;
    }
  }

  // The running sums (flux, then grain-time, per band), for a stage's checkpoint; restore() takes
  // them back (an empty or foreign vector leaves the profile empty).
  std::vector<double> state() const {
    std::vector<double> v(flux_, flux_ + kBands);
    v.insert(v.end(), count_, count_ + kBands);
    return v;
  }
  void restore(const std::vector<double>& v) {
    if (v.size() != 2 * kBands) return;
    std::copy(v.begin(), v.begin() + kBands, flux_);
    std::copy(v.begin() + kBands, v.end(), count_);
  }

  // The record of a stage that lasted stage_time with the plate moved by plate_dx.
  FlowProfileRecord record(double stage_time, double plate_dx) const {
    FlowProfileRecord f{kBands, {}, plate_dx};
    for (int b = 0; b < kBands; ++b)
      f.disp.push_back(count_[b] > 0.0 ? std::optional<double>(flux_[b] * stage_time / count_[b])
                                       : std::nullopt);
    return f;
  }

 private:
  double flux_[kBands] = {};
  double count_[kBands] = {};
};

}  // namespace ys::protocol
