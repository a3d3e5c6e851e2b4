#include "analysis/BedAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/BlockAverage.hpp"
#include "analysis/ContactAngles.hpp"
#include "analysis/TrackedGrains.hpp"
#include "common/Error.hpp"

namespace bedshear::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Solid-volume-weighted mean diameter of the grains of `species` (-1: all), as the paper's
// d = 0.4 d_l + 0.6 d_s for a 40:60 mix by volume.
double mean_diameter(const Snapshot& s, int species) {
  double v = 0, vd = 0;
  const auto& g = s.grains;
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    if (species >= 0 && g.species[i] != species) continue;
    const double r = g.radius[i], vol = r * r * r;
    v += vol;
    vd += vol * 2 * r;
  }
  return v > 0 ? vd / v : kNaN;
}

// Bins x snapshots of one profile, [snapshot][bin]; column(k) is bin k over time.
struct Series {
  std::size_t bins = 0;
  std::vector<double> rows;
  void push(const std::vector<double>& row) { rows.insert(rows.end(), row.begin(), row.end()); }
  std::size_t size() const { return bins == 0 ? 0 : rows.size() / bins; }
  std::vector<double> column(std::size_t k, std::size_t from, std::size_t to) const {
    std::vector<double> c;
    for (std::size_t t = from; t < to; ++t) c.push_back(rows[t * bins + k]);
    return c;
  }
  Profile average(std::size_t from, std::size_t to, int min_blocks) const {
    Profile p;
    for (std::size_t k = 0; k < bins; ++k) {
      const MeanError m = block_average(column(k, from, to), min_blocks);
      p.mean.push_back(m.mean);
      p.error.push_back(m.error);
    }
    return p;
  }
  std::vector<double> mean(std::size_t from, std::size_t to) const {
    return average(from, to, 2).mean;
  }
};

int choose_large(const Snapshot& s, const AnalysisOptions& o) {
  if (!o.large_species.empty()) {
    for (std::size_t k = 0; k < s.species_names.size(); ++k)
      if (s.species_names[k] == o.large_species) return static_cast<int>(k);
    std::string names;
    for (const auto& n : s.species_names) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--large-species", "the run has no species '" + o.large_species + "'",
                     "choose one of: " + names);
  }
  if (s.species_names.size() < 2) return -1;
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.species_names.size()); ++k)
    if (std::isfinite(mean_diameter(s, k)) &&
        (best < 0 || mean_diameter(s, k) > mean_diameter(s, best)))
      best = k;
  return best;
}

}  // namespace

