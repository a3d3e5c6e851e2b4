#pragma once
// One frame of a LIGGGHTS run in bedshear's snapshot layout (docs/output.md): the atoms of a
// `dump custom` frame and, when given, the grain-grain contacts of the `dump local` frame of
// `compute pair/gran/local` at the same timestep.
#include <string>
#include <vector>

#include "interop/LiggghtsDump.hpp"
#include "io/Snapshot.hpp"

namespace bedshear {

// What the importer knows beyond the dumps.
struct ImportSettings {
  double dt = 0;                     // s: time = timestep x dt
  std::vector<std::string> species;  // name of atom type k + 1
  // Keywords of the `compute pair/gran/local` the contact dump writes (LIGGGHTS writes their
  // columns in its own fixed order, whatever the order given; the dump's header does not say).
  std::vector<std::string> contact_keywords{"pos", "id", "force_normal", "force_tangential",
                                            "contactPoint"};
  // A dry run (gravity and contacts the only forces): with the densities of the species and
  // gravity, f = m g + F_c gives force_gravity, force_contact and force_contact_walls.
  bool dry = false;
  std::vector<double> density;  // kg/m^3 of atom type k + 1
  Vec3 gravity;                 // m/s^2
};

struct ImportedFrame {
  Snapshot snapshot;
  std::vector<Vec3> force;                 // LIGGGHTS's f (the total), when the dump has fx fy fz
  std::vector<Vec3> force_gravity;         // dry runs: m g
  std::vector<Vec3> force_contact_grains;  // the sum of the pair contacts on each grain
  std::vector<Vec3> force_contact_walls;   // dry runs: F_c less the pair contacts
  std::vector<std::string> notes;          // columns missing and what was written instead
};

// The atoms frame (and the contacts frame, null when there is none) as a snapshot. Throws
// InputError naming the file, line and column for a missing column, an id twice, a type
// without a species, a contact of an unknown atom or a contact dump of the wrong width.
ImportedFrame import_frame(const DumpFrame& atoms, const DumpFrame* contacts,
                           const ImportSettings& settings);

// Width of each `compute pair/gran/local` keyword's columns, in LIGGGHTS's output order.
struct LocalKeyword {
  const char* name;
  int width;
};
const std::vector<LocalKeyword>& pair_gran_local_keywords();

}  // namespace bedshear
