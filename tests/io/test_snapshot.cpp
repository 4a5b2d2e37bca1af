// Snapshot round trips (extxyz: write, read, write again -> identical bytes; the Packing read
// back equals the written one bitwise), malformed-file errors, and the LAMMPS data layout.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "yieldscale/io/key_table.hpp"
#include "yieldscale/snapshot/extxyz.hpp"
#include "yieldscale/snapshot/lammps_data.hpp"

namespace ys {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "ys_test_snapshot";
  fs::create_directories(d);
  return d / name;
}

// A Packing with full-mantissa coordinates (not representable in few digits).
protocol::Packing random_packing(int dim, int L, std::uint64_t seed) {
  std::uint64_t st = seed;
  auto u = [&]() {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(st >> 11) / 9007199254740992.0;
  };
  protocol::Packing k;
  k.dim = dim;
  k.L = L;
  const int n = dim == 2 ? L * L : L * L * L;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a) k.pos.push_back(a == 1 ? 0.5 + 6.0 * u() : L * u());
    k.diameter.push_back(u() < 2.0 / 3.0 ? 1.0 : (dim == 2 ? 1.4 : 1.2));
  }
  k.plate_x = 3.0 * u() - 1.0;
  k.plate_y = 7.0 + u();
  k.prep.outcome = protocol::Outcome::ms;
  return k;
}

Params params_for(int dim, int L) {
  Params p;
  p.dim = dim;
  p.L = L;
  p.sigma = 0.0875;
  p.drag_scaling = "mass";
  return p;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

void round_trip(int dim, int L) {
  const auto k = random_packing(dim, L, 42u + static_cast<std::uint64_t>(dim));
  const Params p = params_for(dim, L);
  const fs::path f1 = tmp(fmt::format("rt{}d_1.extxyz", dim));
  const fs::path f2 = tmp(fmt::format("rt{}d_2.extxyz", dim));
  snapshot::write_extxyz(f1.string(), k, p);
  nlohmann::json params;
  const auto back = snapshot::read_snapshot(f1.string(), &params);
  EXPECT_EQ(back.dim, k.dim);
  EXPECT_EQ(back.L, k.L);
  EXPECT_TRUE(same_bits(back.pos, k.pos));
  EXPECT_TRUE(same_bits(back.diameter, k.diameter));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.plate_x), std::bit_cast<std::uint64_t>(k.plate_x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.plate_y), std::bit_cast<std::uint64_t>(k.plate_y));
  EXPECT_EQ(back.prep.outcome, protocol::Outcome::ms);
  EXPECT_DOUBLE_EQ(params["sigma"].get<double>(), 0.0875);
  EXPECT_EQ(params["drag_scaling"].get<std::string>(), "mass");
  EXPECT_EQ(params["dim"].get<int>(), dim);
  snapshot::write_extxyz(f2.string(), back, p);
  EXPECT_EQ(slurp(f1), slurp(f2));
  // Header as OVITO expects.
  std::istringstream in(slurp(f1));
  std::string l1, l2, first;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, first);
  const long nw = p.lattice_count(p.wall_spacing_effective()),
             np = p.lattice_count(p.plate_spacing_effective());
  EXPECT_EQ(std::stol(l1),
            static_cast<long>(k.n_grains()) + (dim == 2 ? nw + np : nw * nw + np * np));
  EXPECT_NE(
      l2.find("Properties=species:S:1:radius:R:1:masses:R:1:pos:R:3:velo:R:3:force:R:3:kind:I:1:"
              "class:S:1"),
      std::string::npos);
  EXPECT_NE(l2.find("pbc=\"T F T\""), std::string::npos);
  // A stored packing: step, time and strain 0, the plate at rest.
  for (const char* f : {" step=0 ", " time=0 ", " strain=0 ", " plate_vx=0 ", " plate_vy=0 "})
    EXPECT_NE(l2.find(f), std::string::npos) << f;
  // The cell at Origin holds every particle whole (the wall disks reach below y = 0).
  auto triple = [&](const std::string& key, int n) {
    const auto a = l2.find(key + "=\"");
    EXPECT_NE(a, std::string::npos) << key;
    std::istringstream ts(l2.substr(a + key.size() + 2));
    std::vector<double> v(n);
    for (double& x : v) ts >> x;
    return v;
  };
  const auto lat = triple("Lattice", 9), org = triple("Origin", 3);
  EXPECT_EQ(lat[0], L);
  EXPECT_EQ(lat[8], dim == 3 ? L : 1);
  EXPECT_EQ(org[0], 0.0);
  EXPECT_EQ(org[2], dim == 3 ? 0.0 : -0.5);
  std::istringstream body(slurp(f1));
  std::string line;
  std::getline(body, line);
  std::getline(body, line);
  double ymin = 1e300, ymax = -1e300;
  while (std::getline(body, line)) {
    std::istringstream ls(line);
    std::string sp;
    double r, m, x, y, z;
    ls >> sp >> r >> m >> x >> y >> z;
    EXPECT_TRUE(sp == "S" || sp == "La" || sp == "W" || sp == "Pt") << sp;
    // The masses column: a grain's (D_i/D)^d (1.4^2 = 1.96 in 2D, 1.2^3 in 3D), a plate
    // particle's share of the plate's mass L^(d-1), a wall particle's 1.
    const double area = dim == 3 ? L * L : L;
    if (sp == "S" || sp == "W") EXPECT_EQ(m, 1.0) << sp;
    if (sp == "La") EXPECT_DOUBLE_EQ(m, std::pow(2.0 * r, dim)) << sp;
    if (sp == "Pt") EXPECT_DOUBLE_EQ(m, area / static_cast<double>(dim == 2 ? np : np * np));
    ymin = std::min(ymin, y - r);
    ymax = std::max(ymax, y + r);
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, L);
  }
  EXPECT_LE(org[1], ymin);
  EXPECT_GE(org[1] + lat[4], ymax);
  EXPECT_LT(org[1], 0.0);  // the wall disks reach below y = 0
  if (dim == 2) {          // z column is 0
    std::istringstream ls(first);
    std::string w[14];
    for (auto& x : w) ls >> x;
    EXPECT_EQ(w[5], "0");
    EXPECT_EQ(w[12], "0");
    EXPECT_TRUE(w[13] == "small" || w[13] == "large") << w[13];
  }
}

