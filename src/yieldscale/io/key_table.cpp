#include "yieldscale/io/key_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "yieldscale/io/memory_estimate.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::io {
namespace {

std::string fmt_num(double x) { return fmt::format("{:g}", x); }

template <class T>
KeySpec real_key(std::string name, T Params::*m, double lo, double hi, bool lo_open, bool hi_open,
                 std::string doc, bool physics = true) {
  std::string allowed = fmt::format("real, {} {} {} {} {}", fmt_num(lo), lo_open ? "<" : "<=", name,
                                    hi_open ? "<" : "<=", fmt_num(hi));
  return KeySpec{
      name,
      "real",
      allowed,
      std::move(doc),
      physics,
      [=](Params& p, const Value& v) {
        double x;
        if (auto* d = std::get_if<double>(&v)) x = *d;
        else if (auto* i = std::get_if<long long>(&v)) x = static_cast<double>(*i);
        else return false;
        if (!std::isfinite(x) || (lo_open ? x <= lo : x < lo) || (hi_open ? x >= hi : x > hi))
          return false;
        p.*m = x;
        return true;
      },
      [=](const Params& p) { return Value{static_cast<double>(p.*m)}; },
      std::nullopt,
      {}};
}

template <class T>
KeySpec int_key(std::string name, T Params::*m, long long lo, long long hi, std::string doc,
                bool physics = true) {
  std::string allowed = fmt::format("integer, {} <= {} <= {}", lo, name, hi);
  return KeySpec{name,
                 "integer",
                 allowed,
                 std::move(doc),
                 physics,
                 [=](Params& p, const Value& v) {
                   auto* i = std::get_if<long long>(&v);
                   if (!i || *i < lo || *i > hi) return false;
                   p.*m = static_cast<T>(*i);
                   return true;
                 },
                 [=](const Params& p) { return Value{static_cast<long long>(p.*m)}; },
                 std::nullopt,
                 {}};
}

KeySpec narrowed(KeySpec k, std::string why) {
  k.why = std::move(why);
  return k;
}

KeySpec choice_key(std::string name, std::string Params::*m, std::vector<std::string> choices,
                   std::string doc) {
  std::string allowed = "one of";
  for (const auto& c : choices) allowed += " '" + c + "'";
  return KeySpec{name,
                 "string",
                 allowed,
                 std::move(doc),
                 true,
                 [=](Params& p, const Value& v) {
                   auto* s = std::get_if<std::string>(&v);
                   if (!s) return false;
                   for (const auto& c : choices)
                     if (c == *s) {
                       p.*m = *s;
                       return true;
                     }
                   return false;
                 },
                 [=](const Params& p) { return Value{p.*m}; },
                 std::nullopt,
                 {}};
}

std::vector<KeySpec> make_keys() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<KeySpec> k;
  k.push_back(choice_key("geometry", &Params::geometry, {"shear", "riverbed", "periodic_shear"},
                         "system geometry: 'shear' = stress-controlled simple shear, 'riverbed' = "
                         "2D bed under gravity and a fluid shear flow (N = 5L, half small), "
                         "'periodic_shear' = wall-free simple shear (Lees-Edwards cell whose tilt "
                         "and height the stress drives)"));
  k.push_back(int_key("dim", &Params::dim, 2, 3, "spatial dimension"));
  k.push_back(int_key("L", &Params::L, 2, 4096, "box edge in small diameters, N = L^dim grains"));
  k.push_back(real_key("sigma", &Params::sigma, 0.0, 10.0, false, false, "Sigma = tau/p"));
  k.push_back(narrowed(
      real_key("kappa", &Params::kappa, 1.0, 1e8, false, false, "K/(p D^(d-1)) [1000]"),
      "below 1 the load p alone presses grains into each other by about a diameter (a trial "
      "fails at half); above 1e8 dt ~ 1e-5 and a stage of t ~ 1e3 needs ~1e8 steps"));
  k.push_back(narrowed(
      real_key("Gamma", &Params::Gamma, 1e-3, 1e4, false, false, "B/sqrt(m p D^(d-2)) [5]"),
      "below 1e-3 the grains ring for ~1e3 t_c per unit of damping time before MS; above 1e4 "
      "dt B/2m exceeds 1 at any allowed dt (checked with dt_frac and kappa: the explicit half "
      "kick would reverse velocities)"));
  k.push_back(real_key("size_ratio", &Params::size_ratio, 0.0, 10.0, false, false,
                       "D_large/D_small; 0 = paper's (1.4 in 2D, 1.2 in 3D)"));
  k.push_back(real_key("small_fraction", &Params::small_fraction, 0.0, 1.0, false, false,
                       "number fraction of small grains [2/3]"));
  k.push_back(choice_key("drag_scaling", &Params::drag_scaling, {"uniform", "diameter", "mass"},
                         "B_i = B x (1 | D_i/D | m_i/m)"));
  k.push_back(choice_key("grain_drag", &Params::grain_drag, {"lab", "affine"},
                         "periodic_shear only: the grains' drag -B v ('lab', the walled "
                         "geometries' drag: their wall is at rest), or -B (v - u(y)) relative to "
                         "the cell's affine flow u = V y/H ('affine')"));
  k.push_back(choice_key("contact_law", &Params::contact_law, {"linear", "hertz"},
                         "'linear' = F = K (1 - r/D_ij); 'hertz' = F = K (1 - r/D_ij)^(3/2) "
                         "(contact/contact_law.hpp)"));
  {
    KeySpec b = choice_key("bottom_wall", &Params::bottom_wall, {"rough", "no_slip"},
                           "'rough' = the fixed small disks only; 'no_slip' = also no tangential "
                           "motion of a grain while it touches them [rough for shear, no_slip "
                           "for the riverbed, as in the paper]");
    b.get = [](const Params& p) { return Value{p.bottom_wall_effective()}; };  // resolved
    k.push_back(std::move(b));
  }
  for (auto [name, member, what] :
       {std::tuple{"plate_spacing", &Params::plate_spacing, "plate"},
        std::tuple{"wall_spacing", &Params::wall_spacing, "bottom wall"}}) {
    const bool plate = std::string(name) == "plate_spacing";
    KeySpec b = real_key(
        name, member, 0.0, 4.0, false, true,
        fmt::format(
            "centre spacing of the {}'s small particles (units D; the largest L/n <= it is used; "
            "0 = the measured no-slip default ({:g} in 2D, {:g} in 3D{}); 1 = "
            "touching particles, the geometry before this key (docs/boundaries.md)",
            what, plate ? Params::default_plate_spacing(2) : Params::default_wall_spacing(2),
            plate ? Params::default_plate_spacing(3) : Params::default_wall_spacing(3),
            plate ? "" : "; riverbed 1"));
    if (plate)
      b.get = [](const Params& p) { return Value{p.plate_spacing_effective()}; };  // resolved
    else b.get = [](const Params& p) { return Value{p.wall_spacing_effective()}; };
    b.legacy = Value{1.0};
    k.push_back(std::move(b));
  }
  k.push_back(
      real_key("fluid_height", &Params::fluid_height, 0.0, inf, true, true,
               "riverbed: height H above the wall centres where the fluid moves at v0 "
               "(force B v0 y/H) [5]; sedimented beds' surface: about 7.45 (docs/validation.md)"));
  k.push_back(real_key("fluid_origin", &Params::fluid_origin, 0.0, inf, false, true,
                       "riverbed: height y0 above the wall centres where the fluid is at rest "
                       "(force B v0 (y - y0)/H, none below y0) [0]; 0.5 = the wall disks' tops "
                       "(docs/validation.md)"));
  k.push_back(narrowed(real_key("f_tol", &Params::f_tol, 1e-12, 1.0, false, true,
                                "MS tolerance on every net force, units p D^(d-1)"),
                       "below 1e-12 the tolerance is under the round-off of a sum of contact "
                       "forces (also checked against kappa: f_tol >= 1e3 kappa eps)"));
  k.push_back(narrowed(real_key("dt_frac", &Params::dt_frac, 1e-4, 0.2, false, false,
                                "time step as a fraction of t_c = pi sqrt(m_eff/K)"),
                       "below 1e-4 a stage needs > 500x the default's steps for the same "
                       "simulated time (the time step converges at 0.025, docs/validation.md)"));
  k.push_back(narrowed(real_key("gamma_max", &Params::gamma_max, 0.0, 1e4, true, false,
                                "shear strain at which a trial is censored [10]"),
                       "a packing still flowing after 1e4 strains has yielded; a larger cap "
                       "only costs time"));
  k.push_back(real_key("sigma_step", &Params::sigma_step, 0.0, 10.0, false, false,
                       "incremental protocol: Sigma raised from 0 in steps of this size, each run "
                       "to MS, strain summed (paper Sec. II); 0 = Sigma applied at once [0]"));
  k.push_back(narrowed(real_key("t_max", &Params::t_max, 0.0, 1e9, true, false,
                                "simulated time per stage at which a trial is censored"),
                       "1e9 is ~3e11 steps at the default dt (weeks of one core); beyond it "
                       "the stage clock t += dt also loses the last digits of dt"));
  k.push_back(int_key("max_steps", &Params::max_steps, 0, 1000000000000000LL,
                      "steps per stage at which a trial is censored; 0 = no limit [0]"));
  k.push_back(real_key("max_wall_s", &Params::max_wall_s, 0.0, 1e9, false, false,
                       "wall-clock seconds per stage at which a trial is censored; 0 = no limit "
                       "[0]; such a stop depends on the machine, so it is not reproducible"));
  k.push_back(int_key("seed", &Params::seed, 0, std::numeric_limits<long long>::max(),
                      "random seed (with dim, L, trial it fixes the initial packing)", false));
  k.push_back(int_key("trial", &Params::trial, 0, std::numeric_limits<int>::max(),
                      "trial index within a (Sigma, L) point", false));
  k.push_back(
      narrowed(real_key("skin", &Params::skin, 0.01, 0.5, false, false,
                        "Verlet-list skin, units D (numerics: changes summation order only)"),
               "below 0.01 D the neighbour list is rebuilt nearly every step"));
  k.push_back(narrowed(real_key("prep_phi", &Params::prep_phi, 0.01, 0.5, false, false,
                                "packing fraction of the sparse random start of the preparation"),
                       "below 0.01 the sparse start is > 25x taller than the default's and the "
                       "preparation is mostly free fall"));
  return k;
}

