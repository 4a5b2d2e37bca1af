// Velocity profile of simple shear by height, and the wall's and plate's slip (docs/boundaries.md):
// runs trials (dim, L, Sigma) of the protocol with the keys given, and pools the displacement
// profile every trial records (protocol/flow_profile.hpp, analysis/flow_profile.hpp): the same
// numbers the report's profile figure shows, for any boundary design.
//   shear_profile dim L sigma trials [seed] [gamma_max] [bands=8] [key=value ...]
// prints one JSON line.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/stats/pooled_flow.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/flow_profile.hpp"
#include "yieldscale/protocol/trial.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(
        stderr, "usage: shear_profile dim L sigma trials [seed] [gamma_max] [8] [key=value ...]\n");
    return 2;
  }
  ys::Params p;
  try {
    ys::io::set_param_text(p, "dim", argv[1], "args");
    ys::io::set_param_text(p, "L", argv[2], "args");
    ys::io::set_param_text(p, "sigma", argv[3], "args");
    if (argc > 5) ys::io::set_param_text(p, "seed", argv[5], "args");
    ys::io::set_param_text(p, "gamma_max", argc > 6 ? argv[6] : "2", "args");
    if (argc > 7 && std::atoi(argv[7]) != ys::protocol::FlowProfile::kBands)
      throw ys::io::ConfigError("args: the profile has 8 bands");
    for (int a = 8; a < argc; ++a) {
      const std::string kv = argv[a];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw ys::io::ConfigError("args: expected key=value, got " + kv);
      ys::io::set_param_text(p, kv.substr(0, eq), kv.substr(eq + 1), "args");
    }
    ys::io::validate(p, "args");
  } catch (const ys::io::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const int trials = std::atoi(argv[4]);
  std::vector<ys::analysis::FlowSample> samples;
  int n_ms = 0, n_cens = 0;
  double inertial = 0.0;
  ys::protocol::TrialOptions opt;
  opt.measure = false;
  for (int t = 0; t < trials; ++t) {
    p.trial = t;
    const auto r = ys::protocol::run_trial(p, opt);
    if (r.outcome == ys::protocol::Outcome::failed) continue;
    (r.outcome == ys::protocol::Outcome::ms ? n_ms : n_cens)++;
    inertial += r.shear.mean_inertial;
    ys::analysis::FlowSample s;
    if (r.flow_profile && ys::analysis::read_flow_sample(ys::protocol::to_json(*r.flow_profile), s))
      samples.push_back(s);
  }
  std::vector<const ys::analysis::FlowSample*> ptr;
  for (const auto& s : samples) ptr.push_back(&s);
  const auto pooled = ys::analysis::pool_profiles(ptr);
  const int n = n_ms + n_cens;
  nlohmann::json j = {{"dim", p.dim},
                      {"L", p.L},
                      {"sigma", p.sigma},
                      {"plate_spacing", p.plate_spacing_effective()},
                      {"wall_spacing", p.wall_spacing_effective()},
                      {"bottom_wall", p.bottom_wall_effective()},
                      {"gamma_max", p.gamma_max},
                      {"trials", trials},
                      {"n", n},
                      {"n_ms", n_ms},
                      {"n_censored", n_cens},
                      {"mean_inertial", n ? inertial / n : 0.0}};
  if (pooled) {
    j["mean_plate_dx"] = pooled->plate_dx / pooled->n;
    j["profile"] = pooled->u;
    j["wall_slip"] = pooled->wall_slip;
    j["plate_slip"] = pooled->plate_slip;
    j["nonlinearity"] = pooled->nonlinearity;
    j["deviation"] = pooled->deviation;
  }
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
