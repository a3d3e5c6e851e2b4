#include "io/RunOutput.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/Error.hpp"
#include "io/AtomicWrite.hpp"
#include "io/Checkpoint.hpp"
#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"
#include "io/Xdmf.hpp"

namespace bedshear {

namespace fs = std::filesystem;

namespace {

// The liquid's grid: cell edges per axis (z possibly stretched) and the cell numbering.
void write_grid(h5::File& f, const Grid& g) {
  std::vector<double> x(g.nx + 1), y(g.ny + 1);
  for (int i = 0; i <= g.nx; ++i) x[i] = g.lo.x + i * g.dx();
  for (int j = 0; j <= g.ny; ++j) y[j] = g.lo.y + j * g.dy();
  f.write("fluid/grid/x", x, 1, "m");
  f.write("fluid/grid/y", y, 1, "m");
  f.write("fluid/grid/z", g.zf, 1, "m");
  f.attribute("fluid", "nx", static_cast<long long>(g.nx));
  f.attribute("fluid", "ny", static_cast<long long>(g.ny));
  f.attribute("fluid", "nz", static_cast<long long>(g.nz));
  f.attribute("fluid", "layout",
              std::string("cell-centred fields, one row per cell, cell (i, j, k) in row "
                          "i + nx (j + ny k): x fastest, then y, then z"));
}

}  // namespace

void prepare_output_folder(const std::string& folder, const std::string& where) {
  std::error_code ec;
  fs::create_directories(fs::path(folder) / "snapshots", ec);
  const fs::path probe = fs::path(folder) / ".write-test";
  std::ofstream test(probe);
  if (ec || !test)
    throw InputError(
        where,
        "cannot write to output folder '" + folder + "'" + (ec ? " (" + ec.message() + ")" : ""),
        "choose a writable folder with [output] folder = \"...\" or fix its permissions");
  test.close();
  fs::remove(probe, ec);
}

RunOutput::RunOutput(OutputSettings settings, SceneRecord scene, const Simulation& sim)
    : settings_(std::move(settings)), scene_(std::move(scene)), sim_(sim) {}

namespace {

// The first time of the schedule 0, I, 2I, ... (summed as observe() sums it, so that a
// restarted run meets the same times as a straight one) that is not before t.
double first_due(double t, double interval, double eps) {
  if (!(interval > 0)) return t <= eps ? 0.0 : std::numeric_limits<double>::infinity();
  if (t / interval > 1e7) return t;  // a schedule this dense is due at every step anyway
  double next = 0;
  while (next + eps < t) next += interval;
  return next;
}

}  // namespace

void RunOutput::start(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) {
  prepare_output_folder(settings_.folder, "[output] key 'folder'");
  const double t = sys.clock.time;
  const double eps = 0.5 * sys.clock.dt;
  try {
    resume_files(t, eps);
  } catch (const IoError& e) {
    throw InputError(settings_.folder, e.what(),
                     "remove the damaged file, or restart into another --output folder");
  }
  // What observe() would do at t, but what a restarted run finds already written stays.
  const double snap = settings_.snapshot_interval, every = settings_.timeseries_interval;
  next_sample_ = every > 0 ? first_due(t, every, eps) : t;
  if (t + eps >= next_sample_) {
    if (series_.empty() || series_.at("time").back() + eps < t) sample(sys, effects);
    next_sample_ = every > 0 ? next_sample_ + every : t;
  }
  next_snapshot_ = first_due(t, snap, eps);
  if (t + eps >= next_snapshot_) {
    if (snapshot_times_.empty() || snapshot_times_.back() + eps < t) {
      write_snapshot(sys, effects);
      write_timeseries();
    } else {
      last_snapshot_step_ = sys.clock.step;
    }
    next_snapshot_ = snap > 0 ? next_snapshot_ + snap : std::numeric_limits<double>::infinity();
  }
  next_checkpoint_ = settings_.checkpoint_interval > 0
                         ? first_due(t + 2 * eps, settings_.checkpoint_interval, eps)
                         : std::numeric_limits<double>::infinity();
}

void RunOutput::resume_files(double t, double eps) {
  // A restarted run keeps the snapshots and time-series rows up to its time and continues
  // their numbering; those after it (written by the run before it was stopped) go.
  for (const auto& file : list_snapshots(settings_.folder)) {
    double time = 0;
    std::size_t grains = 0;
    {
      const h5::File f = h5::File::open(file);
      time = f.attribute_real("/", "time");
      grains = f.read_real("grains/radius", 1).size();
    }
    if (time > t + eps) {
      fs::remove(file);
      continue;
    }
    const int index = std::stoi(fs::path(file).stem().string());
    snapshot_times_.push_back(time);
    snapshot_grains_.push_back(grains);
    snapshot_index_.push_back(index);
    next_index_ = std::max(next_index_, index + 1);
  }
  const fs::path ts = fs::path(settings_.folder) / "timeseries.h5";
  if (snapshot_times_.empty() || !fs::exists(ts)) return;
  const h5::File f = h5::File::open(ts.string());
  const std::vector<double> time = f.read_real("timeseries/time", 1);
  std::size_t keep = 0;
  while (keep < time.size() && time[keep] <= t + eps) ++keep;
  auto read_group = [&](const std::string& group, auto&& self) -> void {
    for (const auto& child : f.children(group.empty() ? "timeseries" : "timeseries/" + group)) {
      const std::string name = group.empty() ? child : group + "/" + child;
      if (f.is_group("timeseries/" + name)) {
        self(name, self);
        continue;
      }
      std::vector<double> col = f.read_real("timeseries/" + name, 1);
      if (col.size() != time.size())
        throw IoError(
            fmt::format("HDF5 file '{}': dataset timeseries/{} has {} rows, "
                        "timeseries/time {}",
                        ts.string(), name, col.size(), time.size()));
      col.resize(keep);
      series_[name] = std::move(col);
    }
  };
  read_group("", read_group);
}

void RunOutput::observe(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) {
  const double t = sys.clock.time;
  const double eps = 0.5 * sys.clock.dt;
  if (t + eps >= next_sample_) {
    sample(sys, effects);
    next_sample_ =
        settings_.timeseries_interval > 0 ? next_sample_ + settings_.timeseries_interval : t;
  }
  if (t + eps >= next_snapshot_) {
    write_snapshot(sys, effects);
    next_snapshot_ = settings_.snapshot_interval > 0 ? next_snapshot_ + settings_.snapshot_interval
                                                     : std::numeric_limits<double>::infinity();
    write_timeseries();
  }
  if (t + eps >= next_checkpoint_) {
    write_checkpoint((fs::path(settings_.folder) / "checkpoint.h5").string(), sim_, scene_);
    next_checkpoint_ += settings_.checkpoint_interval;
  }
}

bool RunOutput::wants_grain_forces(const System& sys) const {
  // The next fluid step ends at or after the next snapshot or checkpoint, which read the
  // records and the contacts' forces (the time loop records the last step of a run itself).
  const double end = sys.clock.time + sys.clock.fluid_dt() + 0.5 * sys.clock.dt;
  return end >= next_snapshot_ || end >= next_checkpoint_;
}

void RunOutput::finish(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) {
  if (sys.clock.step != last_snapshot_step_) write_snapshot(sys, effects);
  if (series_.empty() || series_.at("time").back() != sys.clock.time) sample(sys, effects);
  write_timeseries();
  write_checkpoint((fs::path(settings_.folder) / "checkpoint.h5").string(), sim_, scene_);
}

void RunOutput::sample(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) {
  std::map<std::string, double> row;
  row["time"] = sys.clock.time;
  row["step"] = static_cast<double>(sys.clock.step);
  row["grains/kinetic_energy"] = sys.grains.kinetic_energy();
  for (const auto& e : effects) e->probe(sys, row);
  const std::size_t n = series_.empty() ? 0 : series_.at("time").size();
  for (const auto& [k, v] : row) {
    auto& col = series_[k];
    col.resize(n, std::nan(""));  // a probe that appears late is NaN before
    col.push_back(v);
  }
  for (auto& [k, col] : series_) col.resize(n + 1, std::nan(""));
}

void RunOutput::write_snapshot(const System& sys,
                               const std::vector<std::unique_ptr<Effect>>& effects) {
  const int index = next_index_++;
  const fs::path path = fs::path(settings_.folder) / "snapshots" / fmt::format("{:06d}.h5", index);
  h5::AtomicFile af(path.string());
  h5::File& f = af.file();
  const GrainSet& g = sys.grains;
  // Rows by id: the grains' storage order (kept spatial, see Simulation::set_grain_order) changes
  // during a run, a snapshot's rows do not.
  const Permutation by_id = id_order(g.id);
  auto rows = [&](const auto& v) {
    auto out = v;
    permute(out, by_id);
    return out;
  };
  f.write("grains/id", rows(g.id));
  f.write("grains/position", rows(g.position), "m");
  f.write("grains/velocity", rows(g.velocity), "m/s");
  f.write("grains/omega", rows(g.omega), "rad/s");
  f.write("grains/radius", rows(g.radius), 1, "m");
  f.write("grains/species", rows(g.species));
  f.write("grains/force", rows(g.force), "N");
  write_grain_forces(f, g.size(), by_id);
  std::vector<Dataset> extra;
  for (const auto& e : effects) e->publish(sys, extra);
  for (const auto& d : extra) {
    f.write(d.name, d.data, d.shape.size() > 1 ? d.shape[1] : 1, d.unit);
    if (!d.doc.empty()) f.attribute(d.name, "doc", d.doc);
  }
  std::vector<std::string> species;
  for (const auto& s : sys.species) species.push_back(s.name);
  f.write_strings("species", species);
  f.write("box/lo", std::vector<double>{sys.domain.lo.x, sys.domain.lo.y, sys.domain.lo.z}, 1, "m");
  f.write("box/hi", std::vector<double>{sys.domain.hi.x, sys.domain.hi.y, sys.domain.hi.z}, 1, "m");
  if (sys.fluid) write_grid(f, sys.fluid->grid);
  f.attribute("/", "time", sys.clock.time);
  f.attribute("/", "step", sys.clock.step);
  af.commit();
  last_snapshot_time_ = sys.clock.time;
  last_snapshot_step_ = sys.clock.step;
  snapshot_times_.push_back(sys.clock.time);
  snapshot_grains_.push_back(g.size());
  snapshot_index_.push_back(index);
  write_xdmf(sys);
}

// Each effect's recorded force, and the sums F_c (contact) and F_fp (fluid) of their groups.
void RunOutput::write_grain_forces(h5::File& f, std::size_t grains,
                                   const Permutation& by_id) const {
  struct Sum {
    std::string name, doc;
    std::vector<Vec3> force;
  };
  std::vector<Sum> sums{{"contact", "F_c: every contact force (grains and walls)", {}},
                        {"fluid", "F_fp: every force of the liquid on the grain", {}}};
  for (const auto& r : sim_.grain_forces()) {
    if (r.force.size() != grains) continue;  // recorded before grains were added
    const std::string name = "grains/" + r.what.name;
    std::vector<Vec3> force = r.force;
    permute(force, by_id);
    f.write(name, force, "N");
    f.attribute(name, "doc", r.what.doc);
    for (Sum& s : sums) {
      if (s.name != r.what.group) continue;
      s.force.resize(grains);
      for (std::size_t i = 0; i < grains; ++i) s.force[i] += force[i];
    }
  }
  for (const Sum& s : sums) {
    if (s.force.empty()) continue;
    const std::string name = "grains/force_" + s.name;
    f.write(name, s.force, "N");
    f.attribute(name, "doc", s.doc);
  }
}

void RunOutput::write_timeseries() const {
  if (series_.empty()) return;
  h5::AtomicFile af((fs::path(settings_.folder) / "timeseries.h5").string());
  for (const auto& [k, col] : series_) af.file().write("timeseries/" + k, col);
  af.commit();
}

void RunOutput::write_xdmf(const System& sys) const {
  std::vector<XdmfSnapshot> list;
  for (std::size_t s = 0; s < snapshot_times_.size(); ++s)
    list.push_back({snapshot_times_[s], snapshot_index_[s], snapshot_grains_[s]});
  write_xdmf_file((fs::path(settings_.folder) / "run.xmf").string(), list,
                  sys.fluid ? &sys.fluid->grid : nullptr);
}

}  // namespace bedshear
