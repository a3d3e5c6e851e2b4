#include "verification/fluid/Duct.hpp"

#include <cmath>

#include "verification/Timer.hpp"
#include "verification/fluid/FlowSeries.hpp"

namespace bedshear::verify {

DuctRun solve_duct(const DuctBox& b, int nx, int ny, int nz) {
  const Grid g = Grid::box({0, 0, 0}, {b.L, b.W, b.H}, nx, ny, nz);
  VansSettings s;
  s.integrator.rtol = 1e-8;
  s.convection = false;  // Stokes: the duct flow has no convection, and 100 s steps would
                         // make an explicit convective term unstable on round-off
  s.integrator.atol = 1e-10 * b.U;
  Timer timer;
  VansSolver solver(
      g, {b.rho, b.mu}, [U = b.U](double) { return U; }, s);
  DuctRun r;
  r.nx = nx, r.ny = ny, r.nz = nz;
  double t = 0;
  for (int step = 0; step < 30; ++step) {
    const Eigen::VectorXd before = solver.velocity();
    solver.advance(t, 100.0);
    t += 100;
    r.steps = step + 1;
    r.max_mass_residual = std::max(r.max_mass_residual, solver.max_mass_residual());
    if ((solver.velocity() - before).cwiseAbs().maxCoeff() < 1e-9 * b.U) break;
  }
  r.seconds = timer.seconds();
  r.u = solver.centre_velocity(0);
  r.flow_rate = solver.flow_rate_x();
  r.bottom_force = solver.bottom_force_x();
  r.lid_force = solver.lid_force_x(t);

  // Errors over cell centres of the slab i = 0 (the flow does not vary in x).
  double e2 = 0, area = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const Vec3 c = g.centre(0, j, k);
      const double e =
          r.u[static_cast<Eigen::Index>(g.index(0, j, k))] - duct_velocity(c.y, c.z, b.U, b.W, b.H);
      const double A = g.dy() * g.dz(k);
      e2 += A * e * e;
      area += A;
    }
  r.l2 = std::sqrt(e2 / area) / b.U;

  // Bilinear interpolation from the cell centres around (y, z).
  auto at = [&](double y, double z) {
    const double fy = y / g.dy() - 0.5, fz = z / g.dz(0) - 0.5;
    const int j0 = std::clamp(static_cast<int>(std::floor(fy)), 0, ny - 2);
    const int k0 = std::clamp(static_cast<int>(std::floor(fz)), 0, nz - 2);
    const double sy = fy - j0, sz = fz - k0;
    auto u = [&](int j, int k) { return r.u[static_cast<Eigen::Index>(g.index(0, j, k))]; };
    return (1 - sy) * (1 - sz) * u(j0, k0) + sy * (1 - sz) * u(j0 + 1, k0) +
           (1 - sy) * sz * u(j0, k0 + 1) + sy * sz * u(j0 + 1, k0 + 1);
  };
  r.centre = at(b.W / 2, b.H / 2);
  for (int k = 0; k < nz; ++k) {
    const double z = g.zc(k);
    r.centre_line = std::max(
        r.centre_line, std::abs(at(b.W / 2, z) - duct_velocity(b.W / 2, z, b.U, b.W, b.H)) / b.U);
  }
  return r;
}

}  // namespace bedshear::verify
