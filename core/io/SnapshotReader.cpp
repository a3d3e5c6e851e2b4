#include <algorithm>
#include <filesystem>

#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"

namespace bedshear {

namespace fs = std::filesystem;

std::vector<std::string> list_snapshots(const std::string& folder) {
  std::vector<std::string> files;
  const fs::path dir = fs::path(folder) / "snapshots";
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".h5" && stem.size() == 6 &&
        std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Snapshot read_snapshot(const std::string& file) {
  const h5::File f = h5::File::open(file);
  Snapshot s;
  s.time = f.attribute_real("/", "time");
  s.step = f.attribute_int("/", "step");
  s.species_names = f.read_strings("species");
  const auto lo = f.read_real("box/lo"), hi = f.read_real("box/hi");
  s.box_lo = {lo.at(0), lo.at(1), lo.at(2)};
  s.box_hi = {hi.at(0), hi.at(1), hi.at(2)};
  GrainsSnapshot& g = s.grains;
  g.id = f.read_int("grains/id");
  g.position = f.read_vec3("grains/position");
  g.velocity = f.read_vec3("grains/velocity");
  g.omega = f.read_vec3("grains/omega");
  g.radius = f.read_real("grains/radius");
  const auto sp = f.read_int("grains/species");
  g.species.assign(sp.begin(), sp.end());
  if (f.exists("grains/force_fluid")) g.force_fluid = f.read_vec3("grains/force_fluid");
  if (f.exists("grains/force_contact")) g.force_contact = f.read_vec3("grains/force_contact");
  if (f.exists("contacts/i")) {
    ContactsSnapshot& c = s.contacts;
    c.i = f.read_int("contacts/i");
    c.j = f.read_int("contacts/j");
    c.point = f.read_vec3("contacts/point");
    c.force_normal = f.read_vec3("contacts/force_normal");
    c.force_tangential = f.read_vec3("contacts/force_tangential");
  }
  return s;
}

}  // namespace bedshear
