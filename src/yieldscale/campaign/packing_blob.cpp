#include "yieldscale/campaign/packing_blob.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ys::campaign {
namespace {

// Layout (native byte order; the store is not meant to move between big- and little-endian
// machines, and none is in sight): "YSPK", u32 format 2, i32 dim, i32 L, u64 n_grains,
// f64 plate_x, f64 plate_y, f64 plate_z, f64 pos[n*dim], f64 diameter[n]. Format 1 lacked
// plate_z, so a 3D packing read back had its plate lattice at z offset 0 instead of where the
// preparation left it, and a reused 3D packing sheared differently from the fresh one; format-1
// blobs still read, with plate_z = 0 (what they gave before).
static_assert(std::endian::native == std::endian::little, "packing blobs assume little-endian");
constexpr char kMagic[4] = {'Y', 'S', 'P', 'K'};
constexpr std::uint32_t kFormat = 2;

template <class T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

struct Reader {
  const std::vector<std::uint8_t>& in;
  std::size_t at = 0;
  template <class T>
  T get() {
    if (at + sizeof(T) > in.size()) throw std::runtime_error("packing blob is truncated");
    T v;
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};

double num(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  return v.is_null() ? std::nan("") : v.get<double>();
}

}  // namespace

std::vector<std::uint8_t> encode_packing(const protocol::Packing& k) {
  std::vector<std::uint8_t> out;
  out.reserve(40 + 8 * (k.pos.size() + k.diameter.size()));
  for (char c : kMagic) put(out, c);
  put(out, kFormat);
  put(out, static_cast<std::int32_t>(k.dim));
  put(out, static_cast<std::int32_t>(k.L));
  put(out, static_cast<std::uint64_t>(k.n_grains()));
  put(out, k.plate_x);
  put(out, k.plate_y);
  put(out, k.plate_z);
  for (double x : k.pos) put(out, x);
  for (double d : k.diameter) put(out, d);
  return out;
}

protocol::Packing decode_packing(const std::vector<std::uint8_t>& blob,
                                 const nlohmann::json& prep) {
  Reader r{blob};
  char magic[4];
  for (char& c : magic) c = r.get<char>();
  const std::uint32_t format = std::memcmp(magic, kMagic, 4) == 0 ? r.get<std::uint32_t>() : 0;
  if (format != 1 && format != kFormat)
    throw std::runtime_error("not a yieldscale packing blob (or another format version)");
  protocol::Packing k;
  k.dim = r.get<std::int32_t>();
  k.L = r.get<std::int32_t>();
  const auto n = r.get<std::uint64_t>();
  k.plate_x = r.get<double>();
  k.plate_y = r.get<double>();
  if (format >= 2) k.plate_z = r.get<double>();
  if (blob.size() != r.at + 8 * n * static_cast<std::uint64_t>(k.dim + 1))
    throw std::runtime_error("packing blob has the wrong size");
  k.pos.resize(n * static_cast<std::uint64_t>(k.dim));
  for (double& x : k.pos) x = r.get<double>();
  k.diameter.resize(n);
  for (double& d : k.diameter) d = r.get<double>();
  k.prep = stage_from_json(prep);
  return k;
}

protocol::StageResult stage_from_json(const nlohmann::json& j) {
  protocol::StageResult s;
  const std::string o = j.at("outcome").get<std::string>();
  s.outcome = o == "ms"         ? protocol::Outcome::ms
              : o == "censored" ? protocol::Outcome::censored
                                : protocol::Outcome::failed;
  s.reason = j.at("reason").get<std::string>();
  s.steps = j.at("steps").get<long>();
  s.time = num(j, "time");
  s.grain_residual = num(j, "grain_residual");
  s.plate_residual = num(j, "plate_residual");
  s.neighbor_builds = j.at("neighbor_builds").get<long>();
  s.wall_s = num(j, "wall_s");
  s.max_inertial = num(j, "max_inertial");
  s.mean_inertial = num(j, "mean_inertial");
  return s;
}

}  // namespace ys::campaign
