// The engine's kernel (contact/pair_kernel.hpp: passes A and B) against the reference pair loop
// (contact/pair_forces.hpp), particle by particle, for every contact law, every vector width this
// CPU runs, both pass-A paths (fused SSE2 loop, batched stage) and 1 or 2 threads. What the kernel
// outputs: each pair's force (pair_force()), each particle's net force (sum_forces) and the
// smallest r/D_ij over contacts (evaluate's result). The law is the same function at every width
// (contact/simd.hpp) and pass B adds in the reference loop's order, so pair and particle forces
// must be equal exactly, not to a tolerance; only the smallest ratio is formed differently
// (reference: sqrt(min r^2/D_ij^2); kernel: min r/D_ij) and agrees to rounding. The pair energy
// is not a kernel output (the reference loop computes it), so it is checked against -dF/dr per law.
// Also: the Hertzian law's analytic values, and make_law's names.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/contact/pair_kernel.hpp"
#include "yieldscale/contact/spring_law_batch.hpp"
#include "yieldscale/core/rng.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/neighbor/brute_force.hpp"

namespace ys {
namespace {

using contact::PassA;
using contact::SimdWidth;

// n bidisperse grains (1 and 1.4) at random in a periodic box at packing fraction ~0.9: many
// contacts, some deep, and a list with skin so that non-contacts are evaluated too. Odd pair and
// particle counts come with n odd (tails of the SSE2 pairs and of every vector width).
template <int D>
System<D> random_bulk(long n, unsigned long seed) {
  System<D> s;
  const double v_mean =
      D == 2 ? 0.5 * M_PI / 4.0 * (1.0 + 1.4 * 1.4) : 0.5 * M_PI / 6.0 * (1.0 + 1.4 * 1.4 * 1.4);
  s.box.L = std::pow(static_cast<double>(n) * v_mean / 0.9, 1.0 / D);
  s.box.bulk = true;
  Rng rng(seed);
  for (long i = 0; i < n; ++i) {
    Vec<D> x{};
    for (int a = 0; a < D; ++a) x[a] = rng.uniform(0.0, s.box.L);
    const double d = i % 3 == 0 ? 1.4 : 1.0;
    s.add(x, d, 1.0, 1.0, Kind::grain);
  }
  s.n_grains = s.wall_begin = s.plate_begin = s.size();
  return s;
}

std::vector<SimdWidth> widths() {
  std::vector<SimdWidth> w;
  for (SimdWidth c : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512})
    if (contact::simd_supported(c)) w.push_back(c);
  return w;
}

template <int D, class Law>
void kernel_equals_reference(const Law& law, long n, unsigned long seed) {
  System<D> sys = random_bulk<D>(n, seed);
  neighbor::NeighborList<D> nl;
  neighbor::build_brute_force(sys, 1.4 + 0.3, nl, 0.3);
  // Reference: forces, smallest ratio, contacts (and the energy, checked elsewhere).
  const auto ref = contact::compute_contact_forces<true>(sys, nl, law);
  ASSERT_GT(ref.n_contacts, static_cast<std::size_t>(n));  // a dense packing
  ASSERT_GT(nl.n_pairs(), ref.n_contacts);                 // non-contacts in the list too
  const std::size_t m = nl.n_pairs();
  int runs = 0;
  for (SimdWidth w : widths())
    for (PassA path : {PassA::fused, PassA::batched})
      for (int threads : {1, 2}) {
        SCOPED_TRACE(::testing::Message()
                     << Law::name << " " << D << "D " << contact::simd_name(w)
                     << (path == PassA::fused ? " fused" : " batched") << " threads " << threads);
        contact::PairKernel<D> k;
        k.set_simd(w);
        k.set_pass_a(path);
        k.prepare(nl, sys.diameter.data(), sys.size(), threads);
        ASSERT_EQ(k.simd(), w);
        ASSERT_EQ(k.batched(), path == PassA::batched);
        const double min_ratio = k.evaluate(sys.pos.data(), nl, law, threads);
        // Each pair: the reference loop's d * law.force_over_r(r, D_ij), exactly; 0 if apart.
        const Vec<D>* fv = k.pair_force();
        long bad_pairs = 0;
        for (std::size_t i = 0; i < sys.size(); ++i)
          for (std::uint32_t q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
            const std::uint32_t j = nl.j[q];
            const Vec<D> d = (sys.pos[j] - sys.pos[i]) + nl.shift[nl.image[q]];
            const double dij = 0.5 * (sys.diameter[i] + sys.diameter[j]);
            const double r2 = norm2(d);
            const Vec<D> want =
                r2 < dij * dij ? d * law.force_over_r(std::sqrt(r2), dij) : Vec<D>{};
            for (int a = 0; a < D; ++a) bad_pairs += fv[q][a] != want[a];
          }
        EXPECT_EQ(bad_pairs, 0) << "of " << m << " pairs";
        // Each particle's net force (pass B), exactly the reference loop's.
        std::vector<Vec<D>> F(sys.size());
        k.sum_forces(nl, 0, static_cast<long>(sys.size()), [&](std::size_t i, const Vec<D>& f) {
          F[i] = f;
          return norm2(f);
        });
        long bad = 0;
        for (std::size_t i = 0; i < sys.size(); ++i)
          for (int a = 0; a < D; ++a) {
            bad += F[i][a] != sys.force[i][a];
            if (F[i][a] != sys.force[i][a] && bad < 4)
              ADD_FAILURE() << "particle " << i << " axis " << a << ": " << F[i][a] << " vs "
                            << sys.force[i][a];
          }
        EXPECT_EQ(bad, 0);
        EXPECT_NEAR(min_ratio, ref.min_gap_ratio, 4e-16 * ref.min_gap_ratio);
        ++runs;
      }
  EXPECT_GE(runs, 4);
}

template <class T>
class EngineKernel : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(EngineKernel, Dims);

TYPED_TEST(EngineKernel, LinearEqualsReferenceLoop) {
  constexpr int D = TypeParam::value;
  kernel_equals_reference<D>(contact::LinearSpring{1000.0}, 601, 11);
  kernel_equals_reference<D>(contact::LinearSpring{1234.5}, 1001, 12);
}

TYPED_TEST(EngineKernel, HertzEqualsReferenceLoop) {
  constexpr int D = TypeParam::value;
  kernel_equals_reference<D>(contact::HertzSpring{1000.0}, 601, 13);
  kernel_equals_reference<D>(contact::HertzSpring{1234.5}, 1001, 14);
}

// The batched stage alone at every width, for each law: the scalar law's bits on batches of
// every length around the vector widths, with r2 exactly D^2 and NaN (no contact) and r within
// an ulp of D_ij (the Hertzian law's clamp).
template <class Law>
void batch_every_width(const Law& law) {
  std::vector<double> r2, d2, inv_d;
  Rng rng(99);
  for (int q = 0; q < 40; ++q) {
    const double dij = q % 3 == 0 ? 1.0 : q % 3 == 1 ? 1.2 : 1.4;
    d2.push_back(dij * dij);
    inv_d.push_back(1.0 / dij);
    const double r = dij * (0.8 + 0.4 * rng.uniform());
    r2.push_back(q == 7    ? dij * dij
                 : q == 11 ? std::nan("")
                 : q == 13 ? std::nextafter(dij * dij, 0.0)
                           : r * r);
  }
  for (SimdWidth w : widths())
    for (std::size_t n = 0; n <= 19; ++n)
      for (std::size_t start : {std::size_t{0}, std::size_t{1}, std::size_t{21}}) {
        std::vector<double> f(n, -1.0);
        const double mr = contact::law_f_over_r(w, law, r2.data() + start, d2.data() + start,
                                                inv_d.data() + start, f.data(), n);
        double want_mr = 1.0;
        for (std::size_t q = 0; q < n; ++q) {
          const std::size_t k = start + q;
          const bool c = r2[k] < d2[k];
          const double want = c ? law.f_over_r(std::sqrt(r2[k]), inv_d[k]) : 0.0;
          if (c) want_mr = std::min(want_mr, std::sqrt(r2[k]) * inv_d[k]);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(f[q]), std::bit_cast<std::uint64_t>(want))
              << Law::name << " " << contact::simd_name(w) << " n=" << n << " q=" << q;
          EXPECT_TRUE(std::isfinite(f[q]));
        }
        EXPECT_EQ(mr, want_mr) << contact::simd_name(w) << " n=" << n;
      }
}

