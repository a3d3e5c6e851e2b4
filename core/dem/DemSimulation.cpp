#include "dem/DemSimulation.hpp"

#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"
#include "sim/MakeEffect.hpp"

namespace bedshear {

Simulation make_dem_simulation(System sys, const DemOptions& opt) {
  std::vector<std::unique_ptr<Effect>> effects;
  if (opt.gravity) effects.push_back(make_effect<Gravity>(sys, {{"g", opt.g}}));
  effects.push_back(make_effect<Contacts>(
      sys,
      {{"tensile", opt.tensile}, {"skin", opt.skin}, {"max_impact_speed", opt.max_impact_speed}}));
  if (opt.walls)
    effects.push_back(make_effect<Walls>(sys, {{"tensile", opt.tensile},
                                               {"convention", opt.wall_convention},
                                               {"max_impact_speed", opt.max_impact_speed}}));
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
