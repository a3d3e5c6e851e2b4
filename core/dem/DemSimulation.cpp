#include "dem/DemSimulation.hpp"

#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"

namespace bedshear {

Simulation make_dem_simulation(System sys, const DemOptions& opt) {
  std::vector<std::unique_ptr<Effect>> effects;
  if (opt.gravity) {
    Params p = Params::defaults(Gravity::schema());
    p.set("g", opt.g);
    effects.push_back(std::make_unique<Gravity>(p, sys));
  }
  {
    Params p = Params::defaults(Contacts::schema());
    p.set("tensile", opt.tensile);
    p.set("skin", opt.skin);
    p.set("max_impact_speed", opt.max_impact_speed);
    effects.push_back(std::make_unique<Contacts>(p, sys));
  }
  if (opt.walls) {
    Params p = Params::defaults(Walls::schema());
    p.set("tensile", opt.tensile);
    p.set("convention", opt.wall_convention);
    p.set("max_impact_speed", opt.max_impact_speed);
    effects.push_back(std::make_unique<Walls>(p, sys));
  }
  return Simulation(std::move(sys), std::move(effects));
}

System single_material_system(const Material& m, const Domain& d, double dt) {
  System s;
  s.domain = d;
  s.materials = {m};
  s.species = {Species{"grains", 0}};
  s.clock.dt = dt;
  return s;
}

}  // namespace bedshear
