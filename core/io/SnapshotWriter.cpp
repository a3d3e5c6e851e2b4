#include "io/SnapshotWriter.hpp"

namespace bedshear {

void write_snapshot_layout(h5::File& f, const Snapshot& s, bool with_contacts) {
  const GrainsSnapshot& g = s.grains;
  f.write("grains/id", g.id);
  f.write("grains/position", g.position, "m");
  f.write("grains/velocity", g.velocity, "m/s");
  f.write("grains/omega", g.omega, "rad/s");
  f.write("grains/radius", g.radius, 1, "m");
  f.write("grains/species", g.species);
  if (!g.force_fluid.empty()) f.write("grains/force_fluid", g.force_fluid, "N");
  if (!g.force_contact.empty()) f.write("grains/force_contact", g.force_contact, "N");
  if (with_contacts) {
    const ContactsSnapshot& c = s.contacts;
    f.write("contacts/i", c.i);
    f.write("contacts/j", c.j);
    f.write("contacts/point", c.point, "m");
    f.write("contacts/force_normal", c.force_normal, "N");
    f.write("contacts/force_tangential", c.force_tangential, "N");
  }
  f.write_strings("species", s.species_names);
  f.write("box/lo", std::vector<double>{s.box_lo.x, s.box_lo.y, s.box_lo.z}, 1, "m");
  f.write("box/hi", std::vector<double>{s.box_hi.x, s.box_hi.y, s.box_hi.z}, 1, "m");
  f.attribute("/", "time", s.time);
  f.attribute("/", "step", s.step);
}

void write_force_part(h5::File& f, const std::string& name, const std::vector<Vec3>& v,
                      const std::string& doc) {
  if (v.empty()) return;
  f.write(name, v, "N");
  f.attribute(name, "doc", doc);
}

}  // namespace bedshear
