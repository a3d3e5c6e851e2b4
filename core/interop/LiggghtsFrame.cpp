#include "interop/LiggghtsFrame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

#include "common/Error.hpp"
#include "common/ExactInteger.hpp"

namespace bedshear {

const std::vector<LocalKeyword>& pair_gran_local_keywords() {
  // LIGGGHTS 3.8 writes pos (x_i, x_j), vel, id (i, j, periodic flag), force (on i), force_normal,
  // force_tangential, torque, contactArea, delta, contactPoint, in this order.
  static const std::vector<LocalKeyword> k{{"pos", 6},          {"vel", 6},
                                           {"id", 3},           {"force", 3},
                                           {"force_normal", 3}, {"force_tangential", 3},
                                           {"torque", 3},       {"contactArea", 1},
                                           {"delta", 1},        {"contactPoint", 3}};
  return k;
}

namespace {

// LIGGGHTS counts atoms from 1; bedshear's ids, from 0, must be exact in a double.
bool is_atom_id(double id) {
  return id >= 1 && is_grain_id(id - 1);
}

std::string at_row(const DumpFrame& f, std::size_t row) {
  return fmt::format("{}:{}", f.file, f.first_row_line + static_cast<int>(row));
}

std::string at_header(const DumpFrame& f) {
  return fmt::format("{}:{} (frame of timestep {})", f.file, f.line, f.step);
}

// The column of `name`, or -1 when absent and optional.
int find(const DumpFrame& f, const std::string& name) {
  return f.column(name);
}

// Three columns (x, y, z) named prefix + x/y/z-style suffixes: all present, or none.
bool triplet(const DumpFrame& f, const std::vector<std::string>& names, int col[3]) {
  int found = 0;
  for (int a = 0; a < 3; ++a) found += (col[a] = find(f, names[a])) >= 0 ? 1 : 0;
  if (found == 0) return false;
  if (found < 3) {
    std::string missing;
    for (int a = 0; a < 3; ++a)
      if (col[a] < 0) missing += (missing.empty() ? "" : ", ") + names[a];
    throw InputError(at_header(f),
                     "the ITEM: ATOMS header lacks column " + missing + " of " + names[0] + " " +
                         names[1] + " " + names[2],
                     "dump all three components (dump custom ... " + names[0] + " " + names[1] +
                         " " + names[2] + ")");
  }
  return true;
}

int required(const DumpFrame& f, const std::vector<std::string>& names, const std::string& use) {
  for (const auto& n : names)
    if (const int c = find(f, n); c >= 0) return c;
  throw InputError(at_header(f), "the ITEM: ATOMS header has no column '" + names[0] + "'",
                   "add " + names[0] + " to the `dump custom` line: " + use);
}

Vec3 row3(const DumpFrame& f, std::size_t r, const int col[3]) {
  return {f.at(r, col[0]), f.at(r, col[1]), f.at(r, col[2])};
}

Vec3 min_image(Vec3 d, const DumpFrame& box) {
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    const double L = box.box_hi[a] - box.box_lo[a];
    d[a] -= L * std::round(d[a] / L);
  }
  return d;
}

Vec3 wrap(Vec3 x, const DumpFrame& box) {
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    const double L = box.box_hi[a] - box.box_lo[a];
    x[a] -= L * std::floor((x[a] - box.box_lo[a]) / L);
  }
  return x;
}

