#pragma once
// Effect `void_fraction`: the liquid's volume fraction alpha from the grains, with a chosen
// kernel (CFDEM's `divided`, a Gaussian, or the centre cell), kept at or above alpha_min by
// moving (never dropping) solid volume. It also makes every other coupling term sample and spread
// with the same kernel. Writes fluid->alpha and alpha_prev in grains_to_cells.
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class VoidFraction final : public Effect {
 public:
  static SectionSchema schema();
  VoidFraction(const Params& p, System& sys);
  std::string_view name() const override { return "void_fraction"; }
  bool liquid_side() const override { return true; }
  void grains_to_cells(System& sys) override;
  // Refuses the divided kernel for moving grains in cells where one satellite crossing a face
  // changes alpha by more than 0.1 (the liquid answers with jets).
  std::vector<std::string> advice(const System& sys) const override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

 private:
  bool divided_ = false;
  long long written_step_ = -1;   // DEM step of the alpha last written
  std::vector<double> restored_;  // alpha of the last fluid step, after a restart
  std::vector<double> last_alpha_;
  double min_alpha_ = 1;
  double solid_error_ = 0;  // |sum (1 - alpha) dV - sum V_p| / sum V_p
};

}  // namespace bedshear
