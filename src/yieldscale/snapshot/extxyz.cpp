#include "yieldscale/snapshot/extxyz.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "yieldscale/measure/contacts_rattlers.hpp"
#include "yieldscale/snapshot/common.hpp"

namespace ys::snapshot {
namespace {

using detail::real;

constexpr const char* kProperties =
    "species:S:1:radius:R:1:masses:R:1:pos:R:3:velo:R:3:force:R:3:kind:I:1:class:S:1";
// Files written before the masses column (v2) and before the class column (v1) still read.
constexpr const char* kPropertiesV2 =
    "species:S:1:radius:R:1:pos:R:3:velo:R:3:force:R:3:kind:I:1:class:S:1";
constexpr const char* kPropertiesV1 = "species:S:1:radius:R:1:pos:R:3:velo:R:3:force:R:3:kind:I:1";

std::string params_fields(const Params& p) {
  std::string s;
  const nlohmann::json j = io::params_to_json(p);
  for (const auto& [key, v] : j.items()) {
    if (key == "dim" || key == "L") continue;  // written from the packing itself
    s += ' ';
    s += key;
    s += '=';
    if (v.is_string()) {
      const std::string str = v.get<std::string>();
      if (str.find_first_of("\"\n") != std::string::npos)
        throw io::ConfigError(
            fmt::format("snapshot: parameter {} = '{}' cannot be written", key, str));
      s += '"' + str + '"';
    } else if (v.is_number_integer()) {
      s += std::to_string(v.get<long long>());
    } else if (v.is_number()) {
      s += real(v.get<double>());
    } else {
      s += '"' + v.dump() + '"';
    }
  }
  return s;
}

template <int D>
std::string render(const System<D>& sys, const dynamics::Plate<D>* plate, const Params& p,
                   const std::string& outcome, const std::vector<Vec<D>>& force,
                   const protocol::FrameInfo& at) {
  const double L = sys.box.L;
  // The cell holds every particle whole: along y from the lowest particle's bottom to the highest
  // particle's top (the wall disks reach below y = 0), and at least up to the plate plus one.
  // Without a plate (riverbed) the plate fields are 0.
  const Vec<D> px = plate ? plate->x : Vec<D>{};
  const Vec<D> pv = plate ? plate->v : Vec<D>{};
  // Origin gives its lower corner; in 2D the cell spans z in [-0.5, 0.5] around z = 0.
  double ylo = 0.0, yhi = px[1] + 1.0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const double r = 0.5 * sys.diameter[i];
    ylo = std::min(ylo, sys.pos[i][1] - r);
    yhi = std::max(yhi, sys.pos[i][1] + r);
  }
  const double Ly = yhi - ylo;
  const double Lz = D == 3 ? L : 1.0;
  double dmin = 0.0;
  for (std::size_t i = 0; i < sys.n_grains; ++i)
    dmin = i == 0 ? sys.diameter[i] : std::min(dmin, sys.diameter[i]);
  std::string out = fmt::format("{}\n", sys.size());
  std::string lattice = fmt::format("Lattice=\"{} 0 0 0 {} 0 0 0 {}\" Origin=\"0 {} {}\"", real(L),
                                    real(Ly), real(Lz), real(ylo), D == 3 ? "0" : "-0.5");
  const char* pbc = "T F T";
  Box<D> box = sys.box;
  if (box.sheared) {  // periodic_shear: the cell itself, its y edge tilted (tilt_x, H, tilt_z)
    box.fold_tilt();
    lattice = fmt::format("Lattice=\"{} 0 0 {} {} {} 0 0 {}\" Origin=\"0 0 {}\"", real(L),
                          real(box.tilt_x), real(box.H), real(D == 3 ? box.tilt_z : 0.0), real(Lz),
                          D == 3 ? "0" : "-0.5");
    pbc = D == 3 ? "T T T" : "T T F";
  }
  out += fmt::format(
      "{} Properties={} pbc=\"{}\" dim={} "
      "L={} step={} time={} strain={} plate_x={} plate_y={} plate_z={} plate_vx={} plate_vy={} "
      "plate_vz={} outcome={} n_grains={}",
      lattice, kProperties, pbc, D, real(L), at.step, real(at.time), real(at.strain), real(px[0]),
      real(px[1]), real(D == 3 ? px[D - 1] : 0.0), real(pv[0]), real(pv[1]),
      real(D == 3 ? pv[D - 1] : 0.0), outcome, sys.n_grains);
  out += params_fields(p);
  out += '\n';
  for (std::size_t i = 0; i < sys.size(); ++i) {
    Vec<D> x = sys.pos[i];
    box.wrap(x);
    const Kind k = sys.kind[i];
    const bool large = k == Kind::grain && sys.diameter[i] > dmin;
    // Stand-in chemical symbols (ASE and OVITO type particles by element): S small grain,
    // La large grain, W wall, Pt plate; the class column names them.
    const char* species = k == Kind::wall ? "W" : k == Kind::plate ? "Pt" : large ? "La" : "S";
    const char* cls = k == Kind::wall    ? "wall"
                      : k == Kind::plate ? "plate"
                      : large            ? "large"
                                         : "small";
    auto v3 = [](const Vec<D>& v) {
      return fmt::format("{} {} {}", real(v[0]), real(v[1]),
                         D == 3 ? real(v[D == 3 ? 2 : 0]) : "0");
    };
    // The plate's particles share its mass (as in the LAMMPS data file): they move as one body.
    const double m = plate && k == Kind::plate && sys.n_plate() > 0
                         ? plate->mass / static_cast<double>(sys.n_plate())
                         : sys.mass[i];
    out += fmt::format("{} {} {} {} {} {} {} {}\n", species, real(0.5 * sys.diameter[i]), real(m),
                       v3(x), v3(sys.vel[i]), v3(force[i]), static_cast<int>(k), cls);
  }
  return out;
}

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw io::ConfigError(fmt::format("{}:{}: {}", path, line, what));
}

