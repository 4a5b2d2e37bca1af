#include "yieldscale/measure/microstructure.hpp"

#include <cmath>
#include <limits>

#include "yieldscale/measure/packing_fraction.hpp"

namespace ys::measure {
namespace {

double ratio(double a, double b) {
  return b != 0.0 ? a / b : std::numeric_limits<double>::quiet_NaN();
}

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

template <int D>
void put_tensor(nlohmann::json& j, const std::string& name, const Tensor<D>& t) {
  // Symmetric tensors (central forces): the upper triangle, keys name_xx, name_xy, ...
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) j[name + "_" + axis_name(a) + axis_name(b)] = t[a][b];
}

template <int D>
nlohmann::json tensor_array(const Tensor<D>& t) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : t) a.push_back(row);
  return a;
}

}  // namespace

template <int D>
Microstructure<D> compute_microstructure(const System<D>& sys, double H, double K,
                                         double y_period) {
  return compute_microstructure(sys, H, contact::ContactLaw{contact::LinearSpring{K}}, y_period);
}

template <int D>
Microstructure<D> compute_microstructure(const System<D>& sys, double H,
                                         const contact::ContactLaw& law, double y_period) {
  Microstructure<D> m;
  m.H = H;
  m.V = cell_volume(sys, H);
  m.phi_ms = packing_fraction(sys, H);
  m.n_grains = sys.n_grains;
  const ContactSet<D> c = find_contacts(sys, law, y_period);
  m.n_contacts_grain = c.grain.size();
  m.n_contacts_wall = c.wall.size();
  m.n_contacts_plate = c.plate.size();
  Tensor<D> v{};
  accumulate_virial<D>(c.grain, v);
  m.sigma = scaled<D>(v, 1.0 / m.V);
  accumulate_virial<D>(c.wall, v);
  accumulate_virial<D>(c.plate, v);
  m.sigma_all = scaled<D>(v, 1.0 / m.V);
  m.R = fabric_tensor(c.grain, sys.n_grains);
  for (const auto& k : c.plate) m.plate_force += k.f;  // force on plate particle j from grain i
  for (const auto& k : c.wall) m.wall_force += k.f;
  m.rattlers = find_rattlers(sys.n_grains, c);
  return m;
}

template <int D>
nlohmann::json to_json(const Microstructure<D>& m) {
  nlohmann::json j;
  const auto& s = m.sigma;
  const auto& R = m.R;
  j["H"] = m.H;
  j["phi_ms"] = m.phi_ms;
  put_tensor<D>(j, "sigma", s);
  put_tensor<D>(j, "sigma_all", m.sigma_all);
  put_tensor<D>(j, "R", R);
  j["lambda_x"] = ratio(s[0][0], s[1][1]) - 1.0;
  j["rho_x"] = ratio(R[0][0], R[1][1]) - 1.0;
  if constexpr (D == 3) {
    j["lambda_z"] = ratio(s[2][2], s[1][1]) - 1.0;
    j["rho_z"] = ratio(R[2][2], R[1][1]) - 1.0;
  }
  j["sigma_xy_over_yy"] = ratio(s[0][1], s[1][1]);
  j["sigma_all_xy_over_yy"] = ratio(m.sigma_all[0][1], m.sigma_all[1][1]);
  j["R_xy_over_yy"] = ratio(R[0][1], R[1][1]);
  // Sigma_i = sqrt(4 Sigma^2 + lambda_x^2)/(2 + lambda_x) with the measured Sigma = -s_xy/s_yy:
  // (sigma_1 - sigma_2)/(sigma_1 + sigma_2) of the x-y block, i.e. tau_i/p_i.
  const double Sig = -ratio(s[0][1], s[1][1]);
  const double lx = ratio(s[0][0], s[1][1]) - 1.0;
  j["Sigma_measured"] = Sig;
  j["Sigma_i"] = std::sqrt(4.0 * Sig * Sig + lx * lx) / (2.0 + lx);
  j["Z"] = m.rattlers.Z;
  j["Z_with_boundary"] = m.rattlers.Z_with_boundary;
  j["z_grain_all"] = trace<D>(R);  // 2 n_contacts_grain / N_g, rattlers included
  j["n_grains"] = m.n_grains;
  j["n_rattlers"] = m.rattlers.n_rattlers;
  j["n_contacts_grain"] = m.n_contacts_grain;
  j["n_contacts_wall"] = m.n_contacts_wall;
  j["n_contacts_plate"] = m.n_contacts_plate;
  const double area = m.V / m.H;
  j["plate_traction_x"] = m.plate_force[0] / area;
  j["plate_traction_y"] = m.plate_force[1] / area;
  if constexpr (D == 3) j["plate_traction_z"] = m.plate_force[2] / area;
  j["tensors"] = {{"sigma", tensor_array<D>(s)},
                  {"sigma_all", tensor_array<D>(m.sigma_all)},
                  {"R", tensor_array<D>(R)}};
  return j;
}

nlohmann::json to_json(const MicroRecord& m) {
  return std::visit([](const auto& x) { return to_json(x); }, m);
}

template <int D>
Microstructure<D> measure_ms(const System<D>& sys, const dynamics::Plate<D>& plate,
                             const Params& p) {
  return compute_microstructure(sys, plate.x[1], contact::make_law(p.contact_law, p.K()));
}

template <int D>
nlohmann::json measure_packing(const System<D>& sys, const dynamics::Plate<D>& plate,
                               const Params& p) {
  return to_json(measure_ms(sys, plate, p));
}

template Microstructure<2> compute_microstructure<2>(const System<2>&, double, double, double);
template Microstructure<3> compute_microstructure<3>(const System<3>&, double, double, double);
template Microstructure<2> compute_microstructure<2>(const System<2>&, double,
                                                     const contact::ContactLaw&, double);
template Microstructure<3> compute_microstructure<3>(const System<3>&, double,
                                                     const contact::ContactLaw&, double);
template nlohmann::json to_json<2>(const Microstructure<2>&);
template nlohmann::json to_json<3>(const Microstructure<3>&);
template Microstructure<2> measure_ms<2>(const System<2>&, const dynamics::Plate<2>&,
                                         const Params&);
template Microstructure<3> measure_ms<3>(const System<3>&, const dynamics::Plate<3>&,
                                         const Params&);
template nlohmann::json measure_packing<2>(const System<2>&, const dynamics::Plate<2>&,
                                           const Params&);
template nlohmann::json measure_packing<3>(const System<3>&, const dynamics::Plate<3>&,
                                           const Params&);

}  // namespace ys::measure