TEST(Snapshot, RoundTrip2D) { round_trip(2, 6); }

// Numbers in the shortest form that reads back: the large grains' radius 0.7 is "0.7".
TEST(Snapshot, ShortestNumbers) {
  const auto k = random_packing(2, 6, 5);
  const fs::path f = tmp("short.extxyz");
  snapshot::write_extxyz(f.string(), k, params_for(2, 6));
  const std::string t = slurp(f);
  EXPECT_NE(t.find(" 0.7 "), std::string::npos);
  EXPECT_EQ(t.find("0.69999999999999996"), std::string::npos);
  EXPECT_NE(t.find(" sigma=0.0875"), std::string::npos);
}

// A multi-frame file (a trajectory) reads as its first frame; files without the masses column,
// and without the class column too (written before they existed), still read.
TEST(Snapshot, MultiFrameAndOldFormat) {
  const auto k = random_packing(2, 6, 13);
  const Params p = params_for(2, 6);
  const fs::path one = tmp("one.extxyz"), two = tmp("two.extxyz"), old = tmp("old.extxyz");
  snapshot::write_extxyz(one.string(), k, p);
  const std::string frame = slurp(one);
  {
    std::ofstream out(two, std::ios::binary);
    out << frame << frame;
  }
  const auto back = snapshot::read_snapshot(two.string());
  EXPECT_TRUE(same_bits(back.pos, k.pos));
  // The older formats: no masses column (v2), and no class column either (v1).
  for (const bool no_class : {false, true}) {
    std::istringstream in(frame);
    std::string line, text;
    std::getline(in, line);
    text += line + "\n";
    std::getline(in, line);
    line.replace(line.find(":masses:R:1"), 11, "");
    if (no_class) line.replace(line.find(":class:S:1"), 10, "");
    text += line + "\n";
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::vector<std::string> w;
      for (std::string t; ls >> t;) w.push_back(t);
      w.erase(w.begin() + 2);  // masses
      if (no_class) w.pop_back();
      std::string joined;
      for (const auto& t : w) joined += (joined.empty() ? "" : " ") + t;
      text += joined + "\n";
    }
    {
      std::ofstream out(old, std::ios::binary);
      out << text;
    }
    const auto back_old = snapshot::read_snapshot(old.string());
    EXPECT_TRUE(same_bits(back_old.pos, k.pos)) << (no_class ? "v1" : "v2");
  }
}
TEST(Snapshot, RoundTrip3D) { round_trip(3, 4); }

