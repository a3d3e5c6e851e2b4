#include "render/DrawList.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "common/Error.hpp"
#include "render/ColourMap.hpp"

namespace bedshear::render {

namespace {
// Muted, colour-blind-aware hues: red and blue first (large and small grains in the paper).
const Rgb k_palette[] = {{0.80f, 0.25f, 0.20f}, {0.24f, 0.46f, 0.74f}, {0.30f, 0.64f, 0.34f},
                         {0.58f, 0.40f, 0.70f}, {0.90f, 0.62f, 0.15f}, {0.22f, 0.64f, 0.66f},
                         {0.55f, 0.55f, 0.55f}};
constexpr std::size_t k_palette_size = sizeof(k_palette) / sizeof(k_palette[0]);

// Grain ids -> index in the snapshot arrays.
class IdIndex {
 public:
  explicit IdIndex(const GrainsSnapshot& g) {
    identity_ = true;
    for (std::size_t k = 0; k < g.id.size(); ++k)
      if (g.id[k] != static_cast<std::int64_t>(k)) identity_ = false;
    n_ = g.id.size();
    if (!identity_)
      for (std::size_t k = 0; k < g.id.size(); ++k) map_[g.id[k]] = k;
  }
  // -1 when the id is not in the snapshot.
  long long find(std::int64_t id) const {
    if (identity_) return id >= 0 && static_cast<std::size_t>(id) < n_ ? id : -1;
    auto it = map_.find(id);
    return it == map_.end() ? -1 : static_cast<long long>(it->second);
  }

 private:
  bool identity_ = true;
  std::size_t n_ = 0;
  std::unordered_map<std::int64_t, std::size_t> map_;
};

double mean_radius(const GrainsSnapshot& g) {
  if (g.radius.empty()) return 1e-3;
  return std::accumulate(g.radius.begin(), g.radius.end(), 0.0) /
         static_cast<double>(g.radius.size());
}

double top_of_grains(const GrainsSnapshot& g, const std::vector<std::size_t>& shown,
                     double fallback) {
  double z = -1e300;
  for (std::size_t k : shown) z = std::max(z, g.position[k].z + g.radius[k]);
  return z > -1e300 ? z : fallback;
}

void check_sizes(const Snapshot& s) {
  const auto& g = s.grains;
  const std::size_t n = g.position.size();
  if (g.radius.size() != n || g.species.size() != n || g.id.size() != n)
    throw Error("render: snapshot grains have inconsistent array sizes (position " +
                std::to_string(n) + ", radius " + std::to_string(g.radius.size()) + ", species " +
                std::to_string(g.species.size()) + ", id " + std::to_string(g.id.size()) + ")");
  const auto& c = s.contacts;
  if (c.j.size() != c.i.size() || c.force_normal.size() != c.i.size() ||
      c.point.size() != c.i.size())
    throw Error("render: snapshot contacts have inconsistent array sizes");
}

// Minimum-image separation: a contact cannot span half the box, so a longer one is periodic.
Vec3 min_image(Vec3 d, const Vec3& box) {
  for (int k = 0; k < 3; ++k)
    if (box[k] > 0) d[k] -= box[k] * std::round(d[k] / box[k]);
  return d;
}
}  // namespace

std::vector<Rgb> species_palette(const Snapshot& s, const RenderOptions& o) {
  const auto& g = s.grains;
  int n_species = static_cast<int>(s.species_names.size());
  for (int sp : g.species) n_species = std::max(n_species, sp + 1);
  std::vector<Rgb> pal(static_cast<std::size_t>(std::max(n_species, 0)));
  if (!o.species_colours.empty()) {
    for (std::size_t k = 0; k < pal.size(); ++k)
      pal[k] = o.species_colours[k % o.species_colours.size()];
    return pal;
  }
  std::vector<double> sum(pal.size(), 0.0), cnt(pal.size(), 0.0);
  for (std::size_t k = 0; k < g.species.size(); ++k) {
    if (g.species[k] < 0) continue;
    sum[static_cast<std::size_t>(g.species[k])] += g.radius[k];
    cnt[static_cast<std::size_t>(g.species[k])] += 1;
  }
  std::vector<std::size_t> order(pal.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ra = cnt[a] > 0 ? sum[a] / cnt[a] : 0, rb = cnt[b] > 0 ? sum[b] / cnt[b] : 0;
    return ra > rb;
  });
  for (std::size_t rank = 0; rank < order.size(); ++rank)
    pal[order[rank]] = k_palette[rank % k_palette_size];
  return pal;
}

