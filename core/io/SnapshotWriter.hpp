#pragma once
// Writes a Snapshot (plain data, core/io/Snapshot.hpp) in the layout of a run's snapshot file,
// the inverse of read_snapshot: for files made from other sources than a run (imports, synthetic
// runs), so each writes the layout through one place.
#include <string>
#include <vector>

#include "common/Vec3.hpp"
#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"

namespace bedshear {

// The grains' state (id, position, velocity, omega, radius, species), force_fluid and
// force_contact when not empty, the contacts when `with_contacts` (empty arrays allowed), the
// species names, the box and the time and step attributes. Other datasets (extra force parts)
// are the caller's, written into the same file.
void write_snapshot_layout(h5::File& f, const Snapshot& s, bool with_contacts);

// One extra per-grain force dataset [N] with its doc attribute; nothing when `v` is empty.
void write_force_part(h5::File& f, const std::string& name, const std::vector<Vec3>& v,
                      const std::string& doc);

}  // namespace bedshear
