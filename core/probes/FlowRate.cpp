#include "probes/FlowRate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

SectionSchema FlowRate::schema() {
  return {"flow_rate",
          "Time series of the liquid's volume flow rate (alpha u_x over the plane) through "
          "planes x = const (flow_rate/<k>, m^3/s, k the plane's place in x).",
          {real_list("x", "m", "positions of the planes along x").def(std::vector<double>{})},
          {"fluid"}};
}

FlowRate::FlowRate(const Params& p, System& sys) : x_(p.real_list("x")) {
  if (x_.empty()) throw InputError("flow_rate.x", "no plane given", "write e.g. x = [0.01]");
  for (double x : x_)
    if (x < sys.domain.lo.x || x > sys.domain.hi.x)
      throw InputError("flow_rate.x", fmt::format("x = {:g} m lies outside the box", x),
                       "choose planes inside [domain] origin .. origin + size along x");
}

double FlowRate::through(const FluidField& f, double x) {
  const Grid& g = f.grid;
  // Centres at lo + (i + 1/2) dx: the plane lies between columns i0 and i0 + 1 (periodic).
  const double s = (x - g.lo.x) / g.dx() - 0.5;
  const double i0 = std::floor(s), w = s - i0;
  const int a = ((static_cast<int>(i0) % g.nx) + g.nx) % g.nx, b = (a + 1) % g.nx;
  double q = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t ca = g.index(a, j, k), cb = g.index(b, j, k);
      const double flux = (1 - w) * f.alpha[ca] * f.u[ca].x + w * f.alpha[cb] * f.u[cb].x;
      q += flux * g.dy() * g.dz(k);
    }
  return q;
}

void FlowRate::probe(const System& sys, std::map<std::string, double>& out) const {
  for (std::size_t k = 0; k < x_.size(); ++k)
    out[fmt::format("flow_rate/{}", k)] = through(*sys.fluid, x_[k]);
}

}  // namespace bedshear
