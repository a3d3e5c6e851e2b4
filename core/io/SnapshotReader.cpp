#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/Error.hpp"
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

namespace {

[[noreturn]] void damaged(const std::string& file, const std::string& what) {
  throw IoError("HDF5 file '" + file + "': " + what);
}

Vec3 corner(const h5::File& f, const std::string& name) {
  const auto v = f.read_real(name, 1);
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    damaged(f.path(), "dataset " + name + " must hold three finite numbers");
  return {v[0], v[1], v[2]};
}

template <class T>
void expect_rows(const std::string& file, const std::vector<T>& v, std::size_t n,
                 const std::string& name, const std::string& of) {
  if (v.size() != n)
    damaged(file, fmt::format("dataset {} has {} rows, {} has {}", name, v.size(), of, n));
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Every array of the grains and contacts must match the ids (a crafted or damaged file may
// hold anything): rows, finite values, species and contact ends that exist.
void check(const Snapshot& s, const std::string& file) {
  const GrainsSnapshot& g = s.grains;
  const std::size_t n = g.id.size();
  for (const auto& [name, v] :
       {std::pair{"grains/position", &g.position}, std::pair{"grains/velocity", &g.velocity},
        std::pair{"grains/omega", &g.omega}}) {
    expect_rows(file, *v, n, name, "grains/id");
    for (std::size_t i = 0; i < n; ++i)
      if (!finite((*v)[i])) damaged(file, fmt::format("dataset {} row {} is not finite", name, i));
  }
  if (!g.force_fluid.empty())
    expect_rows(file, g.force_fluid, n, "grains/force_fluid", "grains/id");
  if (!g.force_contact.empty())
    expect_rows(file, g.force_contact, n, "grains/force_contact", "grains/id");
  expect_rows(file, g.radius, n, "grains/radius", "grains/id");
  expect_rows(file, g.species, n, "grains/species", "grains/id");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(g.radius[i] > 0) || !std::isfinite(g.radius[i]))
      damaged(file, fmt::format("dataset grains/radius row {} is {:g}, not a finite radius > 0", i,
                                g.radius[i]));
    if (g.species[i] < 0 || g.species[i] >= static_cast<int>(s.species_names.size()))
      damaged(file, fmt::format("dataset grains/species row {} is {}, the file names {} species", i,
                                g.species[i], s.species_names.size()));
  }
  const ContactsSnapshot& c = s.contacts;
  const std::size_t m = c.i.size();
  expect_rows(file, c.j, m, "contacts/j", "contacts/i");
  expect_rows(file, c.point, m, "contacts/point", "contacts/i");
  expect_rows(file, c.force_normal, m, "contacts/force_normal", "contacts/i");
  expect_rows(file, c.force_tangential, m, "contacts/force_tangential", "contacts/i");
  std::vector<std::int64_t> ids = g.id;
  std::sort(ids.begin(), ids.end());
  auto known = [&](std::int64_t id) { return std::binary_search(ids.begin(), ids.end(), id); };
  for (std::size_t k = 0; k < m; ++k)
    if (!known(c.i[k]) || (c.j[k] >= 0 && !known(c.j[k])))
      damaged(file, fmt::format("contact {} joins grains {} and {}, not both in grains/id", k,
                                c.i[k], c.j[k]));
}

}  // namespace

Snapshot read_snapshot(const std::string& file) {
  const h5::File f = h5::File::open(file);
  Snapshot s;
  s.time = f.attribute_real("/", "time");
  s.step = f.attribute_int("/", "step");
  s.species_names = f.read_strings("species");
  s.box_lo = corner(f, "box/lo");
  s.box_hi = corner(f, "box/hi");
  if (!(s.box_lo.x < s.box_hi.x && s.box_lo.y < s.box_hi.y && s.box_lo.z < s.box_hi.z))
    damaged(file, "box/hi is not above box/lo in every direction");
  GrainsSnapshot& g = s.grains;
  g.id = f.read_int("grains/id");
  g.position = f.read_vec3("grains/position");
  g.velocity = f.read_vec3("grains/velocity");
  g.omega = f.read_vec3("grains/omega");
  g.radius = f.read_real("grains/radius", 1);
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
  check(s, file);
  return s;
}

double read_snapshot_time(const std::string& file) {
  const double t = h5::File::open(file).attribute_real("/", "time");
  if (!std::isfinite(t)) damaged(file, "attribute time is not finite");
  return t;
}

}  // namespace bedshear