// key=value tokens of the comment line; values may be "quoted".
std::map<std::string, std::string> parse_comment(const std::string& s, const std::string& path) {
  std::map<std::string, std::string> kv;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i >= s.size()) break;
    const std::size_t k0 = i;
    while (i < s.size() && s[i] != '=' && s[i] != ' ' && s[i] != '\t') ++i;
    if (i >= s.size() || s[i] != '=')
      fail(path, 2, fmt::format("comment field '{}' is not key=value", s.substr(k0, i - k0)));
    const std::string key = s.substr(k0, i - k0);
    ++i;
    std::string val;
    if (i < s.size() && s[i] == '"') {
      const std::size_t e = s.find('"', i + 1);
      if (e == std::string::npos) fail(path, 2, fmt::format("unterminated quote in '{}'", key));
      val = s.substr(i + 1, e - i - 1);
      i = e + 1;
    } else {
      const std::size_t v0 = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
      val = s.substr(v0, i - v0);
    }
    if (key.empty()) fail(path, 2, "empty key in comment line");
    kv[key] = val;
  }
  return kv;
}

double to_double(const std::string& tok, const std::string& path, std::size_t line,
                 const std::string& what) {
  if (tok.empty()) fail(path, line, fmt::format("missing {}", what));
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(tok.c_str(), &end);
  if (end != tok.c_str() + tok.size() || errno == ERANGE)
    fail(path, line, fmt::format("{} '{}' is not a number", what, tok));
  return v;
}

long to_long(const std::string& tok, const std::string& path, std::size_t line,
             const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(tok.c_str(), &end, 10);
  if (tok.empty() || end != tok.c_str() + tok.size() || errno == ERANGE)
    fail(path, line, fmt::format("{} '{}' is not an integer", what, tok));
  return v;
}

}  // namespace

