// Microstructure of one MS packing (docs/protocol.md "Measurements at every MS packing"; Clark et al.
// Sec. III B). Definitions, signs and normalisations: docs/microstructure.md.
#pragma once
#include <variant>

#include <nlohmann/json.hpp>

#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/measure/contacts_rattlers.hpp"
#include "yieldscale/measure/stress_fabric.hpp"

namespace ys::measure {

template <int D>
struct Microstructure {
  double H = 0.0;         // plate height above the wall centres
  double V = 0.0;         // L^(d-1) H
  double phi_ms = 0.0;    // grain volume / V
  Tensor<D> sigma{};      // grain-grain contacts only (the paper's tensor)
  Tensor<D> sigma_all{};  // grain-grain + grain-wall + grain-plate contacts (momentum flux)
  Tensor<D> R{};          // fabric, grain-grain contacts, trace = 2 n_contacts_grain / N_g
  Vec<D> plate_force{};   // contact force the grains exert on the plate (sum over plate particles)
  Vec<D> wall_force{};    // contact force the grains exert on the wall
  RattlerInfo rattlers;
  std::size_t n_grains = 0, n_contacts_grain = 0, n_contacts_wall = 0, n_contacts_plate = 0;
};

// The measurement on sys with plate height H and spring constant K. y_period > 0 treats y as
// periodic too (hand-built bulk lattices in the tests; then wall/plate are normally absent).
template <int D>
Microstructure<D> compute_microstructure(const System<D>& sys, double H, double K,
                                         double y_period = 0.0);
// The same with a given contact law (contact_law; the K version is the linear spring).
template <int D>
Microstructure<D> compute_microstructure(const System<D>& sys, double H,
                                         const contact::ContactLaw& law, double y_period = 0.0);

// Flat JSON of numeric scalars (key list in docs/microstructure.md) plus "tensors": full
// row-major arrays of sigma, sigma_all and R.
template <int D>
nlohmann::json to_json(const Microstructure<D>& m);

// What a trial records at an MS packing, of either dimension (protocol::TrialResult); its JSON,
// to_json(const MicroRecord&), is that of the measurement it holds.
using MicroRecord = std::variant<Microstructure<2>, Microstructure<3>>;
nlohmann::json to_json(const MicroRecord& m);

// The measurement at an MS packing: compute_microstructure(sys, plate.x[1], law) with the law of
// p.contact_law and p.K().
template <int D>
Microstructure<D> measure_ms(const System<D>& sys, const dynamics::Plate<D>& plate,
                             const Params& p);
// Its JSON: to_json(measure_ms(sys, plate, p)).
template <int D>
nlohmann::json measure_packing(const System<D>& sys, const dynamics::Plate<D>& plate,
                               const Params& p);

extern template Microstructure<2> compute_microstructure<2>(const System<2>&, double, double,
                                                            double);
extern template Microstructure<3> compute_microstructure<3>(const System<3>&, double, double,
                                                            double);
extern template Microstructure<2> compute_microstructure<2>(const System<2>&, double,
                                                            const contact::ContactLaw&, double);
extern template Microstructure<3> compute_microstructure<3>(const System<3>&, double,
                                                            const contact::ContactLaw&, double);
extern template nlohmann::json to_json<2>(const Microstructure<2>&);
extern template nlohmann::json to_json<3>(const Microstructure<3>&);
extern template Microstructure<2> measure_ms<2>(const System<2>&, const dynamics::Plate<2>&,
                                                const Params&);
extern template Microstructure<3> measure_ms<3>(const System<3>&, const dynamics::Plate<3>&,
                                                const Params&);
extern template nlohmann::json measure_packing<2>(const System<2>&, const dynamics::Plate<2>&,
                                                  const Params&);
extern template nlohmann::json measure_packing<3>(const System<3>&, const dynamics::Plate<3>&,
                                                  const Params&);

}  // namespace ys::measure
