#pragma once
// A stand-in for the fluid solver that honours the FluidField contract exactly and nothing else:
// each cell's liquid is advanced on its own (no transport, no viscosity), with the drag implicit,
//   rho (alpha u' - alpha_prev u) / dt = -(beta u' - beta_up) + explicit_force + alpha (rho g -
//   grad p),
// and a prescribed pressure gradient (hydrostatic by default). Its momentum sum rho alpha u dV
// therefore changes only by the exchange terms, which is what the coupling tests check.
#include "common/Params.hpp"
#include "fluid/FluidEffect.hpp"
#include "sim/Effect.hpp"

namespace bedshear::test {

class MockLiquid final : public Effect {
 public:
  MockLiquid(System& sys, const Grid& grid, bool hydrostatic = true) : hydrostatic_(hydrostatic) {
    sys.fluid = std::make_unique<FluidField>();
    const Params liquid = Params::defaults(FluidEffect::schema());  // the scene's default liquid
    sys.fluid->density = liquid.real("density");
    sys.fluid->viscosity = liquid.real("viscosity");
    sys.fluid->grid = grid;
    sys.fluid->allocate();
  }
  std::string_view name() const override { return "mock_liquid"; }
  void setup(System& sys) override {
    FluidField& f = *sys.fluid;
    f.gravity = sys.gravity;
    if (hydrostatic_)
      for (auto& g : f.grad_p) g = f.density * f.gravity;
  }
  void advance_fluid(System& sys, double dt) override {
    FluidField& f = *sys.fluid;
    for (std::size_t c = 0; c < f.grid.cells(); ++c) {
      const Vec3 body = f.alpha[c] * (f.density * f.gravity - f.grad_p[c]);
      const Vec3 rhs =
          (f.density * f.alpha_prev[c]) * f.u[c] + dt * (f.beta_up[c] + f.explicit_force[c] + body);
      const Vec3 u = rhs / (f.density * f.alpha[c] + dt * f.beta[c]);
      f.dudt[c] = (u - f.u[c]) / dt;
      f.u[c] = u;
      f.u_exchange[c] = u;  // backward Euler: the drag acted on the new velocity
    }
  }
  // Liquid momentum, kg m/s.
  static Vec3 momentum(const FluidField& f) {
    Vec3 p;
    for (int k = 0; k < f.grid.nz; ++k)
      for (int j = 0; j < f.grid.ny; ++j)
        for (int i = 0; i < f.grid.nx; ++i) {
          const std::size_t c = f.grid.index(i, j, k);
          p += (f.density * f.alpha[c] * f.grid.volume(k)) * f.u[c];
        }
    return p;
  }

 private:
  bool hydrostatic_;
};

}  // namespace bedshear::test
