#pragma once
// Probe `flow_rate`: the liquid's volume flow rate through planes x = const, Q = sum over the
// plane's cells of alpha u_x dy dz (the superficial flow), u_x interpolated linearly in x
// between the cell centres on either side (periodic in x). Plane Couette flow: Q / W = U H / 2.
#include <vector>

#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class FlowRate final : public Effect {
 public:
  static SectionSchema schema();
  FlowRate(const Params& p, System& sys);
  std::string_view name() const override { return "flow_rate"; }
  void probe(const System& sys, std::map<std::string, double>& out) const override;

  static double through(const FluidField& f, double x);  // m^3/s

 private:
  std::vector<double> x_;
};

}  // namespace bedshear
