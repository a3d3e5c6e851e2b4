// The contacts and walls effects through the time loop: lazy neighbour search, conservation,
// history across rebuilds and periodic wraps, restart bit-for-bit, step limits, published list.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numbers>
#include <random>

#include "dem/Contacts.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/RayleighTime.hpp"
#include "dem/Walls.hpp"
#include "grains/Generation.hpp"
#include "tests/dem/FallingBed.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

using test::falling_bed;
using test::glass;
using test::open_box;

TEST(Contacts, OneGrainBuildsNoNeighbourSearch) {
  System s = single_material_system(glass(), open_box(), 1e-6);
  s.grains.add(0, {0.01, 0.01, 0.00101}, 2e-3, 2500, 0, {0.1, 0, -0.1});
  Simulation sim = make_dem_simulation(std::move(s));
  for (int k = 0; k < 400; ++k) sim.step();
  const auto* c = dynamic_cast<const Contacts*>(sim.find("contacts"));
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->has_neighbour_search());
  EXPECT_GT(sim.system().grains.velocity[0].z, 0.0);  // the floor did act

  System s2 = single_material_system(glass(), open_box(), 1e-6);
  s2.grains.add(0, {0.005, 0.01, 0.01}, 2e-3, 2500, 0);
  s2.grains.add(1, {0.012, 0.01, 0.01}, 2e-3, 2500, 0);
  Simulation sim2 = make_dem_simulation(std::move(s2));
  sim2.step();
  EXPECT_TRUE(dynamic_cast<const Contacts*>(sim2.find("contacts"))->has_neighbour_search());
}

TEST(Contacts, MomentumAndAngularMomentumConservedWithoutWalls) {
  Domain d;
  d.lo = {-1, -1, -1};
  d.hi = {1, 1, 1};
  d.periodic[0] = false;
  System s = single_material_system(glass(0.3), d, 2e-6);
  GrainBatch b;
  b.count = 50;
  b.diameter_mean = 2e-3;
  b.diameter_std = 1e-4;
  b.diameter_cut = 2e-4;
  b.region_lo = {0, 0, 0};
  b.region_hi = {0.01, 0.01, 0.01};
  generate_batch(b, 0, d.lo, d.hi, d.periodic, "g", s.grains);
  for (std::size_t i = 0; i < s.grains.size(); ++i)  // converge on the centre, spinning
    s.grains.velocity[i] = -10.0 * (s.grains.position[i] - Vec3{0.005, 0.005, 0.005});
  s.grains.omega[0] = {0, 50, 0};
  DemOptions o;
  o.walls = false;
  Simulation sim = make_dem_simulation(std::move(s), o);
  const GrainSet& g = sim.system().grains;
  auto angular = [&] {
    Vec3 L;
    for (std::size_t i = 0; i < g.size(); ++i)
      L += g.mass[i] * cross(g.position[i], g.velocity[i]) + g.inertia[i] * g.omega[i];
    return L;
  };
  const Vec3 p0 = g.momentum(), L0 = angular();
  double pscale = 0;
  for (std::size_t i = 0; i < g.size(); ++i) pscale += g.mass[i] * norm(g.velocity[i]);
  const auto* c = dynamic_cast<const Contacts*>(sim.find("contacts"));
  std::size_t most = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    most = std::max(most, c->contact_count());
  }
  EXPECT_GT(c->neighbour_list()->builds(), 1);
  EXPECT_GT(most, 5u);
  EXPECT_LT(norm(g.momentum() - p0), 1e-12 * pscale);
  EXPECT_LT(norm(angular() - L0), 1e-12 * pscale * 0.01);
}

TEST(Contacts, HistoryIsCarriedAcrossRebuildsBitForBit) {
  // Pair forces are summed in (i, j) order whatever the list holds, so a run whose list is
  // rebuilt hundreds of times must equal one that almost never rebuilds, if the springs carry.
  // In a fixed grain order: a re-sort at each rebuild would change the order of the sums.
  auto run = [](double skin, long long& builds) {
    DemOptions o;
    o.gravity = true;
    o.skin = skin;
    Simulation sim = make_dem_simulation(falling_bed(), o);
    sim.set_grain_order(false);
    for (int k = 0; k < 30000; ++k) sim.step();
    const auto* c = dynamic_cast<const Contacts*>(sim.find("contacts"));
    builds = c->neighbour_list()->builds();
    EXPECT_GT(c->contact_count(), 30u);
    return sim.system().grains;
  };
  long long few = 0, many = 0;
  const GrainSet a = run(2e-3, few), b = run(2e-5, many);
  EXPECT_GT(many, 20 * few);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << i;
  }
}

