#include "probes/FluidVelocity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

SectionSchema FluidVelocity::schema() {
  return {"fluid_velocity",
          "Time series of the liquid velocity at given points (fluid_velocity/<k>/x|y|z, m/s, "
          "k the point's row).",
          {table("points", "m", "rows [x, y, z] inside the box").def(Table{})},
          {"fluid"}};
}

FluidVelocity::FluidVelocity(const Params& p, System& sys) {
  for (const auto& r : p.table("points")) {
    if (r.size() != 3)
      throw InputError("fluid_velocity.points", "each row must be [x, y, z]",
                       "write points = [[0.01, 0.005, 0.002]]");
    const Vec3 x{r[0], r[1], r[2]};
    for (int a = 0; a < 3; ++a)
      if (x[a] < sys.domain.lo[a] || x[a] > sys.domain.hi[a])
        throw InputError("fluid_velocity.points",
                         fmt::format("[{:g}, {:g}, {:g}] lies outside the box", x.x, x.y, x.z),
                         "choose points inside [domain] origin .. origin + size");
    points_.push_back(x);
  }
  if (points_.empty())
    throw InputError("fluid_velocity.points", "no point given", "write points = [[x, y, z]]");
}

Vec3 FluidVelocity::at(const System& sys, const Vec3& p) {
  const FluidField& f = *sys.fluid;
  const Grid& g = f.grid;
  // x: periodic neighbours; y: clamped to the outer centres.
  const double sx = (p.x - g.lo.x) / g.dx() - 0.5;
  const double fx = std::floor(sx), wx = sx - fx;
  const int i0 = ((static_cast<int>(fx) % g.nx) + g.nx) % g.nx, i1 = (i0 + 1) % g.nx;
  const double sy = std::clamp((p.y - g.lo.y) / g.dy() - 0.5, 0.0, g.ny - 1.0);
  const int j0 = std::min(static_cast<int>(sy), g.ny - 1), j1 = std::min(j0 + 1, g.ny - 1);
  const double wy = sy - j0;
  // z: nodes are the floor, the cell centres and the lid.
  const double u_lid = sys.domain.lid ? sys.domain.lid_schedule.velocity(sys.clock.time) : 0.0;
  auto column = [&](int k) -> Vec3 {  // k = -1: floor, nz: lid
    if (k < 0) return {};
    if (k >= g.nz) return {u_lid, 0, 0};
    auto u = [&](int i, int j) { return f.u[g.index(i, j, k)]; };
    return (1 - wy) * ((1 - wx) * u(i0, j0) + wx * u(i1, j0)) +
           wy * ((1 - wx) * u(i0, j1) + wx * u(i1, j1));
  };
  int k = 0;
  while (k < g.nz && g.zc(k) <= p.z) ++k;  // p lies between node k - 1 and node k
  const double z0 = k == 0 ? g.lo.z : g.zc(k - 1), z1 = k == g.nz ? g.hi.z : g.zc(k);
  const double wz = z1 > z0 ? (p.z - z0) / (z1 - z0) : 0.0;
  return (1 - wz) * column(k - 1) + wz * column(k);
}

void FluidVelocity::probe(const System& sys, std::map<std::string, double>& out) const {
  const char* xyz[3] = {"x", "y", "z"};
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Vec3 u = at(sys, points_[k]);
    for (int a = 0; a < 3; ++a) out[fmt::format("fluid_velocity/{}/{}", k, xyz[a])] = u[a];
  }
}

}  // namespace bedshear
