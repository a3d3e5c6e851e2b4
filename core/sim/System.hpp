#pragma once
// The state a run advances: plain data shared by the effects. Effects own their private state
// (contact history, solver workspace); what other effects must see lives here.
#include <memory>
#include <vector>

#include "grains/GrainSet.hpp"
#include "grains/Material.hpp"
#include "mesh/FluidField.hpp"
#include "sim/Domain.hpp"
#include "sim/EnergyTally.hpp"

namespace bedshear {

struct CouplingState;

struct Clock {
  double time = 0;            // s
  long long step = 0;         // DEM steps taken
  double dt = 1e-6;           // DEM step, s
  int coupling_interval = 1;  // DEM steps per fluid step
  double fluid_dt() const { return dt * coupling_interval; }
};

struct System {
  Domain domain;
  std::vector<Material> materials;
  std::vector<Species> species;
  GrainSet grains;
  Vec3 gravity{};  // set by the gravity effect; zero without it
  // Per wall plane (walls' order: x, y, z, low side first), the contact force of the grains on
  // it at the last force evaluation, N; set by the walls effect, empty without it.
  std::vector<Vec3> wall_load;
  std::unique_ptr<FluidField> fluid;  // created by the fluid effect; null without it
  Clock clock;
  // State the coupling effects share (kernel weights), see coupling/CouplingState.hpp; null
  // without coupling effects. Declared, not defined, here: sim knows nothing of the coupling.
  std::shared_ptr<CouplingState> coupling;
  // The contact effects' energy tally of the latest evaluation; created by the energy probe, null
  // without it (then nothing is tallied).
  std::unique_ptr<EnergyTally> energy;
  // Whether the force evaluation under way keeps each contact's force for the snapshot that may
  // read its state (ContactSlots::forces_kept); set by the time loop (Simulation::step).
  bool keep_contact_forces = true;

  const Material& material_of(std::size_t grain) const {
    return materials[species[grains.species[grain]].material];
  }
};

}  // namespace bedshear
