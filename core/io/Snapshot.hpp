#pragma once
// One snapshot of a run as stored in its HDF5 file, as plain data: what render/ and analysis
// read back. The layout on disk is documented in docs/output.md:
//   /snapshots/<6-digit index>/            attributes: time [s], step
//     grains/id (N, int64), position (N x 3, m), velocity (N x 3, m/s), omega (N x 3, rad/s),
//            radius (N, m), species (N, int32), force_fluid (N x 3, N), force_contact (N x 3, N)
//     contacts/i, j (M, int64 grain ids), point (M x 3, m), force_normal (M x 3, N),
//            force_tangential (M x 3, N)                       (present when contacts are on)
//     fluid/alpha (cells), u (cells x 3) ...                   (present when the fluid is on)
//   /species/names (strings)   /timeseries/<name> (rows)   /scene (the scene file's text)
#include <cstdint>
#include <string>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

struct GrainsSnapshot {
  std::vector<std::int64_t> id;
  std::vector<Vec3> position, velocity, omega, force_fluid, force_contact;
  std::vector<double> radius;
  std::vector<int> species;
};

struct ContactsSnapshot {
  std::vector<std::int64_t> i, j;  // grain ids; j < 0 for a wall (-1 - wall index)
  std::vector<Vec3> point, force_normal, force_tangential;
};

struct Snapshot {
  double time = 0;
  long long step = 0;
  std::vector<std::string> species_names;
  Vec3 box_lo, box_hi;
  GrainsSnapshot grains;
  ContactsSnapshot contacts;  // empty when the run had no contacts
};

// Indices of the snapshots in `file`, in time order. Throws IoError naming the file.
std::vector<int> list_snapshots(const std::string& file);
// Reads snapshot `index` of `file`. Throws IoError naming the file and the missing dataset.
Snapshot read_snapshot(const std::string& file, int index);

}  // namespace bedshear