TEST(Walls, NearListsChangeNoBit) {
  // Grains falling on the floor and sliding along it, the walls listing the grains within 0.2 mm
  // of a plane (listed again as they fall, whenever a coordinate along a wall's axis has changed
  // by half of it) or within 5 cm (every grain, listed once): the same bits. So the lists may be
  // tested along the walls' axes alone.
  auto run = [](double wall_skin) {
    DemOptions o;
    o.gravity = true;
    o.wall_skin = wall_skin;
    Simulation sim = make_dem_simulation(falling_bed(), o);
    for (int k = 0; k < 20000; ++k) sim.step();
    EXPECT_GT(dynamic_cast<const Walls*>(sim.find("walls"))->contact_count(), 10u);
    return sim.system().grains;
  };
  const GrainSet a = run(2e-4), b = run(0.05);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << i;
  }
}

TEST(Contacts, PairSlidingAcrossThePeriodicBoundaryFeelsNoBoundary) {
  // Two grains pressed together and sheared, once straddling x = 0 and once in the middle.
  auto run = [](double x0) {
    Domain d = open_box();
    System s = single_material_system(glass(0.5), d, 1e-6);
    s.grains.add(0, {x0, 0.01, 0.01}, 2e-3, 2500, 0, {0.05, 0.02, -0.01});
    s.grains.add(1, {x0 + 1.97e-3, 0.01, 0.0102}, 2e-3, 2500, 0, {-0.05, 0, 0.01});
    DemOptions o;
    o.walls = false;
    Simulation sim = make_dem_simulation(std::move(s), o);
    for (int k = 0; k < 300; ++k) sim.step();
    GrainSet g = sim.system().grains;
    g.permute(id_order(g.id));  // grain i is grain id i, whatever order the run kept them in
    return g;
  };
  const GrainSet a = run(0.019), b = run(0.009);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(norm(a.velocity[i] - b.velocity[i]), 0.0, 1e-9);
    EXPECT_NEAR(norm(a.omega[i] - b.omega[i]), 0.0, 1e-6);
  }
  EXPECT_GT(norm(a.omega[0]), 1.0);   // the tangential spring did work
  EXPECT_LT(a.position[1].x, 0.005);  // grain 1 did wrap
}

TEST(Contacts, ForcesAreHertzMindlinOfEachListedPairFromTheGrains) {
  // A lattice of grains of scattered sizes and densities, slightly overlapping, moving and
  // spinning at random. The first evaluation (spring step 0, v* = v) equals hertz_mindlin() of
  // each listed pair, R* and m* from the two grains, summed in list order, bit for bit.
  System s = single_material_system(glass(0.3), open_box(), 1e-6);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  auto vec = [&](double a) { return Vec3{a * u(rng), a * u(rng), a * u(rng)}; };
  long long id = 0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int c = 0; c < 4; ++c) {
        const Vec3 x{0.004 + 1.99e-3 * a, 0.005 + 1.99e-3 * b, 0.005 + 1.99e-3 * c};
        s.grains.add(id++, x, 2e-3 * (1 + 0.02 * u(rng)), 2500 * (1 + 0.2 * u(rng)), 0, vec(0.05),
                     vec(10));
      }
  DemOptions o;
  o.walls = false;
  Simulation sim = make_dem_simulation(std::move(s), o);
  sim.set_grain_order(false);
  sim.initialise();
  const GrainSet& g = sim.system().grains;
  const auto* contacts = dynamic_cast<const Contacts*>(sim.find("contacts"));
  const NeighbourList& list = *contacts->neighbour_list();
  const LawCoefficients law = coefficients(contacts->law(0, 0));
  const double h = sim.system().clock.dt;
  const PeriodicImage image(sim.system().domain);
  std::vector<Vec3> force(g.size()), torque(g.size());
  int touching = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(list.nbr()[k]);
      const double ri = g.radius[i], rj = g.radius[j];
      const double r_eff = ri * rj / (ri + rj),
                   m_eff = g.mass[i] * g.mass[j] / (g.mass[i] + g.mass[j]);
      const Vec3 sep = image(g.position[i], g.position[j]);
      const double dist = std::sqrt(norm2(sep));
      const double far = ri + rj + (0.5 * h * norm(g.velocity[i]) + 0.5 * h * norm(g.velocity[j]));
      if (norm2(sep) >= far * far) continue;  // not even the damping window reaches
      const Vec3 n = (1.0 / dist) * sep;
      const double d = ri + rj - dist, li = ri - 0.5 * d, lj = rj - 0.5 * d;
      const Vec3 dv = g.velocity[i] - g.velocity[j];
      const Vec3 v = contact_velocity(dv, {}, g.omega[i], g.omega[j], li, lj, n);
      ContactForce f{window_damping(law, d, dot(v, n), r_eff, m_eff, h), {}};
      if (d > 0) {
        Vec3 xi{};
        f = hertz_mindlin(law, d, n, r_eff, m_eff, v, v, 0.0, h, xi);
        ++touching;
      }
      force[i] += f.fn * n + f.ft;
      force[j] -= f.fn * n + f.ft;
      torque[i] += -(li * cross(n, f.ft));
      torque[j] += -(lj * cross(n, f.ft));
    }
  EXPECT_GT(touching, 50);
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_EQ(g.force[i], force[i]) << i;
    ASSERT_EQ(g.torque[i], torque[i]) << i;
  }
}

