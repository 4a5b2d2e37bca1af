// The engine's force kernel (ShearSim): the half neighbour list evaluated in two passes.
//
// prepare() runs after every neighbour rebuild and stores per pair what does not change between
// rebuilds: the row i, D_ij^2 and 1/D_ij (no per-step division by D_ij, no gather of the
// diameters), and the reverse index (CSR over j of the pairs (i, j), in pair order).
//
// The kernel is generic in the contact law: evaluate() takes any PairLaw (contact/pair_forces.hpp;
// ShearSim passes the one contact_law names) and calls its f_over_r, written once over the
// vector types of contact/simd.hpp, at the SSE2 width of the fused loop, at the width of the
// batched stage and in the scalar tails: the same law, the same IEEE operations everywhere.
//
// Pass A (evaluate): for every pair the force on j, d * law.f_over_r(r, 1/D_ij) with
// d = (x_j - x_i) + shift (bitwise the reference loop's d * law.force_over_r(r, D_ij)), zero for
// non-contacts; flat over
// the pairs, branchless (no mispredicted contact test, no row-end exits), two pairs at a time
// with SSE2 (sqrtpd, divpd: correctly rounded, so SSE2 and scalar lanes agree bitwise). Pure
// stores: no read-modify-write of forces, hence no store-to-load chains between pairs.
// In cache (n <= in_cache_max) with a width (set_simd; default simd_default(): the CPU's widest,
// or YS_SIMD) of AVX2 or AVX-512, pass A runs batched instead: the separations of 256 pairs are
// gathered first, then f/r of the batch is one contiguous pass at that width
// (spring_law_batch.hpp), then d f is stored. The same IEEE operations on the
// same numbers, so the forces are bitwise those of the fused loop (tests/contact, tests/perf).
// Pass B (sum_forces): particle i sums its reverse entries (+f, pair order) and, apart, its own
// row (0 - f ...), and adds the two. Both passes split over threads without changing a single
// addition, so forces are bitwise identical for any thread count (tests/perf).
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "yieldscale/contact/pair_forces.hpp"  // PairLaw
#include "yieldscale/contact/simd.hpp"
#include "yieldscale/contact/spring_law_batch.hpp"
#include "yieldscale/neighbor/neighbor_list.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace ys::contact {

// How pass A runs: automatic (batched in cache with AVX2/AVX-512, else fused), or forced
// (tests compare the two, benchmarks time them); the forces are bitwise the same.
enum class PassA { automatic, fused, batched };

template <int D>
class PairKernel {
 public:
  // Systems up to this many particles keep their pair data in L2 (measured, docs/performance.md):
  // pass A runs batched there when the CPU has AVX2 or AVX-512; above it ShearSim interleaves the
  // passes by blocks of rows and the gathers are prefetched.
  static constexpr std::size_t in_cache_max = 32768;