ForceScale force_scale(const Snapshot& s, const RenderOptions& o) {
  ForceScale fs;
  std::vector<double> f;
  f.reserve(s.contacts.force_normal.size());
  for (const Vec3& v : s.contacts.force_normal) f.push_back(norm(v));
  fs.count = f.size();
  if (!f.empty()) {
    fs.mean = std::accumulate(f.begin(), f.end(), 0.0) / static_cast<double>(f.size());
    // 98th percentile, interpolated between order statistics (Hyndman & Fan type 7).
    const double q = 0.98 * static_cast<double>(f.size() - 1);
    const std::size_t k = static_cast<std::size_t>(q);
    std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(k), f.end());
    const double lo = f[k];
    const double hi =
        k + 1 < f.size()
            ? *std::min_element(f.begin() + static_cast<std::ptrdiff_t>(k + 1), f.end())
            : lo;
    fs.top = lo + (q - static_cast<double>(k)) * (hi - lo);
  }
  if (o.force_max > 0) fs.top = o.force_max;
  if (!(fs.top > fs.mean)) fs.top = fs.mean > 0 ? 2 * fs.mean : 1;
  return fs;
}

CapsuleInstance contact_style(double f, const ForceScale& fs, double mean_r,
                              const RenderOptions& o) {
  const ColourMap cmap = colour_map(o.colour_map);
  const double w = o.contact_width * mean_r;
  CapsuleInstance c;
  const Rgb colour = cmap(f / fs.top);
  if (f <= fs.mean) {
    c.radius = 0.2 * w;
    c.colour = mix(colour, o.background, 0.45);
  } else {
    const double s = std::clamp((f - fs.mean) / (fs.top - fs.mean), 0.0, 1.0);
    c.radius = w * (0.4 + 0.6 * s);
    c.colour = colour;
  }
  return c;
}

SlabRange slab_range(const Snapshot& s, const RenderOptions& o) {
  double ylo = s.box_lo.y, yhi = s.box_hi.y;
  if (!(yhi > ylo) && !s.grains.position.empty()) {  // no box given: the grains' extent
    ylo = 1e300;
    yhi = -1e300;
    for (const Vec3& p : s.grains.position) {
      ylo = std::min(ylo, p.y);
      yhi = std::max(yhi, p.y);
    }
  }
  double yc = ylo + o.slab_y * (yhi - ylo);
  if (o.view == View::Highlight) {
    const IdIndex idx(s.grains);
    double sum = 0;
    int n = 0;
    for (std::int64_t id : o.highlight)
      if (long long k = idx.find(id); k >= 0) {
        sum += s.grains.position[static_cast<std::size_t>(k)].y;
        ++n;
      }
    if (n > 0) yc = sum / n;
  }
  return {yc - 0.5 * o.slab_thickness, yc + 0.5 * o.slab_thickness};
}

