#include "probes/Momentum.hpp"

namespace bedshear {

SectionSchema Momentum::schema() {
  return {"momentum",
          "Time series of the total momentum of the grains (momentum/grains_x|y|z, kg m/s) and, "
          "with the fluid, of the liquid (momentum/liquid_x|y|z).",
          {},
          {}};
}

void Momentum::probe(const System& sys, std::map<std::string, double>& out) const {
  const char* xyz[3] = {"x", "y", "z"};
  const Vec3 p = sys.grains.momentum();
  for (int a = 0; a < 3; ++a) out[std::string("momentum/grains_") + xyz[a]] = p[a];
  if (!sys.fluid) return;
  const FluidField& f = *sys.fluid;
  const Grid& g = f.grid;
  Vec3 q;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j, k);
        q += (f.density * f.alpha[c] * g.volume(k)) * f.u[c];
      }
  for (int a = 0; a < 3; ++a) out[std::string("momentum/liquid_") + xyz[a]] = q[a];
}

}  // namespace bedshear