void read_atoms(const DumpFrame& f, const ImportSettings& s, ImportedFrame& out) {
  const int c_id = required(f, {"id"}, "the grains' identity");
  const int c_type = required(f, {"type"}, "the atom type gives the species");
  int c_x[3];
  const bool unwrapped = !triplet(f, {"x", "y", "z"}, c_x);
  if (unwrapped && !triplet(f, {"xu", "yu", "zu"}, c_x))
    throw InputError(at_header(f), "the ITEM: ATOMS header has no positions (x y z or xu yu zu)",
                     "add x y z to the `dump custom` line (scaled xs ys zs are not read)");
  const int c_radius = find(f, "radius"), c_diameter = find(f, "diameter");
  if (c_radius < 0 && c_diameter < 0)
    throw InputError(at_header(f), "the ITEM: ATOMS header has no column 'radius' (or 'diameter')",
                     "add radius to the `dump custom` line");
  int c_v[3], c_w[3], c_f[3];
  const bool has_v = triplet(f, {"vx", "vy", "vz"}, c_v);
  const bool has_w = triplet(f, {"omegax", "omegay", "omegaz"}, c_w);
  const bool has_f = triplet(f, {"fx", "fy", "fz"}, c_f);
  if (!has_v) out.notes.push_back("no vx vy vz columns: grains/velocity written as zero");
  if (!has_w) out.notes.push_back("no omegax omegay omegaz columns: grains/omega written as zero");
  if (!has_f) out.notes.push_back("no fx fy fz columns: grains/force is not written");

  const std::size_t n = f.rows();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return f.at(a, c_id) < f.at(b, c_id); });
  GrainsSnapshot& g = out.snapshot.grains;
  const double pi = std::numbers::pi;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t r = order[k];
    const double id = f.at(r, c_id), type = f.at(r, c_type);
    if (!is_atom_id(id))
      throw InputError(
          at_row(f, r),
          fmt::format("column 'id' holds {:g}, not an atom id (whole, from 1 to 2^53)", id),
          "give the dump LIGGGHTS wrote");
    if (k > 0 && id == f.at(order[k - 1], c_id))
      throw InputError(at_row(f, r), fmt::format("atom id {:g} appears twice in the frame", id),
                       "give the dump LIGGGHTS wrote");
    if (type < 1 || type != std::floor(type) || type > static_cast<double>(s.species.size()))
      throw InputError(at_row(f, r),
                       fmt::format("column 'type' holds {:g}; {} species are named (types 1 to {})",
                                   type, s.species.size(), s.species.size()),
                       "name one species per atom type: --species NAME,NAME,... (or --scene)");
    const double radius = c_radius >= 0 ? f.at(r, c_radius) : 0.5 * f.at(r, c_diameter);
    if (!(radius > 0))
      throw InputError(at_row(f, r), fmt::format("the radius is {:g}, not > 0", radius),
                       "give the dump LIGGGHTS wrote");
    const int species = static_cast<int>(type) - 1;
    g.id.push_back(static_cast<std::int64_t>(id) - 1);  // bedshear's ids count from 0
    g.position.push_back(unwrapped ? wrap(row3(f, r, c_x), f) : row3(f, r, c_x));
    g.velocity.push_back(has_v ? row3(f, r, c_v) : Vec3{});
    g.omega.push_back(has_w ? row3(f, r, c_w) : Vec3{});
    g.radius.push_back(radius);
    g.species.push_back(species);
    if (has_f) out.force.push_back(row3(f, r, c_f));
    if (s.dry && has_f) {
      const double m =
          s.density[static_cast<std::size_t>(species)] * 4.0 / 3.0 * pi * radius * radius * radius;
      out.force_gravity.push_back(m * s.gravity);
      g.force_contact.push_back(out.force.back() - out.force_gravity.back());
    }
  }
}

struct ContactColumns {
  int pos = -1, id = -1, force = -1, fn = -1, ft = -1, point = -1;
};

ContactColumns contact_columns(const DumpFrame& f, const std::vector<std::string>& keywords) {
  ContactColumns c;
  int width = 0;
  for (const LocalKeyword& k : pair_gran_local_keywords()) {
    if (std::find(keywords.begin(), keywords.end(), k.name) == keywords.end()) continue;
    const std::string name = k.name;
    if (name == "pos") c.pos = width;
    if (name == "id") c.id = width;
    if (name == "force") c.force = width;
    if (name == "force_normal") c.fn = width;
    if (name == "force_tangential") c.ft = width;
    if (name == "contactPoint") c.point = width;
    width += k.width;
  }
  for (const auto& w : keywords) {
    const auto& all = pair_gran_local_keywords();
    if (std::none_of(all.begin(), all.end(), [&](const LocalKeyword& k) { return w == k.name; }))
      throw InputError("--contact-keywords", "'" + w + "' is not a keyword read here",
                       "give the keywords of the `compute pair/gran/local` line among pos, vel, "
                       "id, force, force_normal, force_tangential, torque, contactArea, delta, "
                       "contactPoint (history and heatFlux have no fixed width)");
  }
  if (c.id < 0 || (c.force < 0 && (c.fn < 0 || c.ft < 0)))
    throw InputError("--contact-keywords",
                     "the contacts need 'id' and 'force' (or force_normal and force_tangential)",
                     "compute pair/gran/local with id and force, and give its keywords");
  if (static_cast<int>(f.columns.size()) != width)
    throw InputError(at_header(f),
                     fmt::format("the local dump has {} columns; the keywords {} make {}",
                                 f.columns.size(), fmt::join(keywords, " "), width),
                     "give the keywords of the `compute pair/gran/local` line that wrote it "
                     "(--contact-keywords), and dump every one of its columns in order");
  return c;
}

