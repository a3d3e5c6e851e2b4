#pragma once
// The output of a run, as an observer of the time loop:
//   <folder>/snapshots/NNNNNN.h5  one complete file per snapshot (grains, contacts, fluid)
//   <folder>/run.xmf              XDMF sidecar over all snapshots, for ParaView
//   <folder>/timeseries.h5        one dataset per probe, one row per sample
//   <folder>/checkpoint.h5        the latest checkpoint (see Checkpoint.hpp)
// Every file is written to a temporary name and renamed into place, so a run killed at any
// moment leaves every file written before it complete and readable.
#include <map>
#include <string>
#include <vector>

#include "io/Checkpoint.hpp"
#include "io/Hdf5.hpp"
#include "io/OutputSettings.hpp"
#include "sim/Simulation.hpp"

namespace bedshear {

class RunOutput final : public Observer {
 public:
  RunOutput(OutputSettings settings, SceneRecord scene, const Simulation& sim);

  void start(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void observe(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void finish(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  bool wants_grain_forces(const System&) const override;

  int snapshots_written() const { return static_cast<int>(snapshot_times_.size()); }

 private:
  void resume_files(double t, double eps);
  void write_snapshot(const System&, const std::vector<std::unique_ptr<Effect>>&);
  void write_grain_forces(h5::File& f, std::size_t grains, const Permutation& by_id) const;
  void sample(const System&, const std::vector<std::unique_ptr<Effect>>&);
  void write_timeseries() const;
  void write_xdmf(const System&) const;

  OutputSettings settings_;
  SceneRecord scene_;
  const Simulation& sim_;
  double next_snapshot_ = 0, next_sample_ = 0, next_checkpoint_ = 0;
  double last_snapshot_time_ = -1;
  long long last_snapshot_step_ = -1;
  std::vector<double> snapshot_times_;
  std::vector<std::size_t> snapshot_grains_;
  std::vector<int> snapshot_index_;
  int next_index_ = 0;
  std::map<std::string, std::vector<double>> series_;  // "time" plus every probe
};

// Creates the folder and checks that it can be written, before any simulation work.
// Throws InputError naming the key output.folder.
void prepare_output_folder(const std::string& folder, const std::string& where);

}  // namespace bedshear
