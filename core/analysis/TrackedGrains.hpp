#pragma once
// The height z(t) and the number of grain-grain contacts N(t) of every grain of one species
// (the large grains), one value each per snapshot: bounded by grains x snapshots, not by the
// run's size on disk. After the pass, grains are chosen by their starting layer: in each layer
// the `count` grains that rose most over the window (the paper follows large grains that moved
// up), ties broken by id.
#include <cstdint>
#include <vector>

#include "analysis/ContactEnds.hpp"
#include "io/Snapshot.hpp"

namespace bedshear::analysis {

class TrackedGrains {
 public:
  explicit TrackedGrains(int species) : species_(species) {}
  // The first call fixes the grains (those of the species in that snapshot).
  void add(const Snapshot& s, const ContactEnds& ends);

  const std::vector<std::int64_t>& ids() const { return ids_; }
  const std::vector<double>& times() const { return times_; }
  // Row t of grain c: z[t * grains + c] (NaN where the grain is missing).
  const std::vector<double>& heights() const { return z_; }
  const std::vector<double>& contacts() const { return n_; }
  std::size_t grains() const { return ids_.size(); }

  // Columns of the grains starting in [z0, z1) that rose most, at most `count`.
  std::vector<std::size_t> choose(double z0, double z1, int count) const;

 private:
  int species_;
  std::vector<std::int64_t> ids_;
  std::vector<double> times_, z_, n_;
};

}  // namespace bedshear::analysis
