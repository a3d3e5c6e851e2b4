#include "interop/LiggghtsDeck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/Error.hpp"
#include "scene/Build.hpp"

namespace bedshear {

namespace fs = std::filesystem;

namespace {

const EffectConfig* find(const Scene& s, const std::string& name) {
  for (const auto& e : s.effects)
    if (e.name == name) return &e;
  return nullptr;
}

// DEM steps in `seconds` (a whole number of steps: LIGGGHTS counts steps, not seconds).
long long steps_in(double seconds, double dt) {
  return std::max(1LL, std::llround(seconds / dt));
}

struct Types {
  std::vector<const Material*> material;  // of atom type k + 1
  int wall = 0;                           // the walls' atom type, 0: no walls
};

Types atom_types(const Scene& s) {
  Types t;
  for (const Species& sp : s.species)
    t.material.push_back(&s.materials[static_cast<std::size_t>(sp.material)]);
  if (const EffectConfig* w = find(s, "walls")) {
    // The walls get an atom type of their own: their pair entries with each species are that
    // species' restitution and friction (bedshear's wall law), their stiffness the wall's.
    const std::string& name = w->params.text("material");
    const int m = name.empty() ? s.species.front().material : index_of(s.materials, name);
    t.material.push_back(&s.materials[static_cast<std::size_t>(m)]);
    t.wall = static_cast<int>(t.material.size());
  }
  return t;
}

// A per-type-pair property: the species' mean between grains (ContactLawTable), the grain's own
// against the walls.
std::string pair_matrix(const Types& t, double Material::*p) {
  const std::size_t n = t.material.size();
  std::string out = fmt::format("{}", n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const bool wa = static_cast<int>(a) + 1 == t.wall, wb = static_cast<int>(b) + 1 == t.wall;
      const double va = t.material[a]->*p, vb = t.material[b]->*p;
      const double v = wa && !wb ? vb : wb && !wa ? va : 0.5 * (va + vb);
      out += fmt::format(" {}", v);
    }
  return out;
}

std::string per_type(const Types& t, double Material::*p) {
  std::string out;
  for (const Material* m : t.material) out += fmt::format(" {}", m->*p);
  return out;
}

void write_data(const System& sys, const Types& t, const std::string& path) {
  std::ofstream out(path);
  const GrainSet& g = sys.grains;
  out << "LIGGGHTS data file: the grains of a bedshear scene at t = 0 (bedshear "
         "export-liggghts)\n\n"
      << fmt::format("{} atoms\n{} atom types\n\n", g.size(), t.material.size());
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    out << fmt::format("{} {} {}lo {}hi\n", sys.domain.lo[a], sys.domain.hi[a], axes[a], axes[a]);
  // By id, LIGGGHTS id = bedshear id + 1 (LIGGGHTS counts from 1; `import` takes 1 off).
  std::vector<std::size_t> rows(g.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  std::sort(rows.begin(), rows.end(),
            [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
  out << "\nAtoms\n\n";
  for (std::size_t i : rows)
    out << fmt::format(
        "{} {} {} {} {} {} {}\n", g.id[i] + 1, g.species[i] + 1, 2 * g.radius[i],
        sys.materials[static_cast<std::size_t>(sys.species[g.species[i]].material)].density,
        g.position[i].x, g.position[i].y, g.position[i].z);
  out << "\nVelocities\n\n";
  for (std::size_t i : rows)
    out << fmt::format("{} {} {} {} {} {} {}\n", g.id[i] + 1, g.velocity[i].x, g.velocity[i].y,
                       g.velocity[i].z, g.omega[i].x, g.omega[i].y, g.omega[i].z);
  if (!out.flush()) throw IoError("cannot write '" + path + "'");
}

std::string walls(const Scene& s, const Types& t, const std::string& model) {
  if (!t.wall) return "";
  std::string out = "# walls: primitive planes of the walls' material (half-space convention)\n";
  const char* planes[3] = {"xplane", "yplane", "zplane"};
  const char* names[3][2] = {{"x_low", "x_high"}, {"y_low", "y_high"}, {"floor", "lid"}};
  for (int a = 0; a < 3; ++a) {
    if (s.domain.periodic[a]) continue;
    for (int side = 0; side < 2; ++side) {
      const double at = side == 0 ? s.domain.lo[a] : s.domain.hi[a];
      std::string shear;
      const double u = s.domain.lid_schedule.velocity(0);
      if (a == 2 && side == 1 && s.domain.lid && u != 0) shear = fmt::format(" shear x {}", u);
      out += fmt::format("fix {} all wall/gran {} primitive type {} {} {}{}\n", names[a][side],
                         model, t.wall, planes[a], at, shear);
    }
  }
  return out;
}

std::string deck_text(const Scene& s, const Types& t, const LiggghtsDeck& d, long long thermo,
                      long long restart) {
  const EffectConfig* contacts = find(s, "contacts");
  bool rolling = false;
  for (const Material* m : t.material) rolling = rolling || m->rolling_friction > 0;
  const std::string model =
      std::string("model hertz tangential history") + (rolling ? " rolling_friction cdt" : "");
  std::string o;
  o += fmt::format("# LIGGGHTS 3.8 deck of the bedshear scene {} (bedshear export-liggghts)\n",
                   fs::path(s.file).filename().string());
  o += "# atom types:";
  for (std::size_t k = 0; k < d.species.size(); ++k)
    o += fmt::format("{} {} = {}", k ? "," : "", k + 1, d.species[k]);
  if (t.wall) o += fmt::format(", {} = the walls' material", t.wall);
  o += "\n# run: liggghts -in " + d.deck + "\n";
  o += "atom_style granular\natom_modify map array\n";
  o += fmt::format("boundary {} {} {}\n", s.domain.periodic[0] ? "p" : "f",
                   s.domain.periodic[1] ? "p" : "f", s.domain.periodic[2] ? "p" : "f");
  o += "newton off\ncommunicate single vel yes\nunits si\n";
  o += "read_data " + d.data + "\n";
  o += fmt::format("neighbor {} bin\nneigh_modify delay 0\n", contacts->params.real("skin"));
  o += "fix m1 all property/global youngsModulus peratomtype" +
       per_type(t, &Material::youngs_modulus) + "\n";
  o += "fix m2 all property/global poissonsRatio peratomtype" +
       per_type(t, &Material::poisson_ratio) + "\n";
  o += "fix m3 all property/global coefficientRestitution peratomtypepair " +
       pair_matrix(t, &Material::restitution) + "\n";
  o += "fix m4 all property/global coefficientFriction peratomtypepair " +
       pair_matrix(t, &Material::friction) + "\n";
  if (rolling)
    o += "fix m5 all property/global coefficientRollingFriction peratomtypepair " +
         pair_matrix(t, &Material::rolling_friction) + "\n";
  o += "pair_style gran " + model + "\npair_coeff * *\n";
  o += fmt::format("timestep {}\n", s.run.dt);
  if (const EffectConfig* g = find(s, "gravity")) {
    const Vec3 acc = g->params.vector3("g");
    if (norm(acc) > 0) {
      const Vec3 dir = acc / norm(acc);
      o += fmt::format("fix gravity all gravity {} vector {} {} {}\n", norm(acc), dir.x, dir.y,
                       dir.z);
    }
  }
  o += walls(s, t, model);
  o += "fix integrate all nve/sphere\n";
  // The dumps `bedshear import` reads (docs/liggghts.md); one file per dump, * the timestep.
  o += "compute pairs all pair/gran/local pos id force_normal force_tangential contactPoint\n";
  o += fmt::format(
      "dump atoms all custom {} atoms_*.dump id type x y z vx vy vz omegax omegay "
      "omegaz radius fx fy fz\n",
      d.dump_every);
  std::string atom_format = "%d %d";
  for (int k = 0; k < 13; ++k) atom_format += " %.12g";
  o += "dump_modify atoms format \"" + atom_format + "\"\n";
  std::string cols, fmts;
  for (int k = 1; k <= 18; ++k) {
    cols += fmt::format(" c_pairs[{}]", k);
    fmts += " %.12g";
  }
  o += fmt::format("dump contacts all local {} contacts_*.dump{}\n", d.dump_every, cols);
  o += "dump_modify contacts format \"" + fmts.substr(1) + "\"\n";
  o += "compute ke all ke\ncompute contacts_per_atom all contact/atom\n"
       "compute coordination all reduce ave c_contacts_per_atom\n";
  o += fmt::format("thermo_style custom step time atoms c_ke c_coordination\nthermo {}\n", thermo);
  if (restart > 0) o += fmt::format("restart {} restart_*.liggghts\n", restart);
  o += fmt::format("run {}\nwrite_restart final.restart\n", d.steps);
  return o;
}

}  // namespace

LiggghtsDeck export_liggghts(const Scene& s, const EffectRegistry& registry,
                             const std::string& folder) {
  check_liggghts_mappable(s, registry);
  std::vector<std::string> warnings;
  const auto sim = build_simulation(s, registry, warnings);
  const System& sys = sim->system();
  for (std::size_t i = 0; i < sys.grains.size(); ++i)
    if (sys.grains.fixed[i] != GrainSet::kFree)
      throw InputError(s.file + ": [[grains]] key 'fixed'",
                       "held or prescribed grains (a LIGGGHTS deck of them needs groups and "
                       "`fix freeze` or `fix move`, which are not written)",
                       "export a scene of free grains, or run this one with `bedshear run`");
  // LIGGGHTS keeps a contact's history by the partner's atom id: a grain touching two periodic
  // images of one neighbour would mix their springs, which needs a side twice the contact range.
  double d_max = 0;
  for (double r : sys.grains.radius) d_max = std::max(d_max, 2 * r);
  const double range = d_max + find(s, "contacts")->params.real("skin");
  for (int a = 0; a < 3; ++a)
    if (s.domain.periodic[a] && s.domain.hi[a] - s.domain.lo[a] < 2 * range)
      throw InputError(s.file + ": [domain] key 'size'",
                       fmt::format("the periodic side {} of {} m is shorter than twice the contact "
                                   "range (largest diameter {} m + skin): a grain could touch two "
                                   "images of one neighbour, whose histories LIGGGHTS mixes",
                                   "xyz"[a], s.domain.hi[a] - s.domain.lo[a], d_max),
                       fmt::format("make the periodic sides at least {:.4g} m", 2 * range));
  LiggghtsDeck d;
  d.deck = "in.bedshear";
  d.data = "grains.data";
  d.grains = sys.grains.size();
  for (const Species& sp : s.species) d.species.push_back(sp.name);
  d.steps = steps_in(s.run.end_time, s.run.dt);
  if (s.run.max_steps > 0) d.steps = std::min(d.steps, s.run.max_steps * s.run.coupling_interval);
  d.dump_every =
      s.output.snapshot_interval > 0 ? steps_in(s.output.snapshot_interval, s.run.dt) : d.steps;
  const long long thermo = s.output.timeseries_interval > 0
                               ? steps_in(s.output.timeseries_interval, s.run.dt)
                               : std::max(1000LL, static_cast<long long>(s.run.coupling_interval));
  const long long restart =
      s.output.checkpoint_interval > 0 ? steps_in(s.output.checkpoint_interval, s.run.dt) : 0;
  const Types types = atom_types(s);

  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw InputError("--out", "cannot create the folder '" + folder + "'",
                     "choose a writable folder");
  write_data(sys, types, (fs::path(folder) / d.data).string());
  const std::string deck = (fs::path(folder) / d.deck).string();
  std::ofstream out(deck);
  out << deck_text(s, types, d, thermo, restart);
  if (!out.flush()) throw IoError("cannot write '" + deck + "'");
  return d;
}

}  // namespace bedshear
