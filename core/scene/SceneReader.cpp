#include "scene/SceneReader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/Error.hpp"
#include "common/ExactInteger.hpp"
#include "common/Suggest.hpp"
#include "scene/SceneSchema.hpp"
#include "scene/TomlValidate.hpp"

namespace bedshear {

namespace {

const std::vector<std::string> kTopLevel = {"domain", "materials",    "grains",  "run",
                                            "output", "trajectories", "effects", "probes"};

Domain make_domain(const Params& p, const std::string& at) {
  Domain d;
  d.lo = p.vector3("origin");
  d.hi = d.lo + p.vector3("size");
  d.periodic[0] = p.boolean("periodic_x");
  d.periodic[1] = p.boolean("periodic_y");
  d.periodic[2] = false;
  d.lid = p.boolean("lid");
  d.lid_schedule.linear = p.text("lid_interpolation") == "linear";
  for (const auto& row : p.table("lid_velocity")) {
    if (row.size() != 2)
      throw InputError(at + " key 'lid_velocity'",
                       fmt::format("each row must be [time, U], got {} numbers", row.size()),
                       "write lid_velocity = [[0.0, 0.106]] or several rows in time order");
    if (!d.lid_schedule.t.empty() && row[0] <= d.lid_schedule.t.back())
      throw InputError(at + " key 'lid_velocity'", "row times must increase",
                       "sort the rows by time");
    d.lid_schedule.t.push_back(row[0]);
    d.lid_schedule.u.push_back(row[1]);
  }
  if (d.lid_schedule.t.empty())
    throw InputError(at + " key 'lid_velocity'", "the schedule is empty",
                     "give at least one row [time, U]");
  return d;
}

Material make_material(const Params& p) {
  Material m;
  m.name = p.text("name");
  m.density = p.real("density");
  m.youngs_modulus = p.real("youngs_modulus");
  m.poisson_ratio = p.real("poisson_ratio");
  m.restitution = p.real("restitution");
  m.friction = p.real("friction");
  m.rolling_friction = p.real("rolling_friction");
  return m;
}

Vec3 row3(const std::vector<double>& r, const std::string& at, const std::string& key) {
  if (r.size() != 3)
    throw InputError(at + " key '" + key + "'",
                     fmt::format("each row must be [x, y, z], got {} numbers", r.size()),
                     "write rows of three numbers");
  return {r[0], r[1], r[2]};
}

// A list given per explicit grain: none, or one per position.
void per_position(std::size_t given, std::size_t n, const std::string& at, const std::string& key) {
  if (given != 0 && given != n)
    throw InputError(at + " key '" + key + "'", fmt::format("{} rows for {} positions", given, n),
                     "give one per position, or none");
}

// fixed, fixed_each and prescribed: how the batch's grains move (GrainSet::fixed).
void read_motion(const Params& p, GrainBatch& b, const std::string& at) {
  for (double f : p.real_list("fixed_each")) {
    if (f != 0 && f != 1)
      throw InputError(at + " key 'fixed_each'", fmt::format("value {:g} is neither 0 nor 1", f),
                       "write 1 for a held grain and 0 for a free one");
    b.fixed_each.push_back(static_cast<int>(f));
  }
  const bool fixed = p.boolean("fixed"), prescribed = p.boolean("prescribed");
  if (fixed + prescribed + !b.fixed_each.empty() > 1)
    throw InputError(at + " key 'fixed'",
                     "more than one of fixed, fixed_each and prescribed is set",
                     "hold grains with fixed (or fixed_each), or move them with prescribed");
  if ((!b.omegas.empty() || !b.fixed_each.empty()) && p.table("positions").empty())
    throw InputError(at + " key '" + (b.omegas.empty() ? "fixed_each" : "omegas") + "'",
                     "given for grains without explicit positions",
                     "list the grains with positions, or use fixed = true for the whole batch");
  auto held = [&](std::size_t i) {
    return fixed || (i < b.fixed_each.size() && b.fixed_each[i] == 1);
  };
  for (const auto* rows : {&b.velocities, &b.omegas})
    for (std::size_t i = 0; i < rows->size(); ++i)
      if (held(i) && norm2((*rows)[i]) > 0)
        throw InputError(at + " key 'fixed'",
                         fmt::format("held grain {} is given a velocity or angular velocity", i),
                         "remove it from velocities/omegas, or use prescribed = true to move "
                         "grains at them");
  if (fixed) b.motion = GrainSet::kHeld;
  if (prescribed) b.motion = GrainSet::kPrescribed;
}

GrainBatch make_batch(const Params& p, const Domain& d, const std::string& at) {
  GrainBatch b;
  b.species = p.text("species");
  for (const auto& r : p.table("positions")) b.positions.push_back(row3(r, at, "positions"));
  for (const auto& r : p.table("velocities")) b.velocities.push_back(row3(r, at, "velocities"));
  for (const auto& r : p.table("omegas")) b.omegas.push_back(row3(r, at, "omegas"));
  read_motion(p, b, at);
  b.diameters = p.real_list("diameters");
  b.count = p.integer("count");
  b.solid_volume = p.real("solid_volume");
  b.diameter_mean = p.real("diameter");
  b.diameter_std = p.real("diameter_std");
  b.diameter_cut = p.real("diameter_cut");
  b.region_lo = p.vector3("region_lo");
  b.region_hi = p.vector3("region_hi");
  b.seed = static_cast<std::uint64_t>(p.integer("seed"));
  b.from_snapshot = p.text("from_snapshot");

  if (!b.from_snapshot.empty()) {
    if (!b.positions.empty() || b.count > 0 || b.solid_volume > 0)
      throw InputError(at + " key 'from_snapshot'",
                       "from_snapshot is set together with positions, count or solid_volume",
                       "take the grains from the snapshot, or give them here, not both");
    return b;
  }

  if (!b.positions.empty()) {
    const std::size_t n = b.positions.size();
    if (b.diameters.size() == 1) b.diameters.assign(n, b.diameters[0]);
    if (b.diameters.size() != n)
      throw InputError(at + " key 'diameters'",
                       fmt::format("{} diameters for {} positions", b.diameters.size(), n),
                       "give one diameter for all, or one per position");
    per_position(b.velocities.size(), n, at, "velocities");
    per_position(b.omegas.size(), n, at, "omegas");
    per_position(b.fixed_each.size(), n, at, "fixed_each");
    if (b.count > 0 || b.solid_volume > 0)
      throw InputError(at, "both explicit positions and count/solid_volume are set",
                       "use positions for explicit grains, or count/solid_volume to generate");
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        if (b.positions[i][a] < d.lo[a] || b.positions[i][a] > d.hi[a])
          throw InputError(at + " key 'positions'",
                           fmt::format("grain {} at [{:g}, {:g}, {:g}] lies outside the box", i,
                                       b.positions[i].x, b.positions[i].y, b.positions[i].z),
                           "move it inside [domain] origin .. origin + size");
    return b;
  }
  if (b.count == 0 && b.solid_volume == 0)
    throw InputError(at, "no grains: neither positions nor count nor solid_volume is set",
                     "set positions = [[x, y, z], ...], or count (or solid_volume) with diameter "
                     "and region_lo/region_hi");
  if (b.count > 0 && b.solid_volume > 0)
    throw InputError(at, "both count and solid_volume are set", "set one of them");
  if (b.diameter_mean <= 0)
    throw InputError(at + " key 'diameter'", "generated grains need a mean diameter > 0",
                     "set diameter = <m>, e.g. 3e-3");
  if (b.diameter_cut >= b.diameter_mean)
    throw InputError(at + " key 'diameter_cut'", "the truncation reaches zero diameter",
                     "choose diameter_cut < diameter");
  for (int a = 0; a < 3; ++a) {
    if (!(b.region_hi[a] > b.region_lo[a]))
      throw InputError(at + " key 'region_hi'",
                       "the region is empty along " + std::string(1, "xyz"[a]),
                       "set region_hi > region_lo in every component");
    if (b.region_lo[a] < d.lo[a] || b.region_hi[a] > d.hi[a])
      throw InputError(at + " key 'region_lo'", "the region reaches outside the box",
                       "keep region_lo/region_hi inside [domain] origin .. origin + size");
  }
  return b;
}

TrajectorySettings make_trajectories(const Params& p, const std::string& at) {
  TrajectorySettings t;
  t.on = true;
  for (double id : p.real_list("ids")) {
    if (!is_grain_id(id))
      throw InputError(at + " key 'ids'", fmt::format("{:g} is not a grain id", id),
                       "give whole numbers below 2^53, the grains/id of a snapshot");
    t.ids.push_back(static_cast<std::int64_t>(id));
  }
  t.lo = p.vector3("region_lo");
  t.hi = p.vector3("region_hi");
  t.region = t.hi.x > t.lo.x && t.hi.y > t.lo.y && t.hi.z > t.lo.z;
  if (!t.region && !(t.hi == t.lo))
    throw InputError(at + " key 'region_hi'", "the region is empty along some axis",
                     "set region_hi > region_lo in every component");
  if (t.ids.empty() && !t.region)
    throw InputError(at, "no grains chosen: neither ids nor a region is set",
                     "set ids = [0, 3] or region_lo and region_hi");
  t.every = p.integer("every");
  return t;
}

// The [effects.NAME] tables (or, with `probes`, the [probes.NAME] tables) in registry order (the
// simulation runs them in its own, declared order); what each needs must be among `eff`.
void read_effects(const toml::value& tables, const toml::value& eff, bool probes,
                  const EffectRegistry& registry, const std::string& name, Scene& s) {
  const std::string kind = probes ? "probes" : "effects";
  if (!tables.is_table())
    throw InputError(where(tables, name) + ": " + kind, kind + " must be tables",
                     "write each as [" + kind + ".NAME]");
  std::vector<std::string> known;
  for (const auto& e : registry.entries())
    if (e.probe == probes) known.push_back(e.schema.name);
  for (const auto& kv : tables.as_table())
    if (std::find(known.begin(), known.end(), kv.first) == known.end())
      throw InputError(
          where(kv.second, name) + ": [" + kind + "." + kv.first + "]",
          std::string(probes ? "unknown probe" : "unknown effect") + did_you_mean(kv.first, known),
          "run 'bedshear info' for the list of " + kind);
  for (const auto& entry : registry.entries()) {
    if (entry.probe != probes || !tables.contains(entry.schema.name)) continue;
    const toml::value& t = tables.at(entry.schema.name);
    const std::string label = "[" + kind + "." + entry.schema.name + "]";
    s.effects.push_back({entry.schema.name, validate_table(t, entry.schema, label, name)});
    for (const auto& req : entry.schema.requires_effects)
      if (!eff.contains(req))
        throw InputError(where(t, name) + ": " + label, "needs effect '" + req + "'",
                         "add [effects." + req + "] to the scene");
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name,
                  const EffectRegistry& registry) {
  toml::value root;
  try {
    root = parse_toml(text, name);
  } catch (const toml::exception& e) {
    std::string at = name;
    if (e.location().line() > 0) at += fmt::format(":{}", e.location().line());
    throw InputError(at, std::string("malformed TOML:\n") + e.what(),
                     "fix the syntax at the line shown");
  }
  Scene s;
  s.file = name;
  s.text = text;

  std::vector<std::string> keys;
  for (const auto& kv : root.as_table()) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  for (const auto& k : keys)
    if (std::find(kTopLevel.begin(), kTopLevel.end(), k) == kTopLevel.end())
      throw InputError(where(root.as_table().at(k), name) + ": top-level key '" + k + "'",
                       "unknown section" + did_you_mean(k, kTopLevel),
                       "use [domain], [[materials]], [[grains]], [effects.NAME], [run], [output], "
                       "[trajectories], [probes.NAME]");
  auto section = [&](const std::string& key) -> toml::value {
    return root.contains(key) ? root.at(key) : toml::value(toml::table{});
  };

  const Params domain = validate_table(section("domain"), domain_schema(), "[domain]", name);
  s.domain = make_domain(domain, name + ": [domain]");

  // A liquid-only scene (no grains) needs no material.
  if (root.contains("materials") && !root.at("materials").is_array())
    throw InputError(where(root.at("materials"), name) + ": materials",
                     "materials must be an array of tables",
                     "write each material as [[materials]]");
  if (!root.contains("materials") && root.contains("grains"))
    throw InputError(name + ": [[materials]]", "no materials, but the scene has [[grains]]",
                     "add at least one [[materials]] table with a name");
  int n = 0;
  const toml::array none;
  for (const auto& t : root.contains("materials") ? root.at("materials").as_array() : none) {
    const std::string label = fmt::format("[[materials]] #{}", ++n);
    Material m = make_material(validate_table(t, material_schema(), label, name));
    if (index_of(s.materials, m.name) >= 0)
      throw InputError(where(t, name) + ": " + label, "material '" + m.name + "' is defined twice",
                       "give each material its own name");
    s.materials.push_back(m);
  }

  n = 0;
  if (root.contains("grains")) {
    if (!root.at("grains").is_array())
      throw InputError(where(root.at("grains"), name) + ": grains",
                       "grains must be an array of tables", "write each batch as [[grains]]");
    for (const auto& t : root.at("grains").as_array()) {
      const std::string label = fmt::format("[[grains]] #{}", ++n);
      const std::string at = where(t, name) + ": " + label;
      const Params p = validate_table(t, grains_schema(), label, name);
      const int mat = index_of(s.materials, p.text("material"));
      if (mat < 0) {
        std::vector<std::string> names;
        for (const auto& m : s.materials) names.push_back(m.name);
        throw InputError(
            at + " key 'material'",
            "no material '" + p.text("material") + "'" + did_you_mean(p.text("material"), names),
            "name one of the [[materials]]");
      }
      GrainBatch b = make_batch(p, s.domain, at);
      b.density = s.materials[mat].density;
      int sp = index_of(s.species, b.species);
      if (sp < 0) {
        s.species.push_back({b.species, mat});
        sp = static_cast<int>(s.species.size()) - 1;
      } else if (s.species[sp].material != mat) {
        throw InputError(at + " key 'material'",
                         "species '" + b.species + "' already uses another material",
                         "use one material per species");
      }
      s.batches.push_back(std::move(b));
      s.batch_species.push_back(sp);
    }
  }

  const toml::value effects = section("effects");
  read_effects(effects, effects, false, registry, name, s);
  if (s.effects.empty())
    throw InputError(name + ": [effects]", "the scene names no effects, so nothing would happen",
                     "add e.g. [effects.gravity] and [effects.contacts]");
  read_effects(section("probes"), effects, true, registry, name, s);

  const Params run = validate_table(section("run"), run_schema(), "[run]", name);
  s.run.dt = run.real("dt");
  s.run.coupling_interval = static_cast<int>(run.integer("coupling_interval"));
  s.run.end_time = run.real("end_time");
  s.run.max_steps = run.integer("max_steps");

  const Params out = validate_table(section("output"), output_schema(), "[output]", name);
  s.output.folder = out.text("folder");
  s.output.snapshot_interval = out.real("snapshot_interval");
  s.output.timeseries_interval = out.real("timeseries_interval");
  s.output.checkpoint_interval = out.real("checkpoint_interval");
  s.output.progress_interval = out.real("progress_interval");
  if (root.contains("trajectories"))
    s.output.trajectories = make_trajectories(
        validate_table(root.at("trajectories"), trajectories_schema(), "[trajectories]", name),
        where(root.at("trajectories"), name) + ": [trajectories]");
  return s;
}

Scene read_scene(const std::string& path, const EffectRegistry& registry) {
  // A folder opens as an empty stream on Linux, which would read as a scene with no keys.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "is a folder, not a scene file", "give the path of a .toml scene");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path, "cannot open the scene file", "check the path and that it is readable");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, registry);
}

}  // namespace bedshear
