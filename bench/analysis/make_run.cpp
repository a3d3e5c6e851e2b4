// Writes a synthetic run folder for the analyze benchmark: a 10 000-grain bidisperse bed (the
// render tests' sequential deposition, ~25 000 contacts) in N snapshots through the project's
// HDF5 layer, in the layout of bedshear run (docs/output.md), and the scene it stands for.
// The bed is sheared as a bedload layer over creep (V_x decaying exponentially into the bed),
// the large grains drift up by a small step per snapshot, and the liquid and contact forces are
// buoyancy, weight and a drag that follows V_x.
// usage: make_analysis_run FOLDER [SNAPSHOTS=200] [GRAINS=10000]
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include "io/Hdf5.hpp"
#include "io/SnapshotWriter.hpp"
#include "tests/render/SyntheticBed.hpp"

namespace fs = std::filesystem;
using namespace bedshear;

namespace {

const char* kScene = R"([domain]
size = [0.1, 0.04, 0.04]
periodic_x = true
lid = true
lid_velocity = [[0.0, 0.106]]

[[materials]]
name = "glass"
density = 2500.0

[[grains]]
species = "large"
material = "glass"
positions = [[0.05, 0.02, 0.01]]
diameters = [3e-3]

[[grains]]
species = "small"
material = "glass"
positions = [[0.05, 0.02, 0.02]]
diameters = [2e-3]

[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
density = 931.0
viscosity = 0.651
cells = [4, 4, 4]
[effects.void_fraction]
[effects.drag]

[run]
dt = 1e-6
end_time = 100.0
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_analysis_run FOLDER [SNAPSHOTS] [GRAINS]\n";
    return 2;
  }
  const fs::path folder = argv[1];
  const int snapshots = argc > 2 ? std::stoi(argv[2]) : 200;
  render::testing::BedSpec spec;
  if (argc > 3) spec.grains = std::stoi(argv[3]);
  fs::create_directories(folder / "snapshots");
  std::ofstream(folder / "scene.toml") << kScene;

  const Snapshot bed = render::testing::synthetic_bed(spec);
  double z_top = 0;
  for (const auto& p : bed.grains.position) z_top = std::max(z_top, p.z);
  const double d = 2.4e-3, u_surf = 0.01, g = 9.81;
  for (int k = 0; k < snapshots; ++k) {
    Snapshot s = bed;
    s.time = 0.5 * k;
    auto& gr = s.grains;
    std::vector<Vec3> force(gr.id.size()), fluid(gr.id.size()), contact(gr.id.size());
    for (std::size_t i = 0; i < gr.id.size(); ++i) {
      if (gr.species[i] == 0) gr.position[i].z += 1e-3 * d * k;  // large grains drift up
      const double z = gr.position[i].z, r = gr.radius[i];
      const double vol = 4 * std::numbers::pi * r * r * r / 3;
      const double wobble = 1 + 0.1 * std::sin(0.7 * k + 0.01 * static_cast<double>(i));
      gr.velocity[i] = {u_surf * std::exp((z - z_top) / (0.8 * d)) * wobble, 0, 0};
      const double drag = 0.3 * 931 * vol * g * gr.velocity[i].x / u_surf;
      fluid[i] = {drag, 0, 931 * vol * g};
      contact[i] = {-drag, 0, (2500 - 931) * vol * g};
      force[i] = fluid[i] + contact[i] + Vec3{0, 0, -2500 * vol * g};
    }
    gr.force_fluid = fluid;
    gr.force_contact = contact;
    s.step = static_cast<long long>(500000) * k;
    h5::AtomicFile af((folder / "snapshots" / fmt::format("{:06d}.h5", k)).string());
    write_snapshot_layout(af.file(), s, true);
    af.file().write("grains/force", force, "N");
    af.commit();
  }
  std::cout << fmt::format("{}: {} snapshots of {} grains and {} contacts\n", folder.string(),
                           snapshots, bed.grains.id.size(), bed.contacts.i.size());
  return 0;
}
