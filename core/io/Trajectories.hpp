#pragma once
// The trajectories of chosen grains as an observer of the time loop: every `every` fluid steps a
// row of time, step and, per chosen grain, position, velocity, omega and applied force, written
// to <folder>/trajectories.h5 (through a temporary renamed into place) at every snapshot time and
// at the end:
//   trajectories/id        n      grain ids, in column order
//   trajectories/time      T      s
//   trajectories/step      T      DEM steps
//   trajectories/position  T x 3n m      (row t, columns 3 c .. 3 c + 2: grain c)
//   trajectories/velocity, omega, force  T x 3n  m/s, rad/s, N
// Rows are held in memory until written. A restarted run keeps the file's rows before its
// start time and its grains (the file is the record), so it continues the same file.
#include <cstdint>
#include <string>
#include <vector>

#include "io/OutputSettings.hpp"
#include "sim/Simulation.hpp"

namespace bedshear {

class TrajectoryOutput final : public Observer {
 public:
  // Chooses the grains (ids and region at the current state). Throws InputError naming the
  // [trajectories] key when an id is not in the scene or nothing is chosen.
  TrajectoryOutput(const TrajectorySettings& settings, std::string folder, double flush_interval,
                   const System& sys, const std::string& where);

  void start(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void observe(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void finish(const System&, const std::vector<std::unique_ptr<Effect>>&) override;

  const std::vector<std::int64_t>& ids() const { return ids_; }

 private:
  void sample(const System&, bool always = false);
  void write() const;
  std::string path() const;

  std::string folder_;
  long long every_;
  double flush_interval_, next_flush_ = 0;
  std::vector<std::int64_t> ids_;
  std::vector<std::size_t> index_;  // where each id was at the last sample
  std::vector<double> time_, step_;
  std::vector<double> position_, velocity_, omega_, force_;  // rows of 3n
};

}  // namespace bedshear
