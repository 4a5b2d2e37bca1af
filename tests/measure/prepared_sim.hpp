// The preparation stage of one trial, as protocol::prepare runs it, keeping the final live
// ShearSim: tests compare the System rebuilt from the Packing (what shear() integrates) with it.
// It repeats prepare()'s few setup lines on purpose, as an independent reference.
#pragma once
#include <limits>
#include <memory>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/protocol/shear_sim.hpp"
#include "yieldscale/protocol/stage.hpp"

namespace ys::testing_ms {

template <int D>
struct Prepared {
  std::unique_ptr<protocol::ShearSim<D>> sim;
  protocol::StageResult st;
};

template <int D>
Prepared<D> prepare_sim(const Params& p) {
  Rng rng(mix_seed({p.seed, static_cast<std::uint64_t>(D), static_cast<std::uint64_t>(p.L),
                    static_cast<std::uint64_t>(p.trial)}));
  const auto diameters = geometry::grain_diameters(p, rng);
  const double h0 = geometry::sparse_plate_height(p, diameters);
  const auto grains = geometry::place_sparse<D>(p, diameters, h0, rng);
  dynamics::Plate<D> plate;
  System<D> sys = geometry::assemble<D>(p, grains, diameters, 0.0, h0, plate);
  plate.set_load(0.0, 1.0, p.boundary_area());
  Prepared<D> r;
  r.sim = std::make_unique<protocol::ShearSim<D>>(p, std::move(sys), plate);
  const protocol::StageLimits lim{p.f_tol, p.t_max, std::numeric_limits<double>::infinity()};
  r.st = protocol::run_to_ms<D>(*r.sim, lim, {});
  return r;
}

inline Params small_params(int D, int L) {
  Params p;
  p.dim = D;
  p.L = L;
  p.sigma = 0.08;
  p.f_tol = 1e-8;
  p.seed = 1;
  return p;
}

}  // namespace ys::testing_ms