  // After every rebuild. dia: diameters of all particles.
  void prepare(const neighbor::NeighborList<D>& nl, const double* dia, std::size_t n, int threads) {
    const std::size_t m = nl.n_pairs();
    prefetch_ = n > in_cache_max;
    batched_ = path_ == PassA::automatic ? n <= in_cache_max && simd_ != SimdWidth::sse2
                                         : path_ == PassA::batched;
    row_.resize(m);
    dij2_.resize(m);
    inv_dij_.resize(m);
    fv_.resize(m);
    const std::uint32_t* off = nl.offset.data();
    const std::uint32_t* jj = nl.j.data();
    const long nn = static_cast<long>(n);
    auto body = [&](long i) {
      const double di = dia[i];
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const double dij = 0.5 * (di + dia[jj[k]]);
        row_[k] = static_cast<std::uint32_t>(i);
        dij2_[k] = dij * dij;
        inv_dij_[k] = 1.0 / dij;
      }
    };
    if (threads <= 1) {
      for (long i = 0; i < nn; ++i) body(i);
    } else {
#pragma omp parallel for schedule(static) num_threads(threads)
      for (long i = 0; i < nn; ++i) body(i);
    }
    rev_off_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k) ++rev_off_[jj[k] + 1];
    for (std::size_t i = 0; i < n; ++i) rev_off_[i + 1] += rev_off_[i];
    rev_k_.resize(m);
    std::vector<std::uint32_t> fill(rev_off_.begin(), rev_off_.end() - 1);
    for (std::size_t k = 0; k < m; ++k) rev_k_[fill[jj[k]]++] = static_cast<std::uint32_t>(k);
  }

  // Pass B for particles [p0, p1) (their pairs must be evaluated): calls done(i, F_i) for each,
  // F_i = (sum of +f over the pairs (k, i), pair order) + ((0 - f) - f ... over i's own row).
  // done returns a value >= 0 (or NaN); the result is their maximum, NaN if any was NaN (the MS
  // residual). Kept in a local here, not in the caller's variable: the compiler cannot keep a
  // captured reference in a register across the force stores (it might alias them).
  template <class Done>
  double sum_forces(const neighbor::NeighborList<D>& nl, long p0, long p1, Done&& done) const {
    return prefetch_ ? sum<true>(nl, p0, p1, done) : sum<false>(nl, p0, p1, done);
  }

  // Maximum of values >= 0 where a NaN wins: the IEEE bit patterns of +0 ... +inf order as
  // unsigned integers, and every NaN pattern lies above +inf (branchless, unlike a NaN test).
  static double max_nan_sticky(double a, double b) {
    return std::bit_cast<double>(
        std::max(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)));
  }

  // Pass A: the force on j of every pair into pair_force() (0 for non-contacts), parallel over
  // pairs with threads > 1. Returns the smallest r/D_ij over contacts (1 if none).
  template <PairLaw Law>
  double evaluate(const Vec<D>* pos, const neighbor::NeighborList<D>& nl, const Law& law,
                  int threads) {
    const long m = static_cast<long>(nl.n_pairs());
    if (threads <= 1) return run(pos, nl, law, 0, m);
    double min_ratio = 1.0;
#pragma omp parallel num_threads(threads) reduction(min : min_ratio)
    {
#if defined(_OPENMP)
      const long t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
      const long t = 0, nt = 1;
#endif
      // Even chunk starts, so every pair meets the same (SSE2 or scalar) arithmetic.
      const long chunk = ((m + nt - 1) / nt + 1) & ~1L;
      const long b = std::min(m, t * chunk), e = std::min(m, b + chunk);
      min_ratio = std::min(min_ratio, run(pos, nl, law, b, e));
    }
    return min_ratio;
  }

  // Pass A over pairs [b, e) only (one thread; ShearSim interleaves it with pass B by blocks of
  // rows so the pair forces are summed while still in cache).
  template <PairLaw Law>
  double evaluate_pairs(const Vec<D>* pos, const neighbor::NeighborList<D>& nl, const Law& law,
                        long b, long e) {
    return run(pos, nl, law, b, e);
  }

  // Take effect at the next prepare().
  void set_pass_a(PassA p) { path_ = p; }
  // The width of the batched stage (simd_supported(w) must hold; default simd_default()). With
  // PassA::automatic, sse2 means the fused loop in cache too.
  void set_simd(SimdWidth w) { simd_ = w; }
  bool batched() const { return batched_; }
  SimdWidth simd() const { return simd_; }

  const Vec<D>* pair_force() const { return fv_.data(); }
  const std::uint32_t* row() const { return row_.data(); }
  const std::uint32_t* reverse_offset() const { return rev_off_.data(); }
  const std::uint32_t* reverse_pair() const { return rev_k_.data(); }

 private:
  // Past the caches the gathers of pass A (x_j) and pass B (reverse pair forces) wait on memory;
  // these many entries ahead they are prefetched (measured: docs/performance.md, round 5). In
  // cache, prefetching only costs instructions, so it is off there.
  static constexpr long prefetch_ahead_a = 32;
  static constexpr std::uint32_t prefetch_ahead_b = 24;

  template <bool Prefetch, class Done>
  double sum(const neighbor::NeighborList<D>& nl, long p0, long p1, Done& done) const {
    const Vec<D>* fv = fv_.data();
    const std::uint32_t* off = nl.offset.data();
    const std::uint32_t* roff = rev_off_.data();
    const std::uint32_t* rk = rev_k_.data();
    const std::uint32_t last = roff[nl.offset.size() - 1] > 0 ? roff[nl.offset.size() - 1] - 1 : 0;
    std::uint64_t m = 0;
    for (long i = p0; i < p1; ++i) {
      Vec<D> acc{}, own{};
      for (std::uint32_t q = roff[i]; q < roff[i + 1]; ++q) {
        if constexpr (Prefetch) __builtin_prefetch(&fv[rk[std::min(q + prefetch_ahead_b, last)]]);
        acc += fv[rk[q]];
      }
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) own -= fv[k];
      m = std::max(m, std::bit_cast<std::uint64_t>(done(static_cast<std::size_t>(i), acc + own)));
    }
    return std::bit_cast<double>(m);
  }

  // Pairs [b, e): batched when prepare() chose it, else fused; bitwise the same either way.
  // The law by value into the loops: a local copy, so its constants are not reloaded after every
  // store to the pair forces (which could alias them).
  template <class Law>
  double run(const Vec<D>* pos, const neighbor::NeighborList<D>& nl, const Law law, long b,
             long e) {
    if (batched_) return run_batched(pos, nl, law, b, e);
    return prefetch_ ? run_fused<true>(pos, nl, law, b, e) : run_fused<false>(pos, nl, law, b, e);
  }

  // Pairs [b, e) in one fused loop, two pairs at a time (SSE2): the divider work overlaps the
  // latency of the gathers, which is what counts past the caches or without AVX2.
  template <bool Prefetch, class Law>
  double run_fused(const Vec<D>* pos, const neighbor::NeighborList<D>& nl, const Law& law, long b,
                   long e) {
    const std::uint32_t* jj = nl.j.data();
    const std::uint8_t* img = nl.image.data();
    const Vec<D>* shift = nl.shift;
    const std::uint32_t* row = row_.data();
    const double* dij2 = dij2_.data();
    const double* inv_dij = inv_dij_.data();
    Vec<D>* fv = fv_.data();
    double min_ratio = 1.0;
    long k = b;
#if defined(__SSE2__)
    const __m128d one = _mm_set1_pd(1.0);
    __m128d mr = one;
    const long last = e - 1;
    for (; k + 1 < e; k += 2) {
      const std::uint32_t i0 = row[k], i1 = row[k + 1], j0 = jj[k], j1 = jj[k + 1];
      if constexpr (Prefetch) __builtin_prefetch(&pos[jj[std::min(k + prefetch_ahead_a, last)]]);
      const Vec<D>& s0 = shift[img[k]];
      const Vec<D>& s1 = shift[img[k + 1]];
      __m128d d[D];
      __m128d r2 = _mm_setzero_pd();
      for (int a = 0; a < D; ++a) {
        const __m128d xj = _mm_set_pd(pos[j1][a], pos[j0][a]);
        const __m128d xi = _mm_set_pd(pos[i1][a], pos[i0][a]);
        d[a] = _mm_add_pd(_mm_sub_pd(xj, xi), _mm_set_pd(s1[a], s0[a]));
        r2 = _mm_add_pd(r2, _mm_mul_pd(d[a], d[a]));
      }
      const __m128d id = _mm_loadu_pd(inv_dij + k);
      const __m128d contact = _mm_cmplt_pd(r2, _mm_loadu_pd(dij2 + k));
      // Non-contacts take r2 = 1 (finite; masked out below).
      const __m128d r2c = _mm_or_pd(_mm_and_pd(contact, r2), _mm_andnot_pd(contact, one));
      const __m128d r = _mm_sqrt_pd(r2c);
      const __m128d f = _mm_and_pd(contact, law.f_over_r(simd::D2(r), simd::D2(id)).v);
      mr = _mm_min_pd(
          mr, _mm_or_pd(_mm_and_pd(contact, _mm_mul_pd(r, id)), _mm_andnot_pd(contact, one)));
      const __m128d fx = _mm_mul_pd(d[0], f), fy = _mm_mul_pd(d[1], f);
      _mm_storeu_pd(&fv[k][0], _mm_unpacklo_pd(fx, fy));
      _mm_storeu_pd(&fv[k + 1][0], _mm_unpackhi_pd(fx, fy));
      if constexpr (D == 3) {
        const __m128d fz = _mm_mul_pd(d[2], f);
        _mm_storel_pd(&fv[k][2], fz);
        _mm_storeh_pd(&fv[k + 1][2], fz);
      }
    }
    double lanes[2];
    _mm_storeu_pd(lanes, mr);
    min_ratio = std::min(lanes[0], lanes[1]);
#endif
    for (; k < e; ++k) {
      const Vec<D> d = (pos[jj[k]] - pos[row[k]]) + shift[img[k]];
      const double r2 = norm2(d);
      const bool contact = r2 < dij2[k];
      const double r2c = contact ? r2 : 1.0;
      const double r = std::sqrt(r2c);
      const double f = contact ? law.f_over_r(r, inv_dij[k]) : 0.0;
      if (contact) min_ratio = std::min(min_ratio, r * inv_dij[k]);
      fv[k] = d * f;
    }
    return min_ratio;
  }

  // Pairs [b, e), by batches of `batch` pairs: (1) gather the separations d and r^2 into small
  // stack buffers (SSE2, two pairs at a time), (2) f/r for the whole batch at the kernel's
  // vector width (simd_) (spring_law_batch.hpp: the divider stage, contiguous), (3) the pair forces d f.
  template <class Law>
  double run_batched(const Vec<D>* pos, const neighbor::NeighborList<D>& nl, const Law& law, long b,
                     long e) {
    const std::uint32_t* jj = nl.j.data();
    const std::uint8_t* img = nl.image.data();
    const Vec<D>* shift = nl.shift;
    const std::uint32_t* row = row_.data();
    Vec<D>* fv = fv_.data();
    double min_ratio = 1.0;
    alignas(64) double dbuf[D][batch], r2buf[batch], fbuf[batch];
    for (long c0 = b; c0 < e; c0 += batch) {
      const long n = std::min<long>(batch, e - c0);
      long q = 0;
#if defined(__SSE2__)
      for (; q + 1 < n; q += 2) {
        const long k = c0 + q;
        const std::uint32_t i0 = row[k], i1 = row[k + 1], j0 = jj[k], j1 = jj[k + 1];
        const Vec<D>& s0 = shift[img[k]];
        const Vec<D>& s1 = shift[img[k + 1]];
        __m128d r2 = _mm_setzero_pd();
        for (int a = 0; a < D; ++a) {
          const __m128d xj = _mm_set_pd(pos[j1][a], pos[j0][a]);
          const __m128d xi = _mm_set_pd(pos[i1][a], pos[i0][a]);
          const __m128d d = _mm_add_pd(_mm_sub_pd(xj, xi), _mm_set_pd(s1[a], s0[a]));
          _mm_store_pd(&dbuf[a][q], d);
          r2 = _mm_add_pd(r2, _mm_mul_pd(d, d));
        }
        _mm_store_pd(&r2buf[q], r2);
      }
#endif
      for (; q < n; ++q) {
        const long k = c0 + q;
        const Vec<D> d = (pos[jj[k]] - pos[row[k]]) + shift[img[k]];
        for (int a = 0; a < D; ++a) dbuf[a][q] = d[a];
        r2buf[q] = norm2(d);
      }
      min_ratio = std::min(
          min_ratio, law_f_over_r(simd_, law, r2buf, dij2_.data() + c0, inv_dij_.data() + c0, fbuf,
                                  static_cast<std::size_t>(n)));
      for (long t = 0; t < n; ++t)
        for (int a = 0; a < D; ++a) fv[c0 + t][a] = dbuf[a][t] * fbuf[t];
    }
    return min_ratio;
  }

  static constexpr long batch = 256;  // pairs per batch: buffers of 5 x 2 kB on the stack

  PassA path_ = PassA::automatic;
  SimdWidth simd_ = simd_default();
  bool batched_ = false;
  bool prefetch_ = false;
  std::vector<std::uint32_t> row_;
  std::vector<double> dij2_, inv_dij_;
  std::vector<Vec<D>> fv_;
  std::vector<std::uint32_t> rev_off_, rev_k_;
};

}  // namespace ys::contact