[[noreturn]] void unknown_key(const std::string& key, const std::string& where) {
  throw ConfigError(fmt::format("{}: unknown key '{}' (did you mean '{}'?)", where, key,
                                closest(key, param_key_names())));
}

std::string show(const Value& v) {
  if (auto* s = std::get_if<std::string>(&v)) return "'" + *s + "'";
  if (auto* d = std::get_if<double>(&v)) return fmt_num(*d);
  return std::to_string(std::get<long long>(v));
}

}  // namespace

const std::vector<KeySpec>& param_keys() {
  static const std::vector<KeySpec> keys = make_keys();
  return keys;
}

std::vector<std::string> param_key_names() {
  std::vector<std::string> n;
  for (const auto& k : param_keys()) n.push_back(k.name);
  return n;
}

const KeySpec* find_param_key(const std::string& name) {
  for (const auto& k : param_keys())
    if (k.name == name) return &k;
  return nullptr;
}

void set_param(Params& p, const std::string& key, const Value& v, const std::string& where) {
  const KeySpec* spec = find_param_key(key);
  if (!spec) unknown_key(key, where);
  if (!spec->set(p, v))
    throw ConfigError(fmt::format("{}: key '{}' = {} is not allowed (allowed: {}{})", where, key,
                                  show(v), spec->allowed,
                                  spec->why.empty() ? "" : "; " + spec->why));
}

