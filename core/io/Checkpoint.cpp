#include "io/Checkpoint.hpp"

#include <fmt/format.h>


#include "common/Error.hpp"
#include "io/Hdf5.hpp"

namespace bedshear {

namespace {

class H5StateWriter final : public StateWriter {
 public:
  H5StateWriter(h5::File& f, std::string prefix) : f_(f), prefix_(std::move(prefix)) {}
  void put(const std::string& name, const std::vector<double>& data) override {
    f_.write(prefix_ + name, data);
  }
  void put(const std::string& name, const std::vector<std::int64_t>& data) override {
    f_.write(prefix_ + name, data);
  }

 private:
  h5::File& f_;
  std::string prefix_;
};

class H5StateReader final : public StateReader {
 public:
  H5StateReader(const h5::File& f, std::string prefix) : f_(f), prefix_(std::move(prefix)) {}
  std::vector<double> get_real(const std::string& name) const override {
    return f_.read_real(prefix_ + name);
  }
  std::vector<std::int64_t> get_int(const std::string& name) const override {
    return f_.read_int(prefix_ + name);
  }
  bool has(const std::string& name) const override { return f_.exists(prefix_ + name); }

 private:
  const h5::File& f_;
  std::string prefix_;
};

// Doubles round-trip exactly through HDF5's native double; bools and small ints go as int64.
std::vector<std::int64_t> widen(const std::vector<int>& v) { return {v.begin(), v.end()}; }
std::vector<std::int64_t> widen(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

std::vector<Vec3> flat_to_vec3(const std::vector<double>& d) {
  std::vector<Vec3> v(d.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return v;
}

void fluid_arrays(FluidField& f, auto&& real, auto&& vec) {
  real("alpha", f.alpha);
  real("alpha_prev", f.alpha_prev);
  real("beta", f.beta);
  vec("beta_up", f.beta_up);
  vec("explicit_force", f.explicit_force);
  vec("u", f.u);
  vec("grad_p", f.grad_p);
  vec("div_tau", f.div_tau);
  vec("dudt", f.dudt);
}

}  // namespace

void write_checkpoint(const std::string& path, const Simulation& sim, const std::string& scene_text) {
  const System& s = sim.system();
  const GrainSet& g = s.grains;
  h5::AtomicFile af(path);
  h5::File& f = af.file();
  f.write("clock/step", std::vector<std::int64_t>{s.clock.step});
  f.write("clock/time", std::vector<double>{s.clock.time});
  f.write("grains/id", g.id);
  f.write("grains/position", g.position);
  f.write("grains/velocity", g.velocity);
  f.write("grains/omega", g.omega);
  f.write("grains/force", g.force);
  f.write("grains/torque", g.torque);
  f.write("grains/radius", g.radius);
  f.write("grains/mass", g.mass);
  f.write("grains/inertia", g.inertia);
  f.write("grains/added_mass", g.added_mass);
  f.write("grains/species", widen(g.species));
  f.write("grains/fixed", widen(g.fixed));
  if (s.fluid) {
    FluidField& fl = *s.fluid;  // read-only use: the lambdas below only write to the file
    fluid_arrays(
        fl, [&](const char* n, std::vector<double>& v) { f.write(std::string("fluid/") + n, v); },
        [&](const char* n, std::vector<Vec3>& v) { f.write(std::string("fluid/") + n, v); });
  }
  std::vector<std::string> names;
  for (const auto& e : sim.effects()) {
    names.emplace_back(e->name());
    H5StateWriter w(f, "effects/" + names.back() + "/");
    e->save(w);
  }
  f.write_strings("effects_list", names);
  // The per-grain force record, so that a snapshot at the restart time has it too.
  std::vector<std::string> recorded;
  for (const auto& r : sim.grain_forces()) {
    recorded.push_back(r.what.name);
    f.write("recorded_forces/" + r.what.name, r.force);
  }
  f.write_strings("recorded_forces_list", recorded);
  f.write_strings("scene", {scene_text});
  af.commit();
}

void read_checkpoint(const std::string& path, Simulation& sim) {
  const h5::File f = h5::File::open(path);
  System& s = sim.system();
  GrainSet& g = s.grains;

  std::vector<std::string> names;
  for (const auto& e : sim.effects()) names.emplace_back(e->name());
  if (f.read_strings("effects_list") != names)
    throw IoError("checkpoint '" + path + "' was written by a scene with other effects");
  const auto id = f.read_int("grains/id");
  if (id.size() != g.size())
    throw IoError(fmt::format("checkpoint '{}' holds {} grains, the scene {}", path, id.size(),
                              g.size()));
  s.clock.step = f.read_int("clock/step").at(0);
  s.clock.time = f.read_real("clock/time").at(0);
  g.id = id;
  g.position = f.read_vec3("grains/position");
  g.velocity = f.read_vec3("grains/velocity");
  g.omega = f.read_vec3("grains/omega");
  g.force = f.read_vec3("grains/force");
  g.torque = f.read_vec3("grains/torque");
  g.radius = f.read_real("grains/radius");
  g.mass = f.read_real("grains/mass");
  g.inertia = f.read_real("grains/inertia");
  g.added_mass = f.read_real("grains/added_mass");
  const auto sp = f.read_int("grains/species");
  const auto fx = f.read_int("grains/fixed");
  g.species.assign(sp.begin(), sp.end());
  g.fixed.assign(fx.begin(), fx.end());

  if (s.fluid) {
    if (!f.exists("fluid/alpha"))
      throw IoError("checkpoint '" + path + "' has no fluid, the scene has one");
    const std::size_t cells = s.fluid->grid.cells();
    fluid_arrays(
        *s.fluid,
        [&](const char* n, std::vector<double>& v) { v = f.read_real(std::string("fluid/") + n); },
        [&](const char* n, std::vector<Vec3>& v) {
          v = flat_to_vec3(f.read_real(std::string("fluid/") + n));
        });
    if (s.fluid->alpha.size() != cells)
      throw IoError("checkpoint '" + path + "' was written on another grid");
  }
  for (auto& e : sim.effects()) {
    H5StateReader r(f, "effects/" + std::string(e->name()) + "/");
    e->load(r);
  }
  sim.grain_forces().clear();
  if (f.exists("recorded_forces_list"))
    for (const auto& name : f.read_strings("recorded_forces_list"))
      for (const auto& e : sim.effects())
        if (e->grain_force().name == name)
          sim.grain_forces().push_back({e->grain_force(), f.read_vec3("recorded_forces/" + name)});
}

}  // namespace bedshear
