// The particle state as a plain struct of arrays (Cabana / jax-md style): no physics here.
// Index layout: grains [0, n_grains), wall particles [wall_begin, plate_begin), plate particles
// [plate_begin, size()). Wall particles never move; plate particles move rigidly with the plate.
#pragma once
#include <cstdint>
#include <vector>

#include "yieldscale/core/box.hpp"
#include "yieldscale/core/vec.hpp"

namespace ys {

enum class Kind : std::uint8_t { grain = 0, wall = 1, plate = 2 };

template <int D>
struct System {
  Box<D> box;
  std::vector<Vec<D>> pos;    // positions; periodic coordinates wrapped at neighbour rebuilds
  std::vector<Vec<D>> vel;    // velocities (grains; plate particles carry the plate velocity)
  std::vector<Vec<D>> force;  // contact forces of the current configuration
  std::vector<double> diameter;
  std::vector<double> mass;
  std::vector<double> drag;  // B_i
  std::vector<Kind> kind;
  std::size_t n_grains = 0;
  std::size_t wall_begin = 0;
  std::size_t plate_begin = 0;

  std::size_t size() const { return pos.size(); }
  std::size_t n_wall() const { return plate_begin - wall_begin; }
  std::size_t n_plate() const { return size() - plate_begin; }

  void add(const Vec<D>& p, double d, double m, double b, Kind k) {
    pos.push_back(p);
    vel.push_back(Vec<D>{});
    force.push_back(Vec<D>{});
    diameter.push_back(d);
    mass.push_back(m);
    drag.push_back(b);
    kind.push_back(k);
  }
};

}  // namespace ys
