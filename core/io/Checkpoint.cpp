#include "io/Checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "common/Error.hpp"
#include "io/CheckpointManifest.hpp"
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

// A run writes finite numbers only (it stops at the first non-finite grain or liquid field), so
// one that is not was damaged since.
void expect_finite_entries(const std::vector<double>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw IoError(fmt::format("dataset {} entry {} is not finite", name, i));
}

class H5StateReader final : public StateReader {
 public:
  H5StateReader(const h5::File& f, std::string prefix) : f_(f), prefix_(std::move(prefix)) {}
  std::vector<double> get_real(const std::string& name) const override {
    std::vector<double> v = f_.read_real(prefix_ + name);
    expect_finite_entries(v, prefix_ + name);
    return v;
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
std::vector<std::int64_t> widen(const std::vector<int>& v) {
  return {v.begin(), v.end()};
}
std::vector<std::int64_t> widen(const std::vector<std::uint8_t>& v) {
  return {v.begin(), v.end()};
}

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

void write_checkpoint(const std::string& path, const Simulation& sim, const SceneRecord& scene) {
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
  f.write_strings("scene", {scene.text});
  f.write_strings("scene_fingerprint", scene.fingerprint);
  write_manifest(f);  // last: it lists every dataset above
  af.commit();
}

namespace {

[[noreturn]] void damaged(const std::string& what) {
  throw IoError(what);
}

// The first line where the checkpoint's scene and this one differ, as "key: there, here".
std::string first_difference(const std::vector<std::string>& there,
                             const std::vector<std::string>& here) {
  auto key = [](const std::string& line) { return line.substr(0, line.find(" = ")); };
  for (std::size_t i = 0; i < std::max(there.size(), here.size()); ++i) {
    if (i < there.size() && i < here.size() && there[i] == here[i]) continue;
    if (i >= there.size())
      return fmt::format("the scene has '{}', the checkpoint's has not", here[i]);
    if (i >= here.size())
      return fmt::format("the checkpoint's scene has '{}', this one has not", there[i]);
    if (key(there[i]) != key(here[i]))
      return fmt::format("the checkpoint's scene has '{}' where this one has '{}'", there[i],
                         here[i]);
    return fmt::format("{}: the checkpoint's scene has {}, this one {}", key(here[i]),
                       there[i].substr(key(there[i]).size() + 3),
                       here[i].substr(key(here[i]).size() + 3));
  }
  return "";
}

template <class T>
void expect_rows(const std::vector<T>& v, std::size_t n, const std::string& name) {
  if (v.size() != n)
    damaged(fmt::format("dataset {} has {} rows for {} grains", name, v.size(), n));
}

void expect_finite(const std::vector<Vec3>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || !std::isfinite(v[i].z))
      damaged(fmt::format("dataset {} row {} is not finite", name, i));
}

void expect_positive(const std::vector<double>& v, const std::string& name, bool zero_allowed) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || v[i] < 0 || (!zero_allowed && v[i] == 0))
      damaged(fmt::format("dataset {} row {} is {:g}, not a finite value {} 0", name, i, v[i],
                          zero_allowed ? ">=" : ">"));
}

void read_grains(const h5::File& f, System& s) {
  GrainSet& g = s.grains;
  const auto id = f.read_int("grains/id");
  if (id.size() != g.size())
    damaged(fmt::format("it holds {} grains, the scene {}", id.size(), g.size()));
  const std::size_t n = id.size();
  GrainSet r;
  r.id = id;
  const std::pair<const char*, std::vector<Vec3>*> vec[] = {{"grains/position", &r.position},
                                                            {"grains/velocity", &r.velocity},
                                                            {"grains/omega", &r.omega},
                                                            {"grains/force", &r.force},
                                                            {"grains/torque", &r.torque}};
  for (const auto& [name, out] : vec) {
    *out = f.read_vec3(name);
    expect_rows(*out, n, name);
    expect_finite(*out, name);
  }
  const std::tuple<const char*, std::vector<double>*, bool> real[] = {
      {"grains/radius", &r.radius, false},
      {"grains/mass", &r.mass, false},
      {"grains/inertia", &r.inertia, false},
      {"grains/added_mass", &r.added_mass, true}};
  for (const auto& [name, out, zero] : real) {
    *out = f.read_real(name, 1);
    expect_rows(*out, n, name);
    expect_positive(*out, name, zero);
  }
  const auto sp = f.read_int("grains/species");
  const auto fx = f.read_int("grains/fixed");
  expect_rows(sp, n, "grains/species");
  expect_rows(fx, n, "grains/fixed");
  for (std::size_t i = 0; i < n; ++i) {
    if (sp[i] < 0 || sp[i] >= static_cast<std::int64_t>(s.species.size()))
      damaged(fmt::format("dataset grains/species row {} is {}, the scene has {} species", i, sp[i],
                          s.species.size()));
    if (fx[i] != GrainSet::kFree && fx[i] != GrainSet::kHeld && fx[i] != GrainSet::kPrescribed)
      damaged(
          fmt::format("dataset grains/fixed row {} is {}, not {} (free), {} (held) or {} "
                      "(prescribed)",
                      i, fx[i], GrainSet::kFree, GrainSet::kHeld, GrainSet::kPrescribed));
  }
  std::vector<std::int64_t> sorted = id;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i)
    if (sorted[i] < 0 || (i > 0 && sorted[i] == sorted[i - 1]))
      damaged(fmt::format("dataset grains/id holds {} twice or a negative id", sorted[i]));
  r.species.assign(sp.begin(), sp.end());
  r.fixed.assign(fx.begin(), fx.end());
  r.velocity_estimate = g.velocity_estimate;
  r.omega_estimate = g.omega_estimate;
  g = std::move(r);
}

