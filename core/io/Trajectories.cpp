#include "io/Trajectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "common/Error.hpp"
#include "io/Hdf5.hpp"

namespace bedshear {

namespace fs = std::filesystem;

TrajectoryOutput::TrajectoryOutput(const TrajectorySettings& settings, std::string folder,
                                   double flush_interval, const System& sys,
                                   const std::string& where)
    : folder_(std::move(folder)), every_(settings.every), flush_interval_(flush_interval) {
  const GrainSet& g = sys.grains;
  for (std::int64_t id : settings.ids) {
    if (std::find(g.id.begin(), g.id.end(), id) == g.id.end())
      throw InputError(where + " key 'ids'", fmt::format("no grain has id {}", id),
                       fmt::format("give ids of the scene's grains, 0 .. {}", g.size() - 1));
    if (std::find(ids_.begin(), ids_.end(), id) == ids_.end()) ids_.push_back(id);
  }
  if (settings.region)
    for (std::size_t i = 0; i < g.size(); ++i) {
      const Vec3& x = g.position[i];
      const bool inside = x.x >= settings.lo.x && x.x <= settings.hi.x && x.y >= settings.lo.y &&
                          x.y <= settings.hi.y && x.z >= settings.lo.z && x.z <= settings.hi.z;
      if (inside && std::find(ids_.begin(), ids_.end(), g.id[i]) == ids_.end())
        ids_.push_back(g.id[i]);
    }
  if (ids_.empty())
    throw InputError(where + " key 'region_lo'", "no grain lies in the region",
                     "choose a region that holds grains, or give ids");
}

std::string TrajectoryOutput::path() const {
  return (fs::path(folder_) / "trajectories.h5").string();
}

void TrajectoryOutput::start(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  // A restart continues the file: its grains, and its rows before this state's time (the row
  // at this time is sampled again from the restored state, to the same bits).
  if (fs::exists(path())) {
    const h5::File f = h5::File::open(path());
    const auto ids = f.read_int("trajectories/id");
    const auto time = f.read_real("trajectories/time");
    std::size_t keep = 0;
    while (keep < time.size() && time[keep] < sys.clock.time - 0.5 * sys.clock.dt) ++keep;
    if (keep > 0) {
      ids_ = ids;
      const std::size_t w = 3 * ids_.size();
      auto rows = [&](const char* name, std::vector<double>& v, std::size_t width) {
        v = f.read_real(std::string("trajectories/") + name);
        v.resize(keep * width);
      };
      rows("time", time_, 1);
      rows("step", step_, 1);
      rows("position", position_, w);
      rows("velocity", velocity_, w);
      rows("omega", omega_, w);
      rows("force", force_, w);
    }
  }
  next_flush_ = flush_interval_ > 0 ? sys.clock.time + flush_interval_
                                    : std::numeric_limits<double>::infinity();
  sample(sys);
}

void TrajectoryOutput::observe(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  sample(sys);
  if (sys.clock.time + 0.5 * sys.clock.dt >= next_flush_) {
    write();
    next_flush_ += flush_interval_;
  }
}

void TrajectoryOutput::finish(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  sample(sys, true);  // the final state is recorded whatever `every` says
  write();
}

void TrajectoryOutput::sample(const System& sys, bool always) {
  const long long fluid_step = sys.clock.step / sys.clock.coupling_interval;
  if (fluid_step % every_ != 0 && !always) return;
  if (!time_.empty() && time_.back() == sys.clock.time) return;
  const GrainSet& g = sys.grains;
  index_.resize(ids_.size(), 0);
  // The grains are reordered during a run (Simulation::set_grain_order): a grain no longer
  // where it was is looked up by id, in a table built once for all of them.
  std::unordered_map<std::int64_t, std::size_t> where;
  for (std::size_t c = 0; c < ids_.size(); ++c) {
    std::size_t& i = index_[c];
    if (i >= g.size() || g.id[i] != ids_[c]) {
      if (where.empty())
        for (std::size_t k = 0; k < g.size(); ++k) where.emplace(g.id[k], k);
      const auto it = where.find(ids_[c]);
      i = it == where.end() ? g.size() : it->second;
    }
    if (i >= g.size())
      throw Error(fmt::format("trajectories: grain {} is no longer in the run", ids_[c]));
    for (int a = 0; a < 3; ++a) {
      position_.push_back(g.position[i][a]);
      velocity_.push_back(g.velocity[i][a]);
      omega_.push_back(g.omega[i][a]);
      force_.push_back(g.force[i][a]);
    }
  }
  time_.push_back(sys.clock.time);
  step_.push_back(static_cast<double>(sys.clock.step));
}

void TrajectoryOutput::write() const {
  h5::AtomicFile af(path());
  h5::File& f = af.file();
  const std::size_t w = 3 * ids_.size();
  f.write("trajectories/id", ids_);
  f.write("trajectories/time", time_, 1, "s");
  f.write("trajectories/step", step_);
  f.write("trajectories/position", position_, w, "m");
  f.write("trajectories/velocity", velocity_, w, "m/s");
  f.write("trajectories/omega", omega_, w, "rad/s");
  f.write("trajectories/force", force_, w, "N");
  f.attribute("trajectories", "layout",
              std::string("one row per sample; columns 3 c, 3 c + 1, 3 c + 2: x, y, z of the "
                          "grain trajectories/id[c]"));
  af.commit();
}

}  // namespace bedshear