BedAnalysis analyze_bed(std::size_t count, const std::function<Snapshot(std::size_t)>& read,
                        const RunPhysics& physics, const AnalysisOptions& o,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  if (count == 0) throw InputError("analyze", "no snapshots to analyse", "widen --from/--to");
  BedAnalysis a;
  Snapshot first = read(0);
  a.species = first.species_names;
  const std::size_t ns = a.species.size(), groups = 1 + ns;
  BedConstants& c = a.constants;
  c.diameter = mean_diameter(first, -1);
  if (!std::isfinite(c.diameter))
    throw InputError("analyze", "the first snapshot holds no grains", "analyse a run with grains");
  double v = 0, vr = 0;
  for (std::size_t i = 0; i < first.grains.id.size(); ++i) {
    const double r = first.grains.radius[i], vol = r * r * r;
    const auto sp = static_cast<std::size_t>(first.grains.species[i]);
    v += vol;
    vr += vol * (sp < physics.species_density.size() ? physics.species_density[sp] : kNaN);
  }
  c.grain_density = vr / v;
  c.fluid_density = physics.fluid_density;
  c.viscosity = physics.viscosity;
  c.gravity = physics.gravity;
  c.floor = first.box_lo.z;
  c.lid_height = first.box_hi.z;
  a.bins = ZBins::covering(first.box_lo.z, first.box_hi.z, o.bin_width * c.diameter);
  a.large = choose_large(first, o);
  for (int k = 0; k < static_cast<int>(ns) && a.large >= 0; ++k)
    if (k != a.large && (a.small < 0 || mean_diameter(first, k) < mean_diameter(first, a.small)))
      a.small = k;
  if (a.small < 0) a.large = -1;

  std::vector<double> diameters{c.diameter};
  for (std::size_t k = 0; k < ns; ++k)
    diameters.push_back(mean_diameter(first, static_cast<int>(k)));

  const auto nb = static_cast<std::size_t>(a.bins.count);
  std::vector<std::array<Series, kQuantities>> series(groups);
  Series tau{nb, {}}, conc{nb, {}};
  for (auto& g : series)
    for (auto& q : g) {
      q.bins = nb;
      q.rows.reserve(count * nb);  // not the doubling of a growing vector
    }
  tau.rows.reserve(count * nb);
  if (a.large >= 0) conc.rows.reserve(count * nb);
  const double period = physics.periodic_x ? first.box_hi.x - first.box_lo.x : 0.0;
  const double area = (first.box_hi.x - first.box_lo.x) * (first.box_hi.y - first.box_lo.y);
  ContactAngles angles(a.bins, o.angle_bins, std::max(0, a.large), period);
  TrackedGrains tracks(std::max(0, a.large));

  auto consume = [&](const Snapshot& s) {
    const ContactEnds ends = contact_ends(s);
    const SpaceProfiles p = space_profiles(s, ends, a.bins, a.large);
    a.times.push_back(s.time);
    for (std::size_t g = 0; g < groups && g < p.groups.size(); ++g)
      for (int q = 0; q < kQuantities; ++q) series[g][q].push(p.groups[g][q]);
    tau.push(p.shear_stress);
    if (a.large >= 0) {
      conc.push(p.concentration);
      a.z_large.push_back(species_height(s, a.large));
      a.z_small.push_back(species_height(s, a.small));
      angles.add(s, ends);
      tracks.add(s, ends);
    }
  };
  {
    const Snapshot s = std::move(first);  // released before the next one is read
    consume(s);
  }
  if (progress) progress(1, count);
  for (std::size_t k = 1; k < count; ++k) {
    consume(read(k));
    if (progress) progress(k + 1, count);
  }

  const std::size_t nt = a.times.size();
  a.groups.resize(groups);
  for (std::size_t g = 0; g < groups; ++g) {
    GroupResult& r = a.groups[g];
    r.name = g == 0 ? "all" : a.species[g - 1];
    r.diameter = diameters[g];
    const double dg = r.diameter;
    r.weight = c.grain_density * std::numbers::pi * dg * dg * dg / 6 * c.gravity;
    for (int q = 0; q < kQuantities; ++q)
      r.profiles[static_cast<std::size_t>(q)] = series[g][q].average(0, nt, o.min_blocks);
    r.coordination_map = series[g][kCoordination].rows;
  }
  a.shear_stress = tau.average(0, nt, o.min_blocks);

  double lid = 0;
  for (double t : a.times) lid += physics.lid ? physics.lid_schedule.velocity(t) : 0.0;
  lid /= static_cast<double>(nt);
  auto window = [&](std::size_t from, std::size_t to) {
    WindowProfiles w;
    w.phi = series[0][kPhi].mean(from, to);
    w.vx = series[0][kVx].mean(from, to);
    w.shear_stress = tau.mean(from, to);
    w.fluid_force = series[0][kFluid].mean(from, to);
    w.lid_velocity = lid;
    w.duration = a.times[to - 1] - a.times[from];
    return estimate_window(a.bins, w, c, o);
  };
  a.estimates = window(0, nt);
  // Contiguous blocks: each block's estimate, then their spread.
  const std::size_t nblocks = std::min<std::size_t>(static_cast<std::size_t>(o.blocks), nt);
  std::vector<WindowEstimates> blocks;
  for (std::size_t b = 0; b < nblocks && nblocks >= 2; ++b)
    blocks.push_back(window(b * nt / nblocks, (b + 1) * nt / nblocks));
  auto spread = [&](auto&& get) {
    std::vector<double> x;
    for (const auto& e : blocks) x.push_back(get(e));
    return independent_mean(x).error;
  };
  const WindowEstimates& e = a.estimates;
  const double d = c.diameter;
  auto add = [&](const char* name, const char* unit, const char* doc, double value, auto&& get) {
    a.scalars.push_back({name, unit, doc, value, spread(get)});
  };
  add("d", "m", "solid-volume-weighted mean grain diameter", d, [&](auto&) { return d; });
  add("phi_sat", "-", "saturated solid fraction", e.phi_sat, [](auto& x) { return x.phi_sat; });
  add("z_s", "m", "bed surface, <phi> = phi_sat / 2", e.z_s, [](auto& x) { return x.z_s; });
  add("z_c", "m", "creep-bedload transition, kink of <V_x>", e.kink.z,
      [](auto& x) { return x.kink.z; });
  add("z_f", "m", "where <|F_fp|> leaves its creep-layer value", e.z_f,
      [](auto& x) { return x.z_f; });
  for (const char* n : {"z_s", "z_c", "z_f"}) {
    const Scalar s = *std::find_if(a.scalars.begin(), a.scalars.end(),
                                   [&](const Scalar& x) { return x.name == n; });
    a.scalars.push_back({s.name + "_over_d", "-", s.doc + ", in d", s.value / d, s.error / d});
  }
  add("lid_velocity", "m/s", "U_lid, mean over the snapshots", lid, [&](auto&) { return lid; });
  add("surface_velocity", "m/s", "<u_p,surf>: <V_x> about z_s", e.surface_velocity,
      [](auto& x) { return x.surface_velocity; });
  add("film", "m", "h_f = H - z_s", e.shields.film, [](auto& x) { return x.shields.film; });
  add("shear_rate_film", "1/s", "(U_lid - <u_p,surf>) / h_f", e.shields.shear_rate,
      [](auto& x) { return x.shields.shear_rate; });
  add("theta", "-", "Shields number with the surface velocity", e.shields.theta,
      [](auto& x) { return x.shields.theta; });
  add("theta_lid", "-", "Shields number from the lid alone", e.shields.theta_lid,
      [](auto& x) { return x.shields.theta_lid; });
  const Scalar th = a.scalars[a.scalars.size() - 2];
  a.scalars.push_back({"theta_over_theta_c", "-", "theta / theta_c", th.value / o.theta_critical,
                       th.error / o.theta_critical});
  // The stress the lid puts in, measured: -F_x / A of the liquid on it over the window, and the
  // Shields number it gives, tau_lid / ((rho_p - rho_f) g d).
  std::vector<double> stress;
  for (std::size_t m = 0; m < physics.lid_force_time.size(); ++m)
    if (physics.lid_force_time[m] >= a.times.front() && physics.lid_force_time[m] <= a.times.back())
      stress.push_back(-physics.lid_force_x[m] / area);
  if (!stress.empty()) {
    const MeanError m = block_average(stress, o.min_blocks);
    const double scale = (c.grain_density - c.fluid_density) * c.gravity * d;
    a.scalars.push_back({"lid_shear_stress", "Pa",
                         "-F_x / A of the liquid on the lid (time series, blocking error)", m.mean,
                         m.error});
    a.scalars.push_back(
        {"theta_stress", "-", "tau_lid / ((rho_p - rho_f) g d)", m.mean / scale, m.error / scale});
  } else {
    a.notes.push_back(
        "no time series wall_force/lid/liquid_x ([probes.wall_force]): no measured "
        "lid stress");
  }
  a.rheology_error.resize(5);
  for (std::size_t k = 0; k < nb; ++k) {
    auto at = [k](const std::vector<double>& p) { return p[k]; };
    a.rheology_error[0].error.push_back(spread([&](auto& x) { return at(x.rheology.shear_rate); }));
    a.rheology_error[1].error.push_back(spread([&](auto& x) { return at(x.rheology.strain); }));
    a.rheology_error[2].error.push_back(
        spread([&](auto& x) { return at(x.rheology.confinement); }));
    a.rheology_error[3].error.push_back(
        spread([&](auto& x) { return at(x.rheology.viscous_number); }));
    a.rheology_error[4].error.push_back(
        spread([&](auto& x) { return at(x.rheology.effective_viscosity); }));
  }
  if (!physics.lid) a.notes.push_back("the run has no moving lid: U_lid = 0, theta = 0");
  if (!std::isfinite(e.z_s)) a.notes.push_back("no bed surface: <phi> never falls to phi_sat/2");
  if (!std::isfinite(e.kink.z))
    a.notes.push_back("no kink in <V_x>: too few bins with V_x > 0 below z_s for two fits");

  if (a.large < 0) {
    a.notes.push_back("fewer than two species: no C_l, alpha, tracked grains or contact angles");
    return a;
  }
  a.concentration_map = conc.rows;
  const auto& fl = series[1 + static_cast<std::size_t>(a.large)][kContactZ].rows;
  const auto& fa = series[0][kContactZ].rows;
  for (std::size_t m = 0; m < fa.size(); ++m) a.contact_z_ratio_map.push_back(fl[m] / fa[m]);
  a.concentration_start.assign(conc.rows.begin(), conc.rows.begin() + static_cast<long>(nb));
  a.tail_from = a.times.back() - o.tail * (a.times.back() - a.times.front());
  std::size_t tail0 = 0;
  while (tail0 + 1 < nt && a.times[tail0] < a.tail_from) ++tail0;
  a.concentration_tail = conc.average(tail0, nt, o.min_blocks);
  const double sep0 = a.z_small[0] - a.z_large[0];
  for (std::size_t t = 0; t < nt; ++t)
    a.alpha.push_back(segregation_degree(a.z_small[t] - a.z_large[t], sep0));
  a.alpha_fit = fit_saturating_exponential(a.times, a.alpha);
  if (!a.alpha_fit.ok) a.notes.push_back("alpha(t) not fitted: " + a.alpha_fit.message);

  a.track_ids = tracks.ids();
  a.track_z = tracks.heights();
  a.track_contacts = tracks.contacts();
  for (int k = 0; k < angles.angle_bins(); ++k) a.angle_centres.push_back(angles.angle_centre(k));
  if (!std::isfinite(e.z_s) || !std::isfinite(e.kink.z)) {
    a.notes.push_back("no layers (z_c or z_s missing): no tracked grains or contact angles");
    return a;
  }
  const double zc = e.kink.z, third = (e.z_s - zc) / 3;
  const double inf = std::numeric_limits<double>::infinity();
  a.layers = {{"creep", c.floor + o.creep_from * d, zc, {}, {}},
              {"bedload_bottom", zc, zc + third, {}, {}},
              {"bedload_middle", zc + third, zc + 2 * third, {}, {}},
              {"bedload_top", zc + 2 * third, inf, {}, {}}};
  for (Layer& l : a.layers) {
    l.tracked = tracks.choose(l.z0, l.z1, o.tracked);
    l.angle_counts = angles.layer(l.z0, l.z1);
  }
  return a;
}

}  // namespace bedshear::analysis
