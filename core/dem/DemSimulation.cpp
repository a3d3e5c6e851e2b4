#include "dem/DemSimulation.hpp"

#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"
#include "sim/MakeEffect.hpp"

namespace bedshear {

namespace {
// `key` = *value in `set` when the option is given.
template <class T>
void put(std::map<std::string, Value>& set, const std::string& key, const std::optional<T>& value) {
  if (value) set[key] = *value;
}
}  // namespace

Simulation make_dem_simulation(System sys, const DemOptions& opt) {
  std::vector<std::unique_ptr<Effect>> effects;
  std::map<std::string, Value> gravity, contacts, walls;
  put(gravity, "g", opt.g);
  put(contacts, "tensile", opt.tensile);
  put(contacts, "skin", opt.skin);
  put(contacts, "max_impact_speed", opt.max_impact_speed);
  put(walls, "tensile", opt.tensile);
  put(walls, "convention", opt.wall_convention);
  put(walls, "max_impact_speed", opt.max_impact_speed);
  put(walls, "skin", opt.wall_skin);
  if (opt.gravity) effects.push_back(make_effect<Gravity>(sys, gravity));
  effects.push_back(make_effect<Contacts>(sys, contacts));
  if (opt.walls) effects.push_back(make_effect<Walls>(sys, walls));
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