DrawList build_draw_list(const Snapshot& s, const RenderOptions& o,
                         const std::vector<MarkGroup>& marks) {
  check_sizes(s);
  const auto& g = s.grains;
  const std::size_t n = g.position.size();
  const std::vector<Rgb> pal = species_palette(s, o);
  const std::vector<int> mark = mark_index(g, marks);
  auto colour_of = [&](std::size_t k) {
    if (mark[k] >= 0) return marks[static_cast<std::size_t>(mark[k])].colour;
    return g.species[k] >= 0 && static_cast<std::size_t>(g.species[k]) < pal.size()
               ? pal[static_cast<std::size_t>(g.species[k])]
               : k_palette[k_palette_size - 1];
  };
  std::vector<std::size_t> shown;  // grains that appear (for bounds and the legend)
  // Slab and network views with marks: the marked grains over the faded rest, in any y.
  const bool mark_layer = !marks.empty() && (o.view == View::Slab || o.view == View::Network);
  DrawLayer marked;
  double marked_ylo = 1e300, marked_yhi = -1e300;
  auto take_marked = [&](std::size_t k) {
    marked.spheres.push_back({g.position[k], g.radius[k], colour_of(k)});
    marked_ylo = std::min(marked_ylo, g.position[k].y - g.radius[k]);
    marked_yhi = std::max(marked_yhi, g.position[k].y + g.radius[k]);
    shown.push_back(k);
  };
  DrawList dl;
  dl.mean_radius = mean_radius(g);
  dl.force = force_scale(s, o);
  const Vec3 box = s.box_hi - s.box_lo;
  const SlabRange slab = slab_range(s, o);
  auto in_slab = [&](std::size_t k) {
    return g.position[k].y >= slab.lo && g.position[k].y <= slab.hi;
  };

  std::vector<char> in(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    if (o.view == View::Bed || in_slab(k)) in[k] = 1;

  const IdIndex idx(g);
  auto add_contact = [&](DrawLayer& layer, std::size_t c) {
    const double f = norm(s.contacts.force_normal[c]);
    CapsuleInstance style = contact_style(f, dl.force, dl.mean_radius, o);
    const std::size_t a = static_cast<std::size_t>(idx.find(s.contacts.i[c]));
    if (s.contacts.j[c] < 0) {  // a wall: from the grain to the contact point
      style.a = g.position[a];
      style.b = g.position[a] + min_image(s.contacts.point[c] - g.position[a], box);
      layer.capsules.push_back(style);
      return;
    }
    const std::size_t b = static_cast<std::size_t>(idx.find(s.contacts.j[c]));
    const Vec3 d = min_image(g.position[b] - g.position[a], box);
    style.a = g.position[a];
    style.b = g.position[a] + d;
    layer.capsules.push_back(style);
    if (!(style.b == g.position[b])) {  // across a periodic boundary: draw the other end too
      style.a = g.position[b] - d;
      style.b = g.position[b];
      layer.capsules.push_back(style);
    }
  };
  auto valid = [&](std::size_t c) {
    return idx.find(s.contacts.i[c]) >= 0 &&
           (s.contacts.j[c] < 0 || idx.find(s.contacts.j[c]) >= 0);
  };
  const std::size_t m = s.contacts.i.size();

  if (o.view == View::Bed || o.view == View::Slab) {
    DrawLayer l;
    for (std::size_t k = 0; k < n; ++k)
      if (mark_layer && mark[k] >= 0) {
        take_marked(k);
      } else if (in[k]) {
        const Rgb c = mark_layer ? mix(colour_of(k), o.background, o.fade) : colour_of(k);
        l.spheres.push_back({g.position[k], g.radius[k], c});
        shown.push_back(k);
      }
    dl.layers.push_back(std::move(l));
    if (mark_layer) dl.layers.push_back(std::move(marked));
  } else if (o.view == View::Network) {
    DrawLayer grains, contacts;
    for (std::size_t k = 0; k < n; ++k)
      if (mark_layer && mark[k] >= 0) {
        take_marked(k);
      } else if (in[k]) {
        grains.spheres.push_back(
            {g.position[k], g.radius[k], mix(colour_of(k), o.background, o.fade)});
        shown.push_back(k);
      }
    for (std::size_t c = 0; c < m; ++c) {
      if (!valid(c)) continue;
      const std::size_t a = static_cast<std::size_t>(idx.find(s.contacts.i[c]));
      const bool wall = s.contacts.j[c] < 0;
      if (in[a] && (wall || in[static_cast<std::size_t>(idx.find(s.contacts.j[c]))]))
        add_contact(contacts, c);
    }
    dl.shows_contacts = true;
    dl.layers.push_back(std::move(grains));
    if (mark_layer) dl.layers.push_back(std::move(marked));
    dl.layers.push_back(std::move(contacts));
  } else {  // Highlight
    std::unordered_set<std::int64_t> hl(o.highlight.begin(), o.highlight.end());
    std::vector<char> role(n, 0);  // 0 context, 1 partner, 2 highlighted
    // An id not in the snapshot is refused, not skipped: the picture would not show what was
    // asked for.
    std::vector<std::int64_t> missing;
    for (std::int64_t id : o.highlight)
      if (long long k = idx.find(id); k >= 0)
        role[static_cast<std::size_t>(k)] = 2;
      else
        missing.push_back(id);
    if (!missing.empty()) {
      std::string ids;
      for (std::size_t k = 0; k < missing.size() && k < 5; ++k)
        ids += (k ? ", " : "") + std::to_string(missing[k]);
      if (missing.size() > 5) ids += fmt::format(" and {} more", missing.size() - 5);
      throw InputError(
          "render.highlight",
          missing.size() == o.highlight.size()
              ? std::string("none of the highlighted grain ids is in the snapshot")
              : fmt::format("grain id{} {} {} not in the snapshot", missing.size() > 1 ? "s" : "",
                            ids, missing.size() > 1 ? "are" : "is"),
          "pick ids from the snapshot's grains/id dataset");
    }
    DrawLayer context, partners, chosen, contacts;
    for (std::size_t c = 0; c < m; ++c) {
      if (!valid(c)) continue;
      const bool hi =
          hl.count(s.contacts.i[c]) || (s.contacts.j[c] >= 0 && hl.count(s.contacts.j[c]));
      if (!hi) continue;
      add_contact(contacts, c);
      for (std::int64_t id : {s.contacts.i[c], s.contacts.j[c]})
        if (id >= 0) {
          const std::size_t k = static_cast<std::size_t>(idx.find(id));
          if (role[k] == 0) role[k] = 1;
        }
    }
    Box3 focus{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
    double rmax = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (role[k] == 0) continue;
      const Rgb c = role[k] == 2 ? colour_of(k) : mix(colour_of(k), o.background, 0.3);
      (role[k] == 2 ? chosen : partners).spheres.push_back({g.position[k], g.radius[k], c});
      shown.push_back(k);
      rmax = std::max(rmax, g.radius[k]);
      for (int a = 0; a < 3; ++a) {
        focus.lo[a] = std::min(focus.lo[a], g.position[k][a] - g.radius[k]);
        focus.hi[a] = std::max(focus.hi[a], g.position[k][a] + g.radius[k]);
      }
    }
    for (int a = 0; a < 3; ++a) {
      focus.lo[a] -= 1.5 * rmax;
      focus.hi[a] += 1.5 * rmax;
    }
    dl.bounds = focus;
    // Context: the slab's other grains that reach into the framed x-z window.
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& p = g.position[k];
      const double r = g.radius[k];
      if (role[k] == 0 && in[k] && p.x + r > focus.lo.x && p.x - r < focus.hi.x &&
          p.z + r > focus.lo.z && p.z - r < focus.hi.z)
        context.spheres.push_back({p, r, mix(colour_of(k), o.background, o.fade)});
    }
    dl.shows_contacts = true;
    dl.layers.push_back(std::move(context));
    dl.layers.push_back(std::move(partners));
    dl.layers.push_back(std::move(chosen));  // over its partners, so it is never hidden
    dl.layers.push_back(std::move(contacts));
  }

  if (o.view != View::Highlight) {
    const double top = top_of_grains(g, shown, s.box_hi.z);
    dl.bounds.lo = {s.box_lo.x, o.view == View::Bed ? s.box_lo.y : slab.lo, s.box_lo.z};
    dl.bounds.hi = {s.box_hi.x, o.view == View::Bed ? s.box_hi.y : slab.hi,
                    std::max(top, s.box_lo.z + 1e-9)};
    if (marked_yhi >= marked_ylo) {  // marked grains outside the slab stay inside the frustum
      dl.bounds.lo.y = std::min(dl.bounds.lo.y, marked_ylo);
      dl.bounds.hi.y = std::max(dl.bounds.hi.y, marked_yhi);
    }
  }
  // A snapshot without a usable box: frame the grains themselves.
  for (int a = 0; a < 3; ++a)
    if (!(dl.bounds.hi[a] > dl.bounds.lo[a]) && n > 0) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t k = 0; k < n; ++k) {
        lo = std::min(lo, g.position[k][a] - g.radius[k]);
        hi = std::max(hi, g.position[k][a] + g.radius[k]);
      }
      dl.bounds.lo[a] = lo;
      dl.bounds.hi[a] = hi;
    }
  for (int a = 0; a < 3; ++a)
    if (!(dl.bounds.hi[a] > dl.bounds.lo[a])) dl.bounds.hi[a] = dl.bounds.lo[a] + 1e-3;

  // Legend: the species that appear, in species order.
  std::vector<char> seen(pal.size(), 0);
  for (std::size_t k : shown)
    if (g.species[k] >= 0 && static_cast<std::size_t>(g.species[k]) < pal.size())
      seen[static_cast<std::size_t>(g.species[k])] = 1;
  for (std::size_t sp = 0; sp < pal.size(); ++sp)
    if (seen[sp])
      dl.legend.push_back(
          {sp < s.species_names.size() ? s.species_names[sp] : "species " + std::to_string(sp),
           o.view == View::Network || mark_layer ? mix(pal[sp], o.background, o.fade)
                                                 : pal[sp]});  // as drawn
  std::vector<char> marked_seen(marks.size(), 0);
  for (int group : mark)
    if (group >= 0) marked_seen[static_cast<std::size_t>(group)] = 1;
  for (std::size_t group = 0; group < marks.size(); ++group)
    if (marked_seen[group]) dl.legend.push_back({marks[group].label, marks[group].colour});
  return dl;
}

}  // namespace bedshear::render
