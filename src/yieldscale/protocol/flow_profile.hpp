// The shear stage's displacement profile by height (docs/boundaries.md), recorded by every
// simple-shear trial: every kSample steps each grain adds kSample dt v_x to the band of its
// height y/h (h the plate's height then) and kSample dt to that band's grain-time. Then
// disp[b] = flux[b] T / count[b] is the mean x displacement of a grain in band b over the stage,
// whatever grain is there (identity-free: the engine swaps identical grains at neighbour
// rebuilds), and disp[b] / plate_dx the profile a linear no-slip flow gives as (b + 1/2)/bands.
// Only reads the state: trajectories are bitwise those of a trial without it.
#pragma once
#include <algorithm>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/protocol/shear_sim.hpp"

namespace ys::protocol {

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

  // {"bands": 8, "disp": [...], "plate_dx": dx}; disp[b] null where no grain ever was.
  nlohmann::json to_json(double stage_time, double plate_dx) const {
    nlohmann::json d = nlohmann::json::array();
    for (int b = 0; b < kBands; ++b)
      d.push_back(count_[b] > 0.0 ? nlohmann::json(flux_[b] * stage_time / count_[b])
                                  : nlohmann::json());
    return {{"bands", kBands}, {"disp", d}, {"plate_dx", plate_dx}};
  }

 private:
  double flux_[kBands] = {};
  double count_[kBands] = {};
};

}  // namespace ys::protocol