TEST(LawBatch, EveryWidthGivesTheScalarBits) {
  batch_every_width(contact::LinearSpring{1234.5});
  batch_every_width(contact::HertzSpring{1234.5});
}

// F = K s^(3/2), U = (2/5) K D s^(5/2), s = 1 - r/D, worked by hand; F/r times r gives F; F is
// -dU/dr; zero beyond contact.
TEST(HertzSpring, AnalyticValues) {
  const contact::HertzSpring law{1000.0};
  struct Case {
    double r, dij, f, u;
  };
  // s = 0.01, 0.25, 0.25: s^(3/2) = 1e-3, 1/8, 1/8 and s^(5/2) = 1e-5, 1/32, 1/32.
  const Case cases[] = {{0.99, 1.0, 1.0, 0.4 * 1000.0 * 1e-5},
                        {0.75, 1.0, 125.0, 0.4 * 1000.0 / 32.0},
                        {1.05, 1.4, 125.0, 0.4 * 1000.0 * 1.4 / 32.0}};
  for (const auto& c : cases) {
    EXPECT_NEAR(law.force(c.r, c.dij), c.f, 1e-9 * c.f) << c.r << " " << c.dij;
    EXPECT_NEAR(law.energy(c.r, c.dij), c.u, 1e-9 * c.u);
    EXPECT_NEAR(law.force_over_r(c.r, c.dij) * c.r, c.f, 1e-9 * c.f);
  }
  EXPECT_EQ(law.force(1.0, 1.0), 0.0);
  EXPECT_EQ(law.energy(1.5, 1.4), 0.0);
  for (double dij : {1.0, 1.2, 1.4})
    for (double x : {0.6, 0.8, 0.95, 0.999}) {
      const double r = x * dij, h = 1e-7;
      const double dUdr = (law.energy(r + h, dij) - law.energy(r - h, dij)) / (2 * h);
      EXPECT_NEAR(-dUdr, law.force(r, dij), 1e-6 * law.force(r, dij) + 1e-9);
    }
}

// Every value the contact_law key allows names a law, with the key's default the linear spring.
TEST(ContactLaw, KeyChoicesNameLaws) {
  const io::KeySpec* key = io::find_param_key("contact_law");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(std::get<std::string>(key->get(Params{})), "linear");
  for (const char* name : {"linear", "hertz"}) {
    Params p;
    io::set_param(p, "contact_law", io::Value{std::string(name)}, "test");
    const auto law = contact::make_law(p.contact_law, p.K());
    EXPECT_STREQ(contact::law_name(law), name);
  }
  EXPECT_TRUE(std::holds_alternative<contact::LinearSpring>(contact::make_law("linear", 1.0)));
  EXPECT_THROW(contact::make_law("hooke", 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ys
