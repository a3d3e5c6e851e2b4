// What of a scene LIGGGHTS 3.8 can run as bedshear would, and the refusals of the rest.
#include <fmt/format.h>

#include "common/Error.hpp"
#include "interop/LiggghtsDeck.hpp"

namespace bedshear {

namespace {

constexpr const char* kRemedy = "run this scene with `bedshear run`";

const EffectConfig* find(const Scene& s, const std::string& name) {
  for (const auto& e : s.effects)
    if (e.name == name) return &e;
  return nullptr;
}

[[noreturn]] void refuse(const Scene& s, const std::string& where, const std::string& what,
                         const std::string& remedy) {
  throw InputError(s.file + ": " + where, what + "; LIGGGHTS cannot run it as bedshear does",
                   remedy);
}

}  // namespace

void check_liggghts_mappable(const Scene& s, const EffectRegistry& registry) {
  for (const auto& e : s.effects) {
    const EffectEntry* entry = registry.find(e.name);
    const bool probe = entry && entry->probe;
    if (probe)
      refuse(s, "[probes." + e.name + "]", "a bedshear probe",
             "remove [probes." + e.name + "] (LIGGGHTS's thermo and dumps are what it writes)");
    if (e.name != "gravity" && e.name != "contacts" && e.name != "walls")
      refuse(s, "[effects." + e.name + "]",
             "the effect '" + e.name + "' acts with the liquid (LIGGGHTS runs dry grains only)",
             "export a DEM-only scene (gravity, contacts, walls), e.g. the settling stage; "
             "or " +
                 std::string(kRemedy));
  }
  const EffectConfig* contacts = find(s, "contacts");
  if (!contacts)
    refuse(s, "[effects]", "a scene without [effects.contacts]",
           "add [effects.contacts]: LIGGGHTS's granular pair style is the contact law");
  if (contacts->params.text("tensile") == "clipped")
    refuse(s, "[effects.contacts] key 'tensile'",
           "'clipped' calibrates the damping to the requested e, LIGGGHTS's limitForce does not "
           "(it gives e = 0.214 for 0.051)",
           "use tensile = \"kept\" (LIGGGHTS's default) or " + std::string(kRemedy));
  if (const EffectConfig* w = find(s, "walls")) {
    if (w->params.text("convention") == "rigid")
      refuse(s, "[effects.walls] key 'convention'",
             "rigid walls (LIGGGHTS's walls are half-spaces of the wall's material)",
             "use convention = \"half_space\" or " + std::string(kRemedy));
    if (w->params.text("tensile") == "clipped")
      refuse(s, "[effects.walls] key 'tensile'", "clipped wall forces",
             "use tensile = \"kept\" or " + std::string(kRemedy));
    if (w->params.text("material").empty())
      for (const Species& sp : s.species) {
        const Material& a = s.materials[static_cast<std::size_t>(sp.material)];
        const Material& b = s.materials[static_cast<std::size_t>(s.species[0].material)];
        if (a.youngs_modulus != b.youngs_modulus || a.poisson_ratio != b.poisson_ratio)
          refuse(s, "[effects.walls] key 'material'",
                 "the walls take each grain's own material and the species' materials differ "
                 "in stiffness (a LIGGGHTS wall has one material)",
                 "name the walls' material: [effects.walls] material = \"NAME\"");
      }
    const LidSchedule& lid = s.domain.lid_schedule;
    if (s.domain.lid && !s.domain.periodic[2])
      for (double u : lid.u)
        if (u != lid.velocity(0))
          refuse(s, "[domain] key 'lid_velocity'",
                 "the lid's speed changes in time (a LIGGGHTS primitive wall shears at one "
                 "speed)",
                 "export a stage of constant lid speed, or " + std::string(kRemedy));
  }
  if (s.output.trajectories.on)
    refuse(s, "[trajectories]", "trajectories.h5 is bedshear's",
           "remove [trajectories]: the atom dumps hold every grain at every dump");
  if (s.run.dt <= 0 || s.run.end_time <= 0)
    throw Error("export-liggghts: a validated scene has dt and end_time > 0");
}

}  // namespace bedshear