// The force column of a Packing snapshot holds the contact forces (Newton's third law: sum 0).
TEST(Snapshot, ForceColumnSumsToZero) {
  auto k = random_packing(2, 6, 7);
  const fs::path f = tmp("forces.extxyz");
  snapshot::write_extxyz(f.string(), k, params_for(2, 6));
  std::istringstream in(slurp(f));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  double fx = 0, fy = 0, fmax = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string s;
    double v[12];  // radius, mass, pos, velo, force, kind
    ls >> s;
    for (double& x : v) ls >> x;
    fx += v[8];
    fy += v[9];
    fmax = std::max(fmax, std::abs(v[8]));
  }
  EXPECT_GT(fmax, 1.0);  // random packing overlaps
  EXPECT_NEAR(fx, 0.0, 1e-9 * fmax * 100);
  EXPECT_NEAR(fy, 0.0, 1e-9 * fmax * 100);
}

void expect_error(const std::string& text, const std::string& needle) {
  const fs::path f = tmp("bad.extxyz");
  {
    std::ofstream out(f, std::ios::binary);
    out << text;
  }
  try {
    (void)snapshot::read_snapshot(f.string());
    ADD_FAILURE() << "no error for: " << needle;
  } catch (const io::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

TEST(Snapshot, MalformedFilesNameFileAndLine) {
  const auto k = random_packing(2, 6, 9);
  const fs::path f = tmp("good.extxyz");
  snapshot::write_extxyz(f.string(), k, params_for(2, 6));
  const std::string good = slurp(f);
  const auto nl1 = good.find('\n'), nl2 = good.find('\n', nl1 + 1), nl3 = good.find('\n', nl2 + 1);
  const std::string header = good.substr(0, nl2 + 1);
  expect_error("", ":1: empty file");
  expect_error("abc\n", ":1: particle count 'abc'");
  expect_error(good.substr(0, nl3 + 1), ":4: file ends after 1 of");
  // Line 3 with a broken number.
  std::string bad = good;
  const auto p3 = bad.find(' ', nl2 + 1);
  bad.replace(p3 + 1, 1, "x");
  expect_error(bad, ":3: radius");
  std::string noplate = good;
  noplate.replace(noplate.find("plate_y="), 8, "plate_q=");
  expect_error(noplate, ":2: comment line lacks 'plate_y'");
  std::string props = good;
  props.replace(props.find("kind:I:1"), 8, "kind:R:1");
  expect_error(props, ":2: Properties=");
  std::string cols = header + "small 0.5 1 2 0\n";
  expect_error(cols, ":3: 5 columns");
  try {
    (void)snapshot::read_snapshot(tmp("does_not_exist.extxyz").string());
    ADD_FAILURE();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist"), std::string::npos);
  }
}

TEST(Snapshot, LammpsDataLayout) {
  const auto k = random_packing(2, 6, 11);
  const fs::path f = tmp("pk.data");
  snapshot::write_lammps_data(f.string(), k, params_for(2, 6));
  const std::string t = slurp(f);
  // 36 grains + 4 wall + 4 plate particles (spacing 6/4 = 1.5 <= the default 1.8)
  EXPECT_NE(t.find("\n44 atoms\n4 atom types\n"), std::string::npos);
  EXPECT_NE(t.find("\n0 6 xlo xhi\n"), std::string::npos);
  double ylo = 0, yhi = 0;
  std::istringstream(t.substr(t.find("xlo xhi\n") + 8)) >> ylo >> yhi;
  EXPECT_NE(t.find("\n-0.5 0.5 zlo zhi\n"), std::string::npos);
  std::istringstream in(t.substr(t.find("Atoms # sphere")));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  int counts[5] = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < k.n_grains() + 8; ++i) {
    std::getline(in, line);
    std::istringstream ls(line);
    long id;
    int type;
    double d, rho, x, y, z;
    ls >> id >> type >> d >> rho >> x >> y >> z;
    ASSERT_TRUE(ls) << line;
    EXPECT_EQ(id, static_cast<long>(i) + 1);
    ++counts[type];
    // LAMMPS (29 Sep 2021) read_data: mass = rho * pi d^3 / 6 in 2D too; ours m = d^2, and
    // each plate atom carries the plate's mass L over its 4 atoms (a rigid body of them has it).
    EXPECT_NEAR(rho * std::numbers::pi / 6.0 * d * d * d, type == 4 ? 6.0 / 4.0 : d * d, 1e-14);
    EXPECT_LT(ylo, y - 0.5 * d);
    EXPECT_GT(yhi, y + 0.5 * d);
    EXPECT_EQ(z, 0.0);
    if (type == 2) {
      EXPECT_EQ(d, 1.4);
    }
    if (type == 3) {
      EXPECT_EQ(y, 0.0);
    }
    if (type == 4) {
      EXPECT_EQ(y, k.plate_y);
    }
  }
  EXPECT_EQ(counts[3], 4);
  EXPECT_EQ(counts[4], 4);
  EXPECT_EQ(counts[1] + counts[2], 36);
}

}  // namespace
}  // namespace ys