template <int D>
void write_extxyz(const std::string& path, const System<D>& sys, const dynamics::Plate<D>* plate,
                  const Params& p, const std::string& outcome, bool append,
                  const protocol::FrameInfo& at) {
  detail::write_text(path, render(sys, plate, p, outcome, sys.force, at), append);
}

void write_extxyz(const std::string& path, const protocol::Packing& k, const Params& p) {
  auto go = [&]<int D>() {
    const geometry::Built<D> b = protocol::build_packing<D>(p, k, 0.0);
    const System<D>& sys = b.system;
    std::vector<Vec<D>> f(sys.size());
    const auto c = measure::find_contacts(sys, contact::make_law(p.contact_law, p.K()));
    for (const auto* set : {&c.grain, &c.wall, &c.plate})
      for (const auto& q : *set) {
        f[q.j] += q.f;
        f[q.i] -= q.f;
      }
    detail::write_text(
        path, render(sys, b.plate ? &*b.plate : nullptr, p, to_string(k.prep.outcome), f, {}));
  };
  if (k.dim == 2) go.template operator()<2>();
  else if (k.dim == 3) go.template operator()<3>();
  else throw io::ConfigError(fmt::format("snapshot '{}': dim {} is not 2 or 3", path, k.dim));
}

protocol::Packing read_snapshot(const std::string& path, nlohmann::json* params) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::ConfigError(fmt::format("cannot open snapshot '{}'", path));
  std::string line;
  if (!std::getline(in, line)) fail(path, 1, "empty file (expected the particle count)");
  const long n =
      to_long(line.substr(0, line.find_last_not_of(" \t\r") + 1), path, 1, "particle count");
  if (n < 0) fail(path, 1, "negative particle count");
  if (!std::getline(in, line)) fail(path, 2, "missing comment line");
  const auto kv = parse_comment(line, path);
  auto need = [&](const char* key) -> const std::string& {
    const auto it = kv.find(key);
    if (it == kv.end()) fail(path, 2, fmt::format("comment line lacks '{}'", key));
    return it->second;
  };
  const std::string& props = need("Properties");
  const bool v1 = props == kPropertiesV1, v2 = props == kPropertiesV2;
  if (props != kProperties && !v1 && !v2)
    fail(path, 2, fmt::format("Properties={} (expected {})", props, kProperties));
  // Columns: species radius [masses] pos*3 velo*3 force*3 kind [class].
  const std::size_t n_cols = v1 ? 12 : v2 ? 13 : 14, c_pos = v1 || v2 ? 2 : 3;
  const std::size_t c_kind = c_pos + 9;
  protocol::Packing k;
  k.dim = static_cast<int>(to_long(need("dim"), path, 2, "dim"));
  if (k.dim != 2 && k.dim != 3) fail(path, 2, fmt::format("dim {} is not 2 or 3", k.dim));
  const double Lreal = to_double(need("L"), path, 2, "L");
  k.L = static_cast<int>(Lreal);
  if (static_cast<double>(k.L) != Lreal || k.L <= 0)
    fail(path, 2, fmt::format("L {} is not a positive integer", need("L")));
  k.plate_x = to_double(need("plate_x"), path, 2, "plate_x");
  k.plate_y = to_double(need("plate_y"), path, 2, "plate_y");
  if (const auto it = kv.find("plate_z"); it != kv.end())
    k.plate_z = to_double(it->second, path, 2, "plate_z");  // 3D plate offset along z
  k.prep.outcome = protocol::Outcome::ms;
  if (const auto it = kv.find("outcome"); it != kv.end()) {
    if (it->second == "ms") k.prep.outcome = protocol::Outcome::ms;
    else if (it->second == "censored") {
      k.prep.outcome = protocol::Outcome::censored;
      k.prep.reason = "outcome=censored: the stage stopped at a limit, not at an MS packing";
    } else if (it->second == "failed") {
      k.prep.outcome = protocol::Outcome::failed;
      k.prep.reason = "outcome=failed: the stage failed, not an MS packing";
    } else if (it->second == "running") {  // a snapshot taken during a stage: not an MS packing
      k.prep.outcome = protocol::Outcome::censored;
      k.prep.reason = "outcome=running: a frame taken during a stage, not an MS packing";
    } else
      fail(path, 2, fmt::format("outcome '{}' is not ms, censored, failed or running", it->second));
  }
  for (long i = 0; i < n; ++i) {
    const std::size_t ln = static_cast<std::size_t>(i) + 3;
    if (!std::getline(in, line))
      fail(path, ln, fmt::format("file ends after {} of {} particle lines", i, n));
    std::istringstream ls(line);
    std::vector<std::string> t;
    for (std::string w; ls >> w;) t.push_back(w);
    if (t.size() != n_cols)
      fail(path, ln,
           fmt::format("{} columns (expected {}: species radius{} pos*3 velo*3 force*3 kind{})",
                       t.size(), n_cols, v1 || v2 ? "" : " masses", v1 ? "" : " class"));
    const long kind = to_long(t[c_kind], path, ln, "kind");
    if (kind < 0 || kind > 2) fail(path, ln, fmt::format("kind {} is not 0, 1 or 2", kind));
    const double radius = to_double(t[1], path, ln, "radius");
    if (!(radius > 0.0)) fail(path, ln, fmt::format("radius {} is not positive", t[1]));
    if (c_pos == 3) (void)to_double(t[2], path, ln, "mass");
    std::array<double, 3> x{};
    for (int a = 0; a < 3; ++a) x[a] = to_double(t[c_pos + a], path, ln, "position");
    for (std::size_t a = c_pos + 3; a < c_kind; ++a)
      (void)to_double(t[a], path, ln, "velocity/force");
    if (kind != 0) continue;
    for (int a = 0; a < k.dim; ++a) k.pos.push_back(x[a]);
    k.diameter.push_back(2.0 * radius);
  }
  // A multi-frame file (a trajectory): the next frame starts with its particle count.
  if (std::getline(in, line) && line.find_first_not_of(" \t\r") != std::string::npos) {
    const std::string t = line.substr(0, line.find_last_not_of(" \t\r") + 1);
    char* end = nullptr;
    (void)std::strtol(t.c_str(), &end, 10);
    if (t.empty() || end != t.c_str() + t.size())
      fail(path, static_cast<std::size_t>(n) + 3, "extra content after the particle lines");
  }
  if (const auto it = kv.find("n_grains"); it != kv.end()) {
    const long ng = to_long(it->second, path, 2, "n_grains");
    if (ng != static_cast<long>(k.n_grains()))
      fail(path, 2, fmt::format("n_grains={} but the file holds {} grains", ng, k.n_grains()));
  }
  if (params) {
    nlohmann::json j;
    for (const auto& [key, val] : kv) {
      if (key == "Lattice" || key == "Origin" || key == "Properties" || key == "pbc" ||
          key == "plate_x" || key == "plate_y" || key == "plate_z" || key == "plate_vx" ||
          key == "plate_vy" || key == "plate_vz" || key == "step" || key == "time" ||
          key == "strain" || key == "outcome" || key == "n_grains")
        continue;
      char* end = nullptr;
      const long long iv = std::strtoll(val.c_str(), &end, 10);
      if (!val.empty() && end == val.c_str() + val.size()) {
        j[key] = iv;
        continue;
      }
      const double dv = std::strtod(val.c_str(), &end);
      if (!val.empty() && end == val.c_str() + val.size()) j[key] = dv;
      else j[key] = val;
    }
    *params = j;
  }
  return k;
}

template void write_extxyz<2>(const std::string&, const System<2>&, const dynamics::Plate<2>*,
                              const Params&, const std::string&, bool, const protocol::FrameInfo&);
template void write_extxyz<3>(const std::string&, const System<3>&, const dynamics::Plate<3>*,
                              const Params&, const std::string&, bool, const protocol::FrameInfo&);

}  // namespace ys::snapshot
