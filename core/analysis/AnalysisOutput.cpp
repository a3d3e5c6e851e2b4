#include "analysis/AnalysisOutput.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "io/AtomicWrite.hpp"
#include "io/Hdf5.hpp"

namespace bedshear::analysis {

namespace fs = std::filesystem;

namespace {

struct Column {
  std::string name, unit, doc;
  std::vector<double> values;
};

// Every profile on the z bins, each with its error where it has one.
std::vector<Column> profile_columns(const BedAnalysis& a) {
  std::vector<Column> cols;
  std::vector<double> z, zd;
  for (int k = 0; k < a.bins.count; ++k) {
    z.push_back(a.bins.centre(k));
    zd.push_back(a.bins.centre(k) / a.constants.diameter);
  }
  cols.push_back({"z", "m", "bin centre", z});
  cols.push_back({"z_over_d", "-", "bin centre over d", zd});
  auto ratio = [](const std::vector<double>& x, double s) {
    std::vector<double> r;
    for (double v : x) r.push_back(v / s);
    return r;
  };
  for (const GroupResult& g : a.groups) {
    for (int q = 0; q < kQuantities; ++q) {
      const QuantityInfo& info = quantity_info(static_cast<Quantity>(q));
      const Profile& p = g.profiles[static_cast<std::size_t>(q)];
      const std::string name = g.name + "/" + std::string(info.name);
      cols.push_back({name, std::string(info.unit), std::string(info.doc), p.mean});
      cols.push_back({name + "_error", std::string(info.unit), "blocking standard error", p.error});
      if (info.unit == "N")
        cols.push_back({name + "_over_weight", "-", "over m g of a grain of the group's mean d",
                        ratio(p.mean, g.weight)});
    }
    std::vector<double> cf;
    for (std::size_t k = 0; k < g.profiles[kFluid].mean.size(); ++k)
      cf.push_back(g.profiles[kContact].mean[k] / g.profiles[kFluid].mean[k]);
    cols.push_back({g.name + "/contact_over_fluid", "-", "<|F_c|> / <|F_fp|>", cf});
  }
  const Rheology& r = a.estimates.rheology;
  const std::array<std::pair<const char*, const char*>, 5> names{{{"shear_rate", "1/s"},
                                                                  {"strain", "-"},
                                                                  {"confinement", "Pa"},
                                                                  {"viscous_number", "-"},
                                                                  {"effective_viscosity", "Pa s"}}};
  const std::array<const std::vector<double>*, 5> values{&r.shear_rate, &r.strain, &r.confinement,
                                                         &r.viscous_number, &r.effective_viscosity};
  cols.push_back({"all/shear_stress", "Pa", "contact shear stress sigma_xz across the plane",
                  a.shear_stress.mean});
  cols.push_back({"all/shear_stress_error", "Pa", "blocking standard error", a.shear_stress.error});
  for (std::size_t q = 0; q < names.size(); ++q) {
    cols.push_back({std::string("all/") + names[q].first, names[q].second, "", *values[q]});
    cols.push_back({std::string("all/") + names[q].first + "_error", names[q].second,
                    "spread over the blocks", a.rheology_error[q].error});
  }
  cols.push_back({"all/effective_viscosity_over_eta", "-", "eta_eff / eta",
                  ratio(r.effective_viscosity, a.constants.viscosity)});
  if (a.large >= 0) {
    cols.push_back(
        {"concentration_large_start", "-", "C_l at the first snapshot", a.concentration_start});
    cols.push_back({"concentration_large_tail", "-", "<C_l> over the last part of the window",
                    a.concentration_tail.mean});
    cols.push_back({"concentration_large_tail_error", "-", "blocking standard error",
                    a.concentration_tail.error});
  }
  return cols;
}

std::string csv(const std::vector<Column>& cols) {
  std::string out;
  for (std::size_t c = 0; c < cols.size(); ++c)
    out += (c ? "," : "") + cols[c].name + (cols[c].unit == "-" ? "" : " [" + cols[c].unit + "]");
  out += "\n";
  const std::size_t rows = cols.empty() ? 0 : cols[0].values.size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c)
      out += fmt::format("{}{:.17g}", c ? "," : "", cols[c].values[r]);
    out += "\n";
  }
  return out;
}

void put(h5::File& f, const std::string& name, const std::vector<double>& v, std::size_t columns,
         const std::string& unit, const std::string& doc) {
  f.write(name, v, columns, unit);
  if (!doc.empty()) f.attribute(name, "doc", doc);
}

}  // namespace

