#include "bench/dem/BedFromDump.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <numeric>
#include <sstream>
#include <vector>

#include "common/Error.hpp"
#include "dem/DemSimulation.hpp"

namespace bedshear::bench {

System bed_from_dump(const std::string& file, double Lx, double Ly, double dt) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read the dump " + file);
  std::string line;
  std::vector<std::string> cols;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      for (std::string c; h >> c;) cols.push_back(c);
      break;
    }
  auto col = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
  };
  const int cid = col("id"), ctype = col("type"), crad = col("radius"), cx = col("x"),
            cvx = col("vx"), cwx = col("omegax");
  if (cid < 0 || ctype < 0 || crad < 0 || cx < 0 || cvx < 0)
    throw IoError(file + ": needs columns id type radius x y z vx vy vz");
  struct Row {
    long long id;
    int type;
    double r;
    Vec3 x, v, w;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> v;
    for (double a; s >> a;) v.push_back(a);
    if (v.size() < cols.size()) continue;
    Row r{static_cast<long long>(v[cid]), static_cast<int>(v[ctype]),       v[crad],
          {v[cx], v[cx + 1], v[cx + 2]},  {v[cvx], v[cvx + 1], v[cvx + 2]}, {}};
    if (cwx >= 0) r.w = {v[cwx], v[cwx + 1], v[cwx + 2]};
    rows.push_back(r);
  }
  const double cell = 3.2e-3;
  auto key = [&](const Row& r) {
    const long long ix = static_cast<long long>(r.x.x / cell),
                    iy = static_cast<long long>(r.x.y / cell),
                    iz = static_cast<long long>(r.x.z / cell);
    return (iz * 1000 + iy) * 1000 + ix;
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const Row& a, const Row& b) { return key(a) < key(b); });

  Material glass;
  glass.name = "glass";
  glass.restitution = 0.051;
  glass.friction = 0.6;
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {Lx, Ly, 0.04};
  d.periodic[0] = true;
  d.periodic[1] = d.periodic[2] = false;
  d.lid = false;
  System sys = single_material_system(glass, d, dt);
  sys.species = {Species{"small", 0}, Species{"large", 0}};  // LIGGGHTS types 1, 2
  for (const Row& r : rows)
    sys.grains.add(r.id, d.wrap(r.x), 2 * r.r, glass.density, r.type - 1, r.v, r.w);
  return sys;
}

void TopDrag::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.position[i].z > zc_)
      g.force[i].x += 3 * std::numbers::pi * mu_ * 2 * g.radius[i] * (u_ - g.velocity[i].x);
}

Simulation peer_simulation(System sys, const PeerRun& run) {
  DemOptions o;
  o.gravity = true;
  o.skin = run.skin;
  Simulation sim = make_dem_simulation(std::move(sys), o);
  if (run.shear) sim.effects().push_back(std::make_unique<TopDrag>(run.z_c, run.mu, run.U));
  return sim;
}

}  // namespace bedshear::bench
