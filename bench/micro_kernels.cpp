// Google Benchmark microbenchmarks of the two engine kernels on the periodic bulk of
// bulk_system.hpp (phi = 0.64, N = 4096 and 1e5): the half-list force loop and the neighbour
// rebuild (wrap, spatial sort, cell list, half list). Items are grains.
#include <benchmark/benchmark.h>

#include <numbers>

#include "bulk_system.hpp"
#include "yieldscale/contact/linear_spring.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/contact/pair_kernel.hpp"
#include "yieldscale/neighbor/verlet_list.hpp"

namespace {

ys::System<3> make(long n, ys::Params& p) {
  p.dim = 3;
  const double v_mean = 0.5 * std::numbers::pi / 6.0 * (1.0 + std::pow(p.ratio(), 3));
  return bulk_system(n, std::cbrt(static_cast<double>(n) * v_mean / 0.64), p);
}

void BM_ForceKernel(benchmark::State& state) {
  ys::Params p;
  auto sys = make(state.range(0), p);
  ys::neighbor::VerletList<3> vl(p.ratio(), 0.1, ys::neighbor::ListLayout::engine);
  vl.rebuild(sys);
  const ys::contact::LinearSpring law{p.K()};
  for (auto _ : state)
    benchmark::DoNotOptimize(ys::contact::compute_contact_forces(sys, vl.list(), law));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["pairs_per_grain"] =
      static_cast<double>(vl.list().n_pairs()) / static_cast<double>(state.range(0));
}
BENCHMARK(BM_ForceKernel)->Arg(4096)->Arg(100000);

// The engine's kernel (contact/pair_kernel.hpp): per-pair 1/D_ij cached, flat branchless pass.
// Second argument: pass A fused (0) or batched (1, the law at the kernel's width: the CPU's widest
// or YS_SIMD).
void BM_PairKernel(benchmark::State& state) {
  ys::Params p;
  auto sys = make(state.range(0), p);
  ys::neighbor::VerletList<3> vl(p.ratio(), 0.1, ys::neighbor::ListLayout::engine);
  vl.rebuild(sys);
  const ys::contact::LinearSpring law{p.K()};
  ys::contact::PairKernel<3> kernel;
  kernel.set_pass_a(state.range(1) ? ys::contact::PassA::batched : ys::contact::PassA::fused);
  kernel.prepare(vl.list(), sys.diameter.data(), sys.size(), 1);
  state.SetLabel(state.range(1) ? ys::contact::simd_name(kernel.simd()) : "fused");
  const auto& nl = vl.list();
  for (auto _ : state) {
    benchmark::DoNotOptimize(kernel.evaluate(sys.pos.data(), nl, law, 1));
    const ys::Vec<3>* fv = kernel.pair_force();
    for (std::size_t i = 0; i < sys.size(); ++i) {  // pass B as ShearSim does it
      ys::Vec<3> acc{}, own{};
      for (auto q = kernel.reverse_offset()[i]; q < kernel.reverse_offset()[i + 1]; ++q)
        acc += fv[kernel.reverse_pair()[q]];
      for (auto k = nl.offset[i]; k < nl.offset[i + 1]; ++k) own -= fv[k];
      sys.force[i] = acc + own;
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PairKernel)->Args({4096, 0})->Args({4096, 1})->Args({100000, 0})->Args({100000, 1});

void BM_NeighborRebuild(benchmark::State& state) {
  ys::Params p;
  auto sys = make(state.range(0), p);
  ys::neighbor::VerletList<3> vl(p.ratio(), 0.1, ys::neighbor::ListLayout::engine);
  for (auto _ : state) vl.rebuild(sys);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NeighborRebuild)->Arg(4096)->Arg(100000);

}  // namespace

BENCHMARK_MAIN();
