#include "yieldscale/measure/stress_fabric.hpp"

namespace ys::measure {

template <int D>
void accumulate_virial(const std::vector<Contact<D>>& contacts, Tensor<D>& t) {
  for (const auto& c : contacts)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) t[a][b] += c.r[a] * c.f[b];
}

template <int D>
void accumulate_fabric(const std::vector<Contact<D>>& contacts, Tensor<D>& t) {
  for (const auto& c : contacts) {
    const Vec<D> n = c.r * (1.0 / c.dist);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) t[a][b] += n[a] * n[b];
  }
}

template <int D>
Tensor<D> stress_tensor(const std::vector<Contact<D>>& contacts, double V) {
  Tensor<D> t{};
  accumulate_virial<D>(contacts, t);
  return scaled<D>(t, 1.0 / V);
}

template <int D>
Tensor<D> fabric_tensor(const std::vector<Contact<D>>& contacts, std::size_t n_grains) {
  Tensor<D> t{};
  accumulate_fabric<D>(contacts, t);
  return scaled<D>(t, n_grains > 0 ? 2.0 / static_cast<double>(n_grains) : 0.0);
}

template void accumulate_virial<2>(const std::vector<Contact<2>>&, Tensor<2>&);
template void accumulate_virial<3>(const std::vector<Contact<3>>&, Tensor<3>&);
template void accumulate_fabric<2>(const std::vector<Contact<2>>&, Tensor<2>&);
template void accumulate_fabric<3>(const std::vector<Contact<3>>&, Tensor<3>&);
template Tensor<2> stress_tensor<2>(const std::vector<Contact<2>>&, double);
template Tensor<3> stress_tensor<3>(const std::vector<Contact<3>>&, double);
template Tensor<2> fabric_tensor<2>(const std::vector<Contact<2>>&, std::size_t);
template Tensor<3> fabric_tensor<3>(const std::vector<Contact<3>>&, std::size_t);

}  // namespace ys::measure