void read_clock(const h5::File& f, Clock& c) {
  const auto step = f.read_int("clock/step");
  const auto time = f.read_real("clock/time", 1);
  if (step.size() != 1 || time.size() != 1)
    damaged("datasets clock/step and clock/time must hold one value each");
  // The loop keeps time = step * dt exactly; anything else was not written by this scene.
  if (step[0] < 0 || !(time[0] == static_cast<double>(step[0]) * c.dt))
    damaged(fmt::format("clock/time = {:g} s does not match clock/step = {} steps of dt = {:g} s",
                        time[0], step[0], c.dt));
  c.step = step[0];
  c.time = time[0];
}

void read_checked(const std::string& path, const SceneRecord& scene, Simulation& sim) {
  const h5::File f = h5::File::open(path);
  System& s = sim.system();

  if (!f.exists("scene_fingerprint"))
    damaged("it has no scene_fingerprint (written by an older bedshear, or not a checkpoint)");
  const std::string diff = first_difference(f.read_strings("scene_fingerprint"), scene.fingerprint);
  if (!diff.empty()) damaged("it was written by another scene: " + diff);
  std::vector<std::string> names;
  for (const auto& e : sim.effects()) names.emplace_back(e->name());
  if (f.read_strings("effects_list") != names)
    damaged("it was written by a scene with other effects");
  read_clock(f, s.clock);
  read_grains(f, s);

  if (s.fluid) {
    if (!f.exists("fluid/alpha"))
      damaged("it has no fluid (no dataset fluid/alpha), the scene has one");
    const std::size_t cells = s.fluid->grid.cells();
    auto check = [&](const std::string& name, const std::vector<double>& v, std::size_t per_cell) {
      if (v.size() != per_cell * cells)
        damaged(fmt::format("dataset {} holds {} numbers, the scene's grid {} x {} cells", name,
                            v.size(), cells, per_cell));
      expect_finite_entries(v, name);
    };
    fluid_arrays(
        *s.fluid,
        [&](const char* n, std::vector<double>& v) {
          v = f.read_real(std::string("fluid/") + n);
          check(std::string("fluid/") + n, v, 1);
        },
        [&](const char* n, std::vector<Vec3>& v) {
          const auto flat = f.read_real(std::string("fluid/") + n);
          check(std::string("fluid/") + n, flat, 3);
          v = flat_to_vec3(flat);
        });
  }
  for (auto& e : sim.effects()) {
    H5StateReader r(f, "effects/" + std::string(e->name()) + "/");
    e->load(r);
  }
  sim.grain_forces().clear();
  if (f.exists("recorded_forces_list"))
    for (const auto& name : f.read_strings("recorded_forces_list"))
      for (const auto& e : sim.effects())
        if (e->grain_force().name == name) {
          std::vector<Vec3> force = f.read_vec3("recorded_forces/" + name);
          if (force.size() != sim.system().grains.size())
            throw IoError("dataset 'recorded_forces/" + name + "' has " +
                          std::to_string(force.size()) + " rows for " +
                          std::to_string(sim.system().grains.size()) + " grains");
          expect_finite(force, "recorded_forces/" + name);
          sim.grain_forces().push_back({e->grain_force(), std::move(force)});
        }
  // After the checks of each part, whose messages say more about what is wrong.
  check_manifest(f);
}

}  // namespace

void read_checkpoint(const std::string& path, const SceneRecord& scene, Simulation& sim) {
  const std::string at = "checkpoint '" + path + "'";
  const std::string remedy =
      "restart from the checkpoint.h5 of a run of this same scene (only [run] end_time, "
      "max_steps and [output] may change on restart)";
  try {
    read_checked(path, scene, sim);
  } catch (const InputError& e) {  // an effect's own check of its state
    throw InputError(at, e.where() + ": " + e.problem(), remedy);
  } catch (const std::exception& e) {  // IoError from the reader, or a short effect array
    throw InputError(at, e.what(), remedy);
  }
}

}  // namespace bedshear
