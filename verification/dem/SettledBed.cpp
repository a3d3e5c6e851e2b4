// A bidisperse bed of the paper's glass (d = 2 and 3 mm, sigma 0.1 mm truncated at +-0.2 mm,
// V_small/V_large = 1.5) generated large-below-small without overlap and settled under gravity,
// no fluid: x periodic, side walls in y, bottom wall and a fixed top wall. Checks: the kinetic
// energy decays by orders of magnitude and no grain leaves the box. The packing fraction of the
// bed core (whole footprint) and the coordination number are reported beside LIGGGHTS's 0.60 and
// 4.7 (measured with LIGGGHTS on a bed poured at 0.5 m/s: another protocol, so not a check).
// Full: about 1 000 grains on a 30 x 15 mm footprint, dt = 1e-6 s. Quick (the test suite): a
// quarter of the footprint (about 250 grains) at dt = 2e-6 s (18 % of the Rayleigh time).
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "dem/Contacts.hpp"
#include "dem/DemSimulation.hpp"
#include "grains/Generation.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

namespace {
// Volume of a sphere (centre z, radius r) between the planes z = a and z = b.
double slab_volume(double z, double r, double a, double b) {
  auto below = [&](double h) {  // volume of the part below height h
    const double u = std::clamp(h - (z - r), 0.0, 2 * r);
    return std::numbers::pi * u * u * (3 * r - u) / 3;
  };
  return below(b) - below(a);
}
}  // namespace

CaseResult settled_bed(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "settled_bed";
  const double Lx = opt.quick ? 0.015 : 0.03, Ly = opt.quick ? 0.0075 : 0.015;
  const double dt = opt.quick ? 2e-6 : 1e-6;
  r.summary = std::string("Bidisperse glass bed settling under gravity (no fluid), ") +
              (opt.quick ? "quick variant: 15 x 7.5 mm footprint, dt = 2e-6 s"
                         : "30 x 15 mm footprint, dt = 1e-6 s") +
              ": kinetic energy decay, escapes, core packing fraction and coordination.";
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {Lx, Ly, 0.06};
  d.periodic[0] = true;
  d.periodic[1] = d.periodic[2] = false;
  d.lid = false;
  System sys = single_material_system(paper_glass(0.051), d, dt);
  sys.species = {Species{"large", 0}, Species{"small", 0}};
  // Solid volume of a 21 mm bed at 0.6, split 1 : 1.5 between large and small.
  const double solid = 0.6 * Lx * Ly * 0.021;
  const bool periodic[3] = {true, false, false};
  GrainBatch large;
  large.species = "large";
  large.solid_volume = 0.4 * solid;
  large.diameter_mean = 3e-3;
  large.diameter_std = 1e-4;
  large.diameter_cut = 2e-4;
  large.region_lo = {0, 0, 0};
  large.region_hi = {Lx, Ly, 0.022};
  large.seed = 11;
  GrainBatch small = large;
  small.species = "small";
  small.solid_volume = 0.6 * solid;
  small.diameter_mean = 2e-3;
  small.region_lo = {0, 0, 0.022};
  small.region_hi = {Lx, Ly, 0.06};
  small.seed = 12;
  generate_batch(large, 0, d.lo, d.hi, periodic, "large", sys.grains);
  generate_batch(small, 1, d.lo, d.hi, periodic, "small", sys.grains);
  const std::size_t n = sys.grains.size();

  DemOptions o;
  o.gravity = true;
  Simulation sim = make_dem_simulation(std::move(sys), o);
  sim.initialise();
  const GrainSet& g = sim.system().grains;
  Table ts("Kinetic energy while settling",
           {"t [s]", "KE [J]", "contacts", "coordination", "neighbour builds"});
  const double t_end = opt.quick ? 0.2 : 0.3;
  const long long steps = std::llround(t_end / dt), every = std::llround(0.02 / dt);
  double ke_max = 0, ke = 0;
  const auto* contacts = dynamic_cast<const Contacts*>(sim.find("contacts"));
  for (long long k = 1; k <= steps; ++k) {
    sim.step();
    ke = g.kinetic_energy();
    ke_max = std::max(ke_max, ke);
    if (k % every == 0) {
      std::map<std::string, double> p;
      contacts->probe(sim.system(), p);
      ts.add_row({sim.system().clock.time, ke, static_cast<long long>(p["contacts/count"]),
                  p["contacts/coordination"],
                  static_cast<long long>(p["contacts/neighbour_builds"])});
    }
  }
  r.tables.push_back(ts);

  // Escapes, bed top and core packing fraction.
  long long escaped = 0;
  double z_top = 0, d_mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = g.position[i];
    if (!(x.y > 0 && x.y < Ly && x.z > 0 && x.z < d.hi.z && std::isfinite(x.x))) ++escaped;
    z_top = std::max(z_top, x.z + g.radius[i]);
    d_mean += 2 * g.radius[i] / static_cast<double>(n);
  }
  const double za = 2 * d_mean, zb = z_top - 3 * d_mean;
  double vs = 0;
  for (std::size_t i = 0; i < n; ++i) vs += slab_volume(g.position[i].z, g.radius[i], za, zb);
  const double phi = vs / (Lx * Ly * (zb - za));
  std::map<std::string, double> p;
  contacts->probe(sim.system(), p);
  Table tb("Settled bed", {"grains", "bed top [m]", "core [m]", "packing fraction",
                           "LIGGGHTS (core)", "coordination", "LIGGGHTS", "wall [s]"});
  tb.add_row({static_cast<long long>(n), z_top,
              std::to_string(za).substr(0, 6) + " - " + std::to_string(zb).substr(0, 6), phi, 0.60,
              p["contacts/coordination"], 4.7, timer.seconds()});
  r.tables.push_back(tb);
  r.checks.push_back({"final / peak kinetic energy", ke / ke_max, 0.0, 1e-4, false,
                      "settled: decayed by four orders"});
  r.checks.push_back({"grains outside the box", static_cast<double>(escaped), 0.0, 0.0, false,
                      "walls hold every grain"});
  // Packing and coordination are reported, not checked: LIGGGHTS's 0.60 and 4.7 are for a bed
  // poured at 0.5 m/s (denser by impact) and measured away from the side walls; this bed is
  // dropped from rest and phi is over the whole footprint, side-wall layers included.
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
