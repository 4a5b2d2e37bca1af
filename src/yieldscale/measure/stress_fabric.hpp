// Stress and fabric tensors of a contact set (Clark et al. Sec. III B, Eqs. stress-tensor and
// fabric-tensor; sign and normalisation in docs/microstructure.md):
//   sigma_ab = (1/V) sum_{contacts, each once} r_a f_b,  r = x_j - x_i,  f = force on j from i,
//   so sigma is positive in compression (sigma_yy = +p, sigma_xy = -tau under the applied load);
//   R_ab = (1/N) sum_{i != j} n_a n_b = (2/N) sum_{contacts, each once} n_a n_b,  n = r/|r|,
//   the paper's ordered-pair sum, so trace R = 2 n_contacts / N (contacts per grain).
#pragma once
#include <array>
#include <vector>

#include "yieldscale/measure/contacts_rattlers.hpp"

namespace ys::measure {

template <int D>
using Tensor = std::array<std::array<double, D>, D>;

// Adds sum r_a f_b over the contacts to t (unnormalised; several sets can be accumulated).
template <int D>
void accumulate_virial(const std::vector<Contact<D>>& contacts, Tensor<D>& t);

// Adds sum n_a n_b over the contacts to t (each contact once, unnormalised).
template <int D>
void accumulate_fabric(const std::vector<Contact<D>>& contacts, Tensor<D>& t);

template <int D>
Tensor<D> scaled(Tensor<D> t, double s) {
  for (auto& row : t)
    for (auto& x : row) x *= s;
  return t;
}

template <int D>
double trace(const Tensor<D>& t) {
  double s = 0.0;
  for (int a = 0; a < D; ++a) s += t[a][a];
  return s;
}

// sigma over the given contacts, volume V.
template <int D>
Tensor<D> stress_tensor(const std::vector<Contact<D>>& contacts, double V);

// R over the given contacts, N grains (paper normalisation: ordered pairs, trace = 2 n_c / N).
template <int D>
Tensor<D> fabric_tensor(const std::vector<Contact<D>>& contacts, std::size_t n_grains);

extern template void accumulate_virial<2>(const std::vector<Contact<2>>&, Tensor<2>&);
extern template void accumulate_virial<3>(const std::vector<Contact<3>>&, Tensor<3>&);
extern template void accumulate_fabric<2>(const std::vector<Contact<2>>&, Tensor<2>&);
extern template void accumulate_fabric<3>(const std::vector<Contact<3>>&, Tensor<3>&);
extern template Tensor<2> stress_tensor<2>(const std::vector<Contact<2>>&, double);
extern template Tensor<3> stress_tensor<3>(const std::vector<Contact<3>>&, double);
extern template Tensor<2> fabric_tensor<2>(const std::vector<Contact<2>>&, std::size_t);
extern template Tensor<3> fabric_tensor<3>(const std::vector<Contact<3>>&, std::size_t);

}  // namespace ys::measure