void set_param_text(Params& p, const std::string& key, const std::string& text,
                    const std::string& where) {
  const KeySpec* spec = find_param_key(key);
  if (!spec) unknown_key(key, where);
  Value v = text;
  if (spec->type != "string") {
    std::size_t used = 0;
    bool ok = !text.empty();
    try {
      if (spec->type == "integer") {
        v = std::stoll(text, &used);
      } else {
        v = std::stod(text, &used);
      }
    } catch (const std::out_of_range&) {
      // A number, but not representable: name that rather than "not a number".
      throw ConfigError(fmt::format("{}: key '{}' = '{}' is {} (allowed: {}{})", where, key, text,
                                    spec->type == "integer"
                                        ? "beyond the 64-bit integer range"
                                        : "outside the range of a double (it over- or underflows)",
                                    spec->allowed, spec->why.empty() ? "" : "; " + spec->why));
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used != text.size())
      throw ConfigError(fmt::format("{}: key '{}' = '{}' is not {} (allowed: {})", where, key, text,
                                    spec->type == "integer" ? "an integer" : "a real number",
                                    spec->allowed));
  }
  set_param(p, key, v, where);
}

void apply_toml(Params& p, const toml::table& t, const std::string& where,
                const std::vector<std::string>& skip) {
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const KeySpec* spec = find_param_key(key);
    if (!spec) unknown_key(key, where);
    Value v;
    if (auto i = node.value_exact<long long>()) v = *i;
    else if (auto d = node.value_exact<double>()) v = *d;
    else if (auto s = node.value_exact<std::string>()) v = *s;
    else
      throw ConfigError(
          fmt::format("{}: key '{}' has the wrong type (allowed: {})", where, key, spec->allowed));
    if (spec->type == "integer" && !std::holds_alternative<long long>(v))
      throw ConfigError(fmt::format("{}: key '{}' = {} is not an integer (allowed: {})", where, key,
                                    show(v), spec->allowed));
    set_param(p, key, v, where);
  }
}

