#pragma once
// The beds of the LIGGGHTS peer decks (bench/dem/liggghts) as bedshear runs: grains read from a
// LIGGGHTS text dump (id type radius x y z vx vy vz [omegax omegay omegaz]), the same box
// (x periodic, walls y = 0, y = Ly, z = 0 and a fixed top wall at z = 0.04 m), glass with
// e = 0.051 and mu = 0.6, Hertz-Mindlin with the force kept (LIGGGHTS's default), half-space
// walls, gravity, dt = 1e-6 s.
// TopDrag is the decks' "sheared" stand-in for the liquid (bench only, not a scene effect):
// F_x = 3 pi mu d (U - v_x) on grains whose centre is above z_c.
#include <string>

#include "sim/Simulation.hpp"

namespace bedshear::bench {

// Grains are stored in cell order (z, y, x) of one large diameter, as LIGGGHTS sorts its atoms,
// so that neighbours are near in memory.
System bed_from_dump(const std::string& file, double Lx, double Ly, double dt);

class TopDrag final : public Effect {
 public:
  TopDrag(double z_c, double mu, double U) : zc_(z_c), mu_(mu), u_(U) {}
  std::string_view name() const override { return "top_drag"; }
  void add_grain_forces(System& sys) override;

 private:
  double zc_, mu_, u_;
};

struct PeerRun {
  bool shear = false;
  double z_c = 0.0222, mu = 0.1, U = 0.1;  // the decks' values
  double skin = 2e-4;
};
Simulation peer_simulation(System sys, const PeerRun& run);

}  // namespace bedshear::bench
