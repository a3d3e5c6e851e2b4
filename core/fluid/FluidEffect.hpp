#pragma once
// The effect `fluid`: owns the liquid. Builds sys.fluid on a box grid of the domain (a scene
// without it allocates no grid) and advances it with VansSolver at every coupling step, reading
// alpha, alpha_prev, beta, beta_up and explicit_force that the coupling effects wrote.
// Viscous term: the paper's model A, alpha div(tau) (Eq. 7), not CFDEM's div(alpha tau).
#include <memory>

#include "common/Params.hpp"
#include "fluid/SolverFailure.hpp"
#include "fluid/VansSolver.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class FluidEffect final : public Effect {
 public:
  static SectionSchema schema();
  FluidEffect(const Params& p, System& sys);
  std::string_view name() const override { return "fluid"; }
  bool liquid_side() const override { return true; }
  void setup(System& sys) override;
  void advance_fluid(System& sys, double dt) override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void publish(const System& sys, std::vector<Dataset>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  VansSolver& solver() { return *solver_; }

 private:
  std::unique_ptr<VansSolver> solver_;
  FluidSettingsNames names_;  // for the message of a solver failure
  double max_residual_run_ = 0;
};

}  // namespace bedshear
