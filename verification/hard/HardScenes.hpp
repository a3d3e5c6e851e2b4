#pragma once
// Pieces of the stability suite's scenes: the paper's glass, grain lattices and a dense bed, as
// scene text (the same files a user writes).
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear::verify::hard {

// The paper's glass (E = 0.46 GPa, nu = 0.245, mu = 0.6) at density rho and restitution e.
inline std::string glass(double e = 0.051, double rho = 2500) {
  return fmt::format(R"(
[[materials]]
name = "glass"
density = {}
restitution = {}
)",
                     rho, e);
}

inline std::string rows(const std::vector<Vec3>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    s += fmt::format("{}[{:.17g}, {:.17g}, {:.17g}]", i ? ", " : "", v[i].x, v[i].y, v[i].z);
  return s + "]";
}

// Explicit grains of one diameter (velocities optional).
inline std::string grains(const std::vector<Vec3>& x, double d, const std::vector<Vec3>& v = {}) {
  std::string s = fmt::format(
      "\n[[grains]]\nspecies = \"s\"\nmaterial = \"glass\"\ndiameters = [{}]\npositions = {}\n", d,
      rows(x));
  if (!v.empty()) s += "velocities = " + rows(v) + "\n";
  return s;
}

// A cubic box of side `w` by `h`, periodic in x and y: the floor, and a lid moving at `lid` m/s
// (a fixed top wall when 0).
inline std::string box(double w, double h, double lid = 0) {
  return fmt::format(
      "\n[domain]\nsize = [{0:.17g}, {0:.17g}, {1:.17g}]\nperiodic_x = true\nperiodic_y = "
      "true\n{2}\n",
      w, h, lid == 0 ? std::string("lid = false") : fmt::format("lid_velocity = [[0.0, {}]]", lid));
}

// Contacts and walls (with the same extra keys, e.g. the tensile variant) and the probes the suite
// reads.
inline std::string dry_effects(const std::string& keys = "") {
  return "\n[effects.contacts]\n" + keys + "[effects.walls]\n" + keys +
         "[probes.energy]\n[probes.wall_force]\n";
}

// The liquid on `cells`, the void fraction with its keys and every fluid force of the paper.
inline std::string liquid(const std::string& cells, const std::string& void_fraction) {
  return "\n[effects.fluid]\ncells = " + cells + "\n[effects.void_fraction]\n" + void_fraction +
         "\n[effects.drag]\n[effects.pressure_gradient]\n[effects.viscous_force]\n"
         "[effects.virtual_mass]\n";
}

// nx x ny x nz grains at `pitch` from the lowest centre `lo`.
inline std::vector<Vec3> lattice(const Vec3& lo, double pitch, int nx, int ny, int nz) {
  std::vector<Vec3> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.push_back(lo + Vec3{i * pitch, j * pitch, k * pitch});
  return x;
}

// Velocities with components uniform in [-speed, speed], the same on every machine (the raw
// 64-bit engine output is portable; the standard distributions are not).
inline std::vector<Vec3> random_velocities(std::size_t n, double speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return speed * (2 * std::ldexp(static_cast<double>(rng() >> 11), -53) - 1); };
  std::vector<Vec3> v(n);
  for (auto& x : v) x = {u(), u(), u()};
  return v;
}

// The dense bed of the coupled cases: 2 mm grains on a body-centred cubic lattice of packing
// 0.64 (the random close packing of the paper's settled bed), 3 x 3 cubes of side a wide and 3
// high, resting on the floor: 54 grains, top at 7.9 mm in a box of 3a x 3a x `height` (16 mm
// unless said), periodic in x and y, cells 2 mm high. Nearest centres sqrt(3)/2 a = 2.04 mm apart:
// no overlap.
struct DenseBed {
  double d = 2e-3;
  double a = std::cbrt(2 * std::numbers::pi / 6 * 8e-9 / 0.64);
  double width() const { return 3 * a; }
  double height = 0.016;
  std::vector<Vec3> positions() const {
    std::vector<Vec3> x;
    const double r = d / 2;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          x.push_back({(i + 0.25) * a, (j + 0.25) * a, r + k * a});
          x.push_back({(i + 0.75) * a, (j + 0.75) * a, r + (k + 0.5) * a});
        }
    return x;
  }
  // Box, glass, the bed and every effect of the paper's coupled runs, the lid at `lid` m/s.
  std::string scene(double lid, const std::string& void_fraction) const {
    return box(width(), height, lid) + glass() + grains(positions(), d) + "\n[effects.gravity]\n" +
           dry_effects() +
           liquid(fmt::format("[3, 3, {}]", std::lround(height / 0.002)), void_fraction);
  }
};

}  // namespace bedshear::verify::hard