using test::MemoryState;

TEST(Contacts, RestartContinuesBitForBit) {
  DemOptions o;
  o.gravity = true;
  o.skin = 1e-4;
  Simulation a = make_dem_simulation(falling_bed(), o);
  for (int k = 0; k < 3000; ++k) a.step();
  MemoryState state;
  for (const auto& e : a.effects()) e->save(state);
  System copy = single_material_system(glass(0.3), a.system().domain, a.system().clock.dt);
  copy.grains = a.system().grains;
  copy.clock = a.system().clock;
  Simulation b = make_dem_simulation(std::move(copy), o);
  for (auto& e : b.effects()) e->load(state);
  b.resume();
  for (int k = 0; k < 3000; ++k) {
    a.step();
    b.step();
  }
  const GrainSet &ga = a.system().grains, &gb = b.system().grains;
  for (std::size_t i = 0; i < ga.size(); ++i) {
    ASSERT_EQ(ga.position[i], gb.position[i]) << i;
    ASSERT_EQ(ga.velocity[i], gb.velocity[i]) << i;
    ASSERT_EQ(ga.omega[i], gb.omega[i]) << i;
  }
}

TEST(Contacts, StepLimitsFromRayleighTimeAndStability) {
  System s = single_material_system(glass(0.051), open_box(), 1e-6);
  s.grains.add(0, {0.005, 0.01, 0.01}, 1.8e-3, 2500, 0);
  s.grains.add(1, {0.012, 0.01, 0.01}, 3e-3, 2500, 0);
  Simulation sim = make_dem_simulation(std::move(s));
  sim.initialise();
  const StepLimit l = sim.step_limit();
  const double G = 0.46e9 / (2 * 1.245);
  const double tr = std::numbers::pi * 0.9e-3 * std::sqrt(2500 / G) / (0.1631 * 0.245 + 0.8766);
  EXPECT_NEAR(l.warn, 0.2 * tr, 1e-15);
  EXPECT_GT(l.refuse, l.warn);
  EXPECT_LT(l.refuse, 10 * tr);
  EXPECT_NE(l.reason.find("Rayleigh"), std::string::npos);
}

TEST(Contacts, PublishedListBalancesAndMatchesTheCount) {
  DemOptions o;
  o.gravity = true;
  Simulation sim = make_dem_simulation(falling_bed(), o);
  for (int k = 0; k < 30000; ++k) sim.step();
  std::vector<Dataset> out;
  for (const auto& e : sim.effects()) e->publish(sim.system(), out);
  std::map<std::string, const Dataset*> by;
  for (const auto& d : out) by[d.name] = &d;
  ASSERT_TRUE(by.count("contacts/i") && by.count("contacts/force_normal"));
  const std::size_t m = by["contacts/i"]->shape[0];
  const std::size_t pp = dynamic_cast<const Contacts*>(sim.find("contacts"))->contact_count();
  const std::size_t pw = dynamic_cast<const Walls*>(sim.find("walls"))->contact_count();
  EXPECT_EQ(m, pp + pw);
  EXPECT_GT(pp, 30u);
  EXPECT_EQ(by["contacts/point"]->data.size(), 3 * m);
  // Sum of all contact forces on the grains = what the effects added (gravity aside).
  Vec3 sum_list, sum_grains;
  const auto& j = by["contacts/j"]->data;
  const auto& fnd = by["contacts/force_normal"]->data;
  const auto& ftd = by["contacts/force_tangential"]->data;
  for (std::size_t k = 0; k < m; ++k)
    if (j[k] < 0)
      sum_list += Vec3{fnd[3 * k] + ftd[3 * k], fnd[3 * k + 1] + ftd[3 * k + 1],
                       fnd[3 * k + 2] + ftd[3 * k + 2]};
  const GrainSet& g = sim.system().grains;
  for (std::size_t i = 0; i < g.size(); ++i)
    sum_grains += g.force[i] - g.mass[i] * sim.system().gravity;
  // Equal but for the damping of pairs within half a step of touching (their step window
  // overlaps the contact; they are not in the list): a small fraction of the weight.
  EXPECT_LT(norm(sum_list - sum_grains), 0.01 * norm(sum_grains));
}

}  // namespace
}  // namespace bedshear
