#include "yieldscale/protocol/checkpoint.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace ys::protocol {
namespace {

// Layout (native byte order, like campaign/packing_blob.cpp): "YSCK", u32 format 1, i32 dim,
// u64 n_particles, u64 stage length + bytes, u64 version length + bytes, i64 steps, i64 n_builds,
// f64 time, mean_dx, plate_x[3], plate_v[3], plate_ref[3], i64 builds0, f64 h0, inertial_sum, max_inertial,
// wall_before, f64 pos[n dim], ref[n dim], vel[n dim].
static_assert(std::endian::native == std::endian::little, "checkpoint blobs assume little-endian");
constexpr char kMagic[4] = {'Y', 'S', 'C', 'K'};
constexpr std::uint32_t kFormat = 2;  // 2: plate_ref (the wall-free cell at the last build)

template <class T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
void put_text(std::vector<std::uint8_t>& out, const std::string& s) {
  put(out, static_cast<std::uint64_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

struct Reader {
  const std::vector<std::uint8_t>& in;
  std::size_t at = 0;
  void need(std::size_t n) const {
    if (n > in.size() - at) throw std::runtime_error("checkpoint blob is truncated");
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(in.data() + at), n);
    at += n;
    return s;
  }
  void doubles(std::vector<double>& v, std::size_t n) {
    need(n * sizeof(double));
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), in.data() + at, n * sizeof(double));  // v.data() may be null
    at += n * sizeof(double);
  }
};

}  // namespace

std::vector<std::uint8_t> encode_checkpoint(const Checkpoint& c) {
  const std::size_t n = c.n_particles();
  if (c.pos.size() != n * c.dim || c.ref.size() != c.pos.size() || c.vel.size() != c.pos.size())
    throw std::runtime_error("checkpoint: pos, ref and vel differ in size");
  std::vector<std::uint8_t> out;
  out.reserve(200 + 24 * c.pos.size());
  for (char ch : kMagic) put(out, ch);
  put(out, kFormat);
  put(out, static_cast<std::int32_t>(c.dim));
  put(out, static_cast<std::uint64_t>(n));
  put_text(out, c.stage);
  put_text(out, c.code_version);
  put(out, static_cast<std::int64_t>(c.steps));
  put(out, static_cast<std::int64_t>(c.n_builds));
  put(out, c.time);
  put(out, c.mean_dx);
  for (double x : c.plate_x) put(out, x);
  for (double x : c.plate_v) put(out, x);
  for (double x : c.plate_ref) put(out, x);
  put(out, static_cast<std::int64_t>(c.book.builds0));
  put(out, c.book.h0);
  put(out, c.book.inertial_sum);
  put(out, c.book.max_inertial);
  put(out, c.book.wall_before);
  for (const auto* v : {&c.pos, &c.ref, &c.vel}) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(v->data());
    out.insert(out.end(), p, p + v->size() * sizeof(double));
  }
  put(out, static_cast<std::uint64_t>(c.observers.size()));
  for (double x : c.observers) put(out, x);
  return out;
}

Checkpoint decode_checkpoint(const std::vector<std::uint8_t>& bytes) {
  Reader r{bytes};
  for (char ch : kMagic)
    if (r.get<char>() != ch) throw std::runtime_error("not a yieldscale checkpoint blob");
  if (r.get<std::uint32_t>() != kFormat)
    throw std::runtime_error("checkpoint blob of another format");
  Checkpoint c;
  c.dim = r.get<std::int32_t>();
  if (c.dim != 2 && c.dim != 3) throw std::runtime_error("checkpoint blob: bad dimension");
  const auto n = r.get<std::uint64_t>();
  if (n > bytes.size()) throw std::runtime_error("checkpoint blob is truncated");
  c.stage = r.text();
  c.code_version = r.text();
  c.steps = static_cast<long>(r.get<std::int64_t>());
  c.n_builds = static_cast<long>(r.get<std::int64_t>());
  c.time = r.get<double>();
  c.mean_dx = r.get<double>();
  for (double& x : c.plate_x) x = r.get<double>();
  for (double& x : c.plate_v) x = r.get<double>();
  for (double& x : c.plate_ref) x = r.get<double>();
  c.book.builds0 = static_cast<long>(r.get<std::int64_t>());
  c.book.h0 = r.get<double>();
  c.book.inertial_sum = r.get<double>();
  c.book.max_inertial = r.get<double>();
  c.book.wall_before = r.get<double>();
  const std::size_t m = static_cast<std::size_t>(n) * static_cast<std::size_t>(c.dim);
  r.doubles(c.pos, m);
  r.doubles(c.ref, m);
  r.doubles(c.vel, m);
  const auto n_obs = r.get<std::uint64_t>();
  if (n_obs > bytes.size()) throw std::runtime_error("checkpoint blob is truncated");
  r.doubles(c.observers, static_cast<std::size_t>(n_obs));
  if (r.at != bytes.size()) throw std::runtime_error("checkpoint blob has trailing bytes");
  return c;
}

}  // namespace ys::protocol
