#include "scene/Fingerprint.hpp"

#include <fmt/format.h>

namespace bedshear {

namespace {

std::string exact(const Value& v) {
  return format_value(v, true);
}
Table rows(const std::vector<Vec3>& v) {
  Table t;
  for (const Vec3& x : v) t.push_back({x.x, x.y, x.z});
  return t;
}

}  // namespace

std::vector<std::string> scene_fingerprint(const Scene& s) {
  std::vector<std::string> out;
  auto add = [&](const std::string& key, const std::string& value) {
    out.push_back(key + " = " + value);
  };
  const Domain& d = s.domain;
  add("[domain] origin", exact(d.lo));
  add("[domain] size", exact(d.hi - d.lo));
  add("[domain] periodic_x", d.periodic[0] ? "true" : "false");
  add("[domain] periodic_y", d.periodic[1] ? "true" : "false");
  add("[domain] lid", d.lid ? "true" : "false");
  add("[domain] lid_velocity", exact(d.lid_schedule.t) + " " + exact(d.lid_schedule.u));
  add("[domain] lid_interpolation", d.lid_schedule.linear ? "linear" : "step");
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const Material& m = s.materials[k];
    const std::string t = fmt::format("[[materials]] #{} ", k + 1);
    add(t + "name", m.name);
    add(t + "density", exact(m.density));
    add(t + "youngs_modulus", exact(m.youngs_modulus));
    add(t + "poisson_ratio", exact(m.poisson_ratio));
    add(t + "restitution", exact(m.restitution));
    add(t + "friction", exact(m.friction));
    add(t + "rolling_friction", exact(m.rolling_friction));
  }
  for (std::size_t k = 0; k < s.batches.size(); ++k) {
    const GrainBatch& b = s.batches[k];
    const std::string t = fmt::format("[[grains]] #{} ", k + 1);
    add(t + "species", b.species);
    add(t + "material", s.materials.at(s.species.at(s.batch_species.at(k)).material).name);
    add(t + "from_snapshot", b.from_snapshot);
    add(t + "positions", exact(rows(b.positions)));
    add(t + "diameters", exact(b.diameters));
    add(t + "velocities", exact(rows(b.velocities)));
    add(t + "count", std::to_string(b.count));
    add(t + "solid_volume", exact(b.solid_volume));
    add(t + "diameter", exact(b.diameter_mean));
    add(t + "diameter_std", exact(b.diameter_std));
    add(t + "diameter_cut", exact(b.diameter_cut));
    add(t + "region_lo", exact(b.region_lo));
    add(t + "region_hi", exact(b.region_hi));
    add(t + "seed", std::to_string(b.seed));
  }
  for (const auto& e : s.effects) {
    add("[effects." + e.name + "]", "on");
    for (const auto& [key, value] : e.params.values())
      add("[effects." + e.name + "] " + key, exact(value));
  }
  add("[run] dt", exact(s.run.dt));
  add("[run] coupling_interval", std::to_string(s.run.coupling_interval));
  return out;
}

SceneRecord scene_record(const Scene& scene) {
  return {scene.text, scene_fingerprint(scene)};
}

std::uint64_t fingerprint_hash(const std::vector<std::string>& lines) {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& line : lines)
    for (unsigned char c : line + "\n") h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace bedshear
