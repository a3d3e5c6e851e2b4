#include "sim/StateCheck.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vec(const Vec3& v) {
  return fmt::format("[{:g}, {:g}, {:g}]", v.x, v.y, v.z);
}

[[noreturn]] void fail(const System& sys, const std::string& what, const std::string& cause) {
  throw NumericalError(
      fmt::format("at t = {:g} s (step {}): {}\n  likely cause: {}\n  this "
                  "state is not written: the snapshots and the checkpoint "
                  "written before it stay as they were",
                  sys.clock.time, sys.clock.step, what, cause));
}

const char* kNonFinite =
    "a force no double holds: grains at the same centre, a time step too large for the contact "
    "stiffness (lower [run] dt), or extreme inputs (gravity, density, diameters, viscosity)";
const char* kEscaped =
    "a force the walls cannot hold within one step: a time step too large for the contact "
    "stiffness (lower [run] dt), or extreme inputs (gravity, lid velocity, the drag of a very "
    "viscous liquid)";

}  // namespace

void check_state(const System& sys) {
  const GrainSet& g = sys.grains;
  const Domain& d = sys.domain;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!finite(g.position[i]) || !finite(g.velocity[i]) || !finite(g.omega[i]))
      fail(sys,
           fmt::format("grain {} is no longer finite (position {}, velocity {}, spin {})", g.id[i],
                       vec(g.position[i]), vec(g.velocity[i]), vec(g.omega[i])),
           kNonFinite);
    for (int a = 0; a < 3; ++a) {
      if (d.periodic[a]) continue;
      const double x = g.position[i][a], r = g.radius[i];
      if (x < d.lo[a] - r || x > d.hi[a] + r)
        fail(sys,
             fmt::format("grain {} left the box through the {} wall along {} (position {}, speed "
                         "{:g} m/s)",
                         g.id[i], x < d.lo[a] ? "lower" : "upper", "xyz"[a], vec(g.position[i]),
                         norm(g.velocity[i])),
             kEscaped);
    }
  }
  if (!sys.fluid) return;
  const auto& u = sys.fluid->u;
  for (std::size_t c = 0; c < u.size(); ++c)
    if (!finite(u[c]))
      fail(sys, fmt::format("the liquid velocity in cell {} is no longer finite", c),
           "the liquid solver diverged: try a smaller coupling_interval or dt, fluid.method = "
           "\"ark324\", or fluid.integrator = \"adaptive\"");
}

}  // namespace bedshear