std::vector<std::string> write_analysis(const BedAnalysis& a, const AnalysisOptions& o,
                                        const std::string& folder, const std::string& run) {
  fs::create_directories(folder);
  auto path = [&](const char* name) { return (fs::path(folder) / name).string(); };
  std::vector<std::string> written;
  const std::vector<Column> profiles = profile_columns(a);
  const std::size_t nb = static_cast<std::size_t>(a.bins.count);
  {
    h5::AtomicFile af(path("analysis.h5"));
    h5::File& f = af.file();
    for (const Column& c : profiles) put(f, "profiles/" + c.name, c.values, 1, c.unit, c.doc);
    for (const Scalar& s : a.scalars) {
      put(f, "scalars/" + s.name, {s.value}, 1, s.unit, s.doc);
      put(f, "scalars/" + s.name + "_error", {s.error}, 1, s.unit, "error bar (see summary.md)");
    }
    put(f, "maps/time", a.times, 1, "s", "snapshot times of the space-time diagrams");
    for (const GroupResult& g : a.groups)
      put(f, "maps/coordination/" + g.name, g.coordination_map, nb, "-",
          "Z(z, t): rows are snapshots, columns z bins");
    if (a.large >= 0) {
      put(f, "maps/concentration_large", a.concentration_map, nb, "-", "C_l(z, t)");
      put(f, "maps/contact_z_large_over_all", a.contact_z_ratio_map, nb, "-",
          "F_cl,z / F_c,z: mean vertical contact force of the large grains over all grains'");
      put(f, "segregation/time", a.times, 1, "s", "");
      put(f, "segregation/alpha", a.alpha, 1, "-", "degree of segregation (Jing et al.)");
      put(f, "segregation/z_large", a.z_large, 1, "m", "centre-of-volume height, large grains");
      put(f, "segregation/z_small", a.z_small, 1, "m", "centre-of-volume height, small grains");
      const ExponentialFit& x = a.alpha_fit;
      put(f, "segregation/fit_amplitude", {x.ok ? x.amplitude : std::nan("")}, 1, "-",
          "A of alpha = A (1 - exp(-(t - t0)/tau))");
      put(f, "segregation/fit_amplitude_error", {x.amplitude_error}, 1, "-", "");
      put(f, "segregation/fit_time_constant", {x.ok ? x.time_constant : std::nan("")}, 1, "s",
          "tau");
      put(f, "segregation/fit_time_constant_error", {x.time_constant_error}, 1, "s", "");
      put(f, "segregation/initial_slope", {x.initial_slope}, 1, "1/s",
          "s of alpha = s (t - t0), least squares: what a window short against tau measures");
      f.write("tracked/all_ids", a.track_ids);
      put(f, "tracked/time", a.times, 1, "s", "");
      const std::size_t n = a.track_ids.size();
      if (n > 0) {
        put(f, "tracked/all_z", a.track_z, n, "m", "z of every large grain: [snapshot][grain]");
        put(f, "tracked/all_contacts", a.track_contacts, n, "-", "N of every large grain");
      }
      put(f, "contact_angles/angle", a.angle_centres, 1, "deg",
          "bin centres; 0 downstream (+x), 90 up (+z)");
      for (const Layer& l : a.layers) {
        double sum = 0;
        for (double v : l.angle_counts) sum += v;
        std::vector<double> freq;
        for (double v : l.angle_counts) freq.push_back(sum > 0 ? v / sum : 0.0);
        put(f, "contact_angles/" + l.name, freq, 1, "-", "frequency of contacts per angle bin");
        put(f, "contact_angles/" + l.name + "_counts", l.angle_counts, 1, "-", "");
        put(f, "layers/" + l.name, {l.z0, l.z1}, 1, "m", "bottom and top of the layer");
        std::vector<std::int64_t> ids;
        for (std::size_t col : l.tracked) ids.push_back(a.track_ids[col]);
        f.write("tracked/" + l.name + "/id", ids);
        std::vector<double> z, nc;
        for (std::size_t t = 0; t < a.times.size(); ++t)
          for (std::size_t col : l.tracked) {
            z.push_back(a.track_z[t * n + col]);
            nc.push_back(a.track_contacts[t * n + col]);
          }
        if (!ids.empty()) {
          put(f, "tracked/" + l.name + "/z", z, ids.size(), "m", "[snapshot][grain]");
          put(f, "tracked/" + l.name + "/contacts", nc, ids.size(), "-", "[snapshot][grain]");
        }
      }
    }
    f.attribute("/", "run", run);
    f.attribute("/", "bin_width", o.bin_width * a.constants.diameter);
    af.commit();
    written.push_back(path("analysis.h5"));
  }
  write_atomically(path("profiles.csv"), csv(profiles));
  written.push_back(path("profiles.csv"));
  std::string scalars = "name,value,error,unit,doc\n";
  for (const Scalar& s : a.scalars)
    scalars +=
        fmt::format("{},{:.17g},{:.17g},{},\"{}\"\n", s.name, s.value, s.error, s.unit, s.doc);
  write_atomically(path("scalars.csv"), scalars);
  written.push_back(path("scalars.csv"));
  if (a.large >= 0) {
    write_atomically(path("segregation.csv"), csv({{"time", "s", "", a.times},
                                                   {"alpha", "-", "", a.alpha},
                                                   {"z_large", "m", "", a.z_large},
                                                   {"z_small", "m", "", a.z_small}}));
    written.push_back(path("segregation.csv"));
    std::vector<Column> tracked{{"time", "s", "", a.times}};
    const std::size_t n = a.track_ids.size();
    for (const Layer& l : a.layers)
      for (std::size_t col : l.tracked) {
        Column z{fmt::format("{}/{}/z", l.name, a.track_ids[col]), "m", "", {}};
        Column nc{fmt::format("{}/{}/contacts", l.name, a.track_ids[col]), "-", "", {}};
        for (std::size_t t = 0; t < a.times.size(); ++t) {
          z.values.push_back(a.track_z[t * n + col]);
          nc.values.push_back(a.track_contacts[t * n + col]);
        }
        tracked.push_back(std::move(z));
        tracked.push_back(std::move(nc));
      }
    write_atomically(path("tracked.csv"), csv(tracked));
    written.push_back(path("tracked.csv"));
    std::vector<Column> angles{{"angle", "deg", "", a.angle_centres}};
    for (const Layer& l : a.layers) angles.push_back({l.name, "-", "", l.angle_counts});
    write_atomically(path("contact_angles.csv"), csv(angles));
    written.push_back(path("contact_angles.csv"));
  }
  write_atomically(path("summary.md"), summary_markdown(a, o, run));
  written.push_back(path("summary.md"));
  return written;
}

}  // namespace bedshear::analysis