void read_contacts(const DumpFrame& f, const ImportSettings& s, ImportedFrame& out) {
  const ContactColumns c = contact_columns(f, s.contact_keywords);
  const GrainsSnapshot& g = out.snapshot.grains;
  auto row_of = [&](double id, std::size_t r) {
    // Converted only once known to be an atom id: a double beyond int64 has no conversion.
    const std::int64_t want = is_atom_id(id) ? static_cast<std::int64_t>(id) - 1 : -1;
    const auto it = std::lower_bound(g.id.begin(), g.id.end(), want);
    if (want < 0 || it == g.id.end() || *it != want)
      throw InputError(at_row(f, r),
                       fmt::format("the contact names atom {:g}, which the atoms frame of "
                                   "timestep {} does not hold",
                                   id, f.step),
                       "give the atoms and contacts dumps of the same run (dump every atom)");
    return static_cast<std::size_t>(it - g.id.begin());
  };
  struct Row {
    std::int64_t i, j;
    Vec3 point, fn, ft;
  };
  std::vector<Row> rows;
  out.force_contact_grains.assign(g.id.size(), Vec3{});
  for (std::size_t r = 0; r < f.rows(); ++r) {
    std::size_t a = row_of(f.at(r, c.id), r), b = row_of(f.at(r, c.id + 1), r);
    const Vec3 d = min_image(g.position[b] - g.position[a], f);
    const Vec3 n = d / norm(d);
    Vec3 fn, ft;
    if (c.fn >= 0) {
      fn = {f.at(r, c.fn), f.at(r, c.fn + 1), f.at(r, c.fn + 2)};
      ft = {f.at(r, c.ft), f.at(r, c.ft + 1), f.at(r, c.ft + 2)};
    } else {
      const Vec3 total{f.at(r, c.force), f.at(r, c.force + 1), f.at(r, c.force + 2)};
      fn = dot(total, n) * n;
      ft = total - fn;
    }
    // Middle of the overlap, unless LIGGGHTS wrote its contact point.
    const double overlap = g.radius[a] + g.radius[b] - norm(d);
    Vec3 point = c.point >= 0 ? Vec3{f.at(r, c.point), f.at(r, c.point + 1), f.at(r, c.point + 2)}
                              : g.position[a] + (g.radius[a] - 0.5 * overlap) * n;
    out.force_contact_grains[a] += fn + ft;
    out.force_contact_grains[b] -= fn + ft;
    if (g.id[a] < g.id[b]) {  // bedshear's i is the larger id; the force is on i
      std::swap(a, b);
      fn = -1.0 * fn;
      ft = -1.0 * ft;
    }
    rows.push_back({g.id[a], g.id[b], wrap(point, f), fn, ft});
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& x, const Row& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  ContactsSnapshot& cs = out.snapshot.contacts;
  for (const Row& r : rows) {
    cs.i.push_back(r.i);
    cs.j.push_back(r.j);
    cs.point.push_back(r.point);
    cs.force_normal.push_back(r.fn);
    cs.force_tangential.push_back(r.ft);
  }
}

}  // namespace

ImportedFrame import_frame(const DumpFrame& atoms, const DumpFrame* contacts,
                           const ImportSettings& settings) {
  ImportedFrame out;
  Snapshot& s = out.snapshot;
  s.step = atoms.step;
  s.time = static_cast<double>(atoms.step) * settings.dt;
  s.species_names = settings.species;
  s.box_lo = atoms.box_lo;
  s.box_hi = atoms.box_hi;
  read_atoms(atoms, settings, out);
  if (contacts) {
    read_contacts(*contacts, settings, out);
    if (!out.snapshot.grains.force_contact.empty()) {
      out.force_contact_walls = out.snapshot.grains.force_contact;
      for (std::size_t i = 0; i < out.force_contact_walls.size(); ++i)
        out.force_contact_walls[i] -= out.force_contact_grains[i];
    }
  }
  return out;
}

}  // namespace bedshear
