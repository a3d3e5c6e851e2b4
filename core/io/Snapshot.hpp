#pragma once
// One snapshot of a run as stored in its HDF5 file, as plain data: what render/ and analysis
// read back. Each snapshot is one file <folder>/snapshots/NNNNNN.h5 (layout in docs/output.md):
//   /  attributes: time [s], step
//   grains/id (N, int64), position (N x 3, m), velocity (N x 3, m/s), omega (N x 3, rad/s),
//          radius (N, m), species (N, int32), force (N x 3, N: applied force of the step),
//          force_<part> of each effect that makes one (gravity, contact_grains, contact_walls,
//          drag, pressure, viscous, virtual_mass) and the sums force_contact (F_c) and
//          force_fluid (F_fp) (N x 3, N; when the effects that make them are on)
//   contacts/i, j (M, grain ids; j < 0 for a wall), point (M x 3, m), force_normal (M x 3, N),
//          force_tangential (M x 3, N)                          (when contacts are on)
//   fluid/velocity, alpha, pressure (cells), grid/x, y, z (cell edges); attributes nx, ny,
//          nz, layout                                           (when the fluid is on)
//   species (names), box/lo, box/hi (m)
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

// Paths of the snapshot files of a run's output folder, in order ("" list when none).
std::vector<std::string> list_snapshots(const std::string& folder);
// Reads one snapshot file and checks every array against grains/id (rows, finite values,
// species and contact ends that exist). Throws IoError naming the file and the dataset.
Snapshot read_snapshot(const std::string& file);
// Only the time of a snapshot file (its root attribute): to choose a window without reading it.
double read_snapshot_time(const std::string& file);

}  // namespace bedshear