Params load_params_file(const std::string& path, Params base) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the configuration file", path));
  toml::table t;
  try {
    t = toml::parse(in, path);
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        fmt::format("{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.description()));
  }
  apply_toml(base, t, path);
  validate(base, path);
  return base;
}

void validate(const Params& p, const std::string& where) {
  check_memory(p, where);  // io/memory_estimate.hpp: refuse what cannot fit, before allocating
  if (p.riverbed() && p.dim != 2)
    throw ConfigError(fmt::format(
        "{}: key 'geometry' = 'riverbed' needs dim = 2, not dim = {} (allowed: 'shear' in 2D or "
        "3D, 'riverbed' in 2D)",
        where, p.dim));
  if (!p.riverbed() && p.fluid_height != Params{}.fluid_height)
    throw ConfigError(fmt::format(
        "{}: key 'fluid_height' = {} applies only to geometry = 'riverbed' (this is '{}'; the "
        "shear geometries have no fluid)",
        where, fmt_num(p.fluid_height), p.geometry));
  if (!p.riverbed() && p.fluid_origin != Params{}.fluid_origin)
    throw ConfigError(fmt::format(
        "{}: key 'fluid_origin' = {} applies only to geometry = 'riverbed' (this is '{}'; the "
        "shear geometries have no fluid)",
        where, fmt_num(p.fluid_origin), p.geometry));
  if (p.riverbed() && p.fluid_origin >= p.fluid_height)
    throw ConfigError(fmt::format(
        "{}: key 'fluid_origin' = {} must be below 'fluid_height' = {} (the fluid is at rest at "
        "y0 and moves at v0 at H; allowed: 0 <= fluid_origin < fluid_height)",
        where, fmt_num(p.fluid_origin), fmt_num(p.fluid_height)));
  if (p.periodic_shear() && p.bottom_wall_effective() == "no_slip")
    throw ConfigError(fmt::format(
        "{}: key 'bottom_wall' = 'no_slip' needs a wall; geometry 'periodic_shear' has none "
        "(allowed there: 'rough', which is unused)",
        where));
  if (p.periodic_shear() && !(2.0 * (p.contact_max() + p.skin) < p.L))
    throw ConfigError(fmt::format(
        "{}: key 'L' = {} is too small for geometry 'periodic_shear' (the Lees-Edwards images "
        "need L > 2 (largest diameter + skin) = {:g})",
        where, p.L, 2.0 * (p.contact_max() + p.skin)));
  if (p.riverbed() && p.sigma_step != 0.0)
    throw ConfigError(fmt::format(
        "{}: key 'sigma_step' = {} applies only to geometry = 'shear' (the riverbed's stress "
        "is applied at once)",
        where, fmt_num(p.sigma_step)));
  // A boundary lattice must stop grains passing through it: the gap between neighbouring
  // particles (2D) or the hole of a square cell (3D, diagonal) smaller than a small grain.
  for (auto [key, s] : {std::pair{"plate_spacing", p.plate_spacing_effective()},
                        std::pair{"wall_spacing", p.wall_spacing_effective()}}) {
    const double a = static_cast<double>(p.L) / p.lattice_count(s);
    const double hole = p.dim == 2 ? a : a * std::sqrt(2.0);  // centre distance across the hole
    if (hole >= 2.0)
      throw ConfigError(fmt::format(
          "{}: key '{}' = {:g} leaves holes a small grain passes through (spacing used {:g}; "
          "allowed: spacing < 2 in 2D, < sqrt(2) = 1.414 in 3D)",
          where, key, s, a));
  }
  // Drag half kicks (dynamics/damped_verlet.hpp): the explicit factor 1 - dt B_i/(2 m_i) must
  // stay positive, or a free grain's velocity reverses sign every step.
  {
    const double d_min = std::min(1.0, p.ratio());
    const double m_min = std::pow(d_min, p.dim);
    const double b_over_m = p.drag_scaling == "mass"       ? p.B()
                            : p.drag_scaling == "diameter" ? p.B() * d_min / m_min
                                                           : p.B() / std::min(1.0, m_min);
    const double h = 0.5 * p.dt() * std::max(b_over_m, p.B());
    if (!(h < 1.0))
      throw ConfigError(fmt::format(
          "{}: keys 'Gamma' = {}, 'dt_frac' = {}, 'kappa' = {} give dt B/2m = {:.3g} for the "
          "lightest grain (allowed: < 1, else the explicit drag half kick reverses velocities; "
          "lower dt_frac or Gamma)",
          where, fmt_num(p.Gamma), fmt_num(p.dt_frac), fmt_num(p.kappa), h));
  }
  {
    const double f_min = 1e3 * p.K() * std::numeric_limits<double>::epsilon();
    if (p.f_tol < f_min)
      throw ConfigError(fmt::format(
          "{}: key 'f_tol' = {} is below the round-off of the contact forces at kappa = {} "
          "(allowed: f_tol >= 1e3 kappa eps = {:.3g}; the MS test could never pass)",
          where, fmt_num(p.f_tol), fmt_num(p.kappa), f_min));
  }
  const double contact_max = p.contact_max();
  if (p.L <= contact_max + p.skin)
    throw ConfigError(fmt::format(
        "{}: key 'L' = {} is too small for the contact range {:g} + skin {:g} (allowed: L > {:g})",
        where, p.L, contact_max, p.skin, contact_max + p.skin));
}

nlohmann::json params_to_json(const Params& p) {
  nlohmann::json j;
  for (const auto& k : param_keys()) {
    const Value v = k.get(p);
    std::visit([&](const auto& x) { j[k.name] = x; }, v);
  }
  j["size_ratio"] = p.ratio();
  j["dt"] = p.dt();
  j["t_c"] = p.t_c();
  j["p"] = 1.0;
  j["N"] = p.n_grains();
  return j;
}

std::string describe_keys() {
  std::ostringstream os;
  const Params def;
  for (const auto& k : param_keys()) {
    std::string d;
    std::visit([&](const auto& x) { d = fmt::format("{}", x); }, k.get(def));
    os << fmt::format("  {:<15} {:<8} default {:<10} {}  ({})\n", k.name, k.type, d, k.doc,
                      k.allowed);
    if (!k.why.empty()) os << fmt::format("  {:<15} range: {}\n", "", k.why);
  }
  return os.str();
}

}  // namespace ys::io
