#include "analysis/SpaceProfiles.hpp"

#include <cmath>
#include <limits>

namespace bedshear::analysis {

const QuantityInfo& quantity_info(Quantity q) {
  static const std::array<QuantityInfo, kQuantities> info{{
      {"phi", "-", "solid fraction: exact volume of the spheres in the slab over its volume"},
      {"vx", "m/s", "grain velocity in x, weighted by each sphere's volume in the slab"},
      {"coordination", "-", "grain-grain contacts per grain, grains by centre"},
      {"force_fluid_x", "N", "mean F_fp,x of the grains with their centre in the bin"},
      {"force_fluid_y", "N", "mean F_fp,y"},
      {"force_fluid_z", "N", "mean F_fp,z"},
      {"force_fluid", "N", "|mean F_fp| of the bin"},
      {"force_contact_x", "N", "mean F_c,x of the grains with their centre in the bin"},
      {"force_contact_y", "N", "mean F_c,y"},
      {"force_contact_z", "N", "mean F_c,z"},
      {"force_contact", "N", "|mean F_c| of the bin"},
  }};
  return info[static_cast<std::size_t>(q)];
}

namespace {

// The bin's mean force in the four quantities from `first` on: x, y, z and its magnitude.
void put_mean(GroupProfile& out, int first, std::size_t k, const Vec3& sum, double n) {
  const Vec3 f = sum * (1 / n);
  const std::array<double, 4> v{f.x, f.y, f.z, norm(f)};
  for (std::size_t c = 0; c < 4; ++c) out[static_cast<std::size_t>(first) + c][k] = v[c];
}

}  // namespace

SpaceProfiles space_profiles(const Snapshot& s, const ContactEnds& ends, const ZBins& bins,
                             int large) {
  const auto nb = static_cast<std::size_t>(bins.count);
  const std::size_t groups = 1 + s.species_names.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double area = (s.box_hi.x - s.box_lo.x) * (s.box_hi.y - s.box_lo.y);
  const auto& g = s.grains;
  const bool fluid = !g.force_fluid.empty(), contact = !g.force_contact.empty();

  struct Sums {
    std::vector<double> volume, volume_vx, grains, contacts;
    std::vector<Vec3> fluid, contact;
  };
  std::vector<Sums> sums(groups);
  for (auto& x : sums) {
    x.volume.assign(nb, 0);
    x.volume_vx.assign(nb, 0);
    x.grains.assign(nb, 0);
    x.contacts.assign(nb, 0);
    x.fluid.assign(nb, Vec3{});
    x.contact.assign(nb, Vec3{});
  }
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    const std::size_t own[2] = {0, 1 + static_cast<std::size_t>(g.species[i])};
    const double vx = g.velocity[i].x;
    bins.for_each_slab(g.position[i].z, g.radius[i], [&](int k, double v) {
      for (std::size_t grp : own) {
        sums[grp].volume[static_cast<std::size_t>(k)] += v;
        sums[grp].volume_vx[static_cast<std::size_t>(k)] += v * vx;
      }
    });
    const int k = bins.index(g.position[i].z);
    if (k < 0) continue;
    const auto kk = static_cast<std::size_t>(k);
    for (std::size_t grp : own) {
      Sums& x = sums[grp];
      x.grains[kk] += 1;
      x.contacts[kk] += ends.per_grain[i];
      if (fluid) x.fluid[kk] += g.force_fluid[i];
      if (contact) x.contact[kk] += g.force_contact[i];
    }
  }

  SpaceProfiles p;
  p.time = s.time;
  p.groups.resize(groups);
  for (std::size_t grp = 0; grp < groups; ++grp) {
    const Sums& x = sums[grp];
    GroupProfile& out = p.groups[grp];
    for (auto& v : out) v.assign(nb, nan);
    for (std::size_t k = 0; k < nb; ++k) {
      out[kPhi][k] = x.volume[k] / (area * bins.width);
      if (x.volume[k] > 0) out[kVx][k] = x.volume_vx[k] / x.volume[k];
      if (!(x.grains[k] > 0)) continue;
      const double n = x.grains[k];
      out[kCoordination][k] = x.contacts[k] / n;
      if (fluid) put_mean(out, kFluidX, k, x.fluid[k], n);
      if (contact) put_mean(out, kContactX, k, x.contact[k], n);
    }
  }
  if (large >= 0) {
    p.concentration.assign(nb, nan);
    const Sums& all = sums[0];
    const Sums& l = sums[1 + static_cast<std::size_t>(large)];
    for (std::size_t k = 0; k < nb; ++k)
      if (all.volume[k] > 0) p.concentration[k] = l.volume[k] / all.volume[k];
  }

  p.shear_stress.assign(nb, 0);
  const auto& c = s.contacts;
  for (std::size_t m = 0; m < c.i.size(); ++m) {
    const int j = ends.row_j[m];
    if (j < 0) continue;
    const auto ri = static_cast<std::size_t>(ends.row_i[m]), rj = static_cast<std::size_t>(j);
    double zi = g.position[ri].z, zj = g.position[rj].z;
    // The force on grain i; the upper grain pushes the lower one with the opposite force.
    const double fx_on_i = c.force_normal[m].x + c.force_tangential[m].x;
    const double on_lower = zi < zj ? fx_on_i : -fx_on_i;
    if (zi > zj) std::swap(zi, zj);
    // Bin centres zi < z_k <= zj.
    const int k0 = std::max(0, static_cast<int>(std::floor((zi - bins.lo) / bins.width - 0.5)) + 1);
    for (int k = k0; k < bins.count && bins.centre(k) <= zj; ++k)
      if (bins.centre(k) > zi) p.shear_stress[static_cast<std::size_t>(k)] += on_lower / area;
  }
  return p;
}

}  // namespace bedshear::analysis
