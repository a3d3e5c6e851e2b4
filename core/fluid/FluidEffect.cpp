#include "fluid/FluidEffect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"

namespace bedshear {

namespace {
// Memory of a run per fluid cell, a lower bound: peak RSS of a fluid-only run (ark324, fixed
// steps) was 342 MB at 64 x 64 x 16 cells and 73 MB at 4 x 4 x 4, 4.2 kB per cell.
constexpr double kBytesPerCell = 4000;
}  // namespace

SectionSchema FluidEffect::schema() {
  return {
      "fluid",
      "The liquid: volume-averaged Navier-Stokes (the paper's model A, alpha div(tau)) on a "
      "staggered box grid, periodic in x, walls elsewhere, the lid moving as the domain's lid "
      "schedule says; integrated implicitly with SUNDIALS ARKODE at every coupling step.",
      {
          real("density", "kg/m^3", "liquid density").def(931.0).above(0),
          real("viscosity", "Pa s", "dynamic viscosity").def(0.651).above(0),
          real_list("cells", "", "cells [nx, ny, nz] along x, y, z (whole numbers)")
              .def(std::vector<double>{42, 16, 15})
              .range(1, 4096),
          real("z_stretch", "", "height of the top cell over the bottom one (1: uniform)")
              .def(1.0)
              .above(0),
          choice("integrator", {"fixed", "adaptive"},
                 "fixed: one ARKODE step per coupling step; adaptive: ARKODE chooses its steps "
                 "inside each coupling step to meet rtol/atol")
              .def(std::string("fixed")),
          choice("method", {"ark324", "euler"},
                 "time integrator: ark324, additive Runge-Kutta ARK3(2)4L[2]SA (third order, "
                 "three implicit stages, adaptive or fixed); euler, IMEX Euler ARS(1,1,1) (first "
                 "order, one implicit stage, fixed steps only, about half the cost)")
              .def(std::string("ark324")),
          real("rtol", "", "relative tolerance (step control when adaptive; Krylov solves always)")
              .def(1e-6)
              .above(0)
              .below(1),
          real("atol", "m/s", "absolute velocity tolerance").def(1e-9).above(0),
          boolean("convection", "keep the convective term (false: Stokes flow)").def(true),
          choice("viscous_form", {"alpha_div_tau"},
                 "viscous term of the momentum equation: the paper's model A, alpha div(tau)")
              .def(std::string("alpha_div_tau")),
      },
      {}};
}

namespace {
// The operators couple a cell to its neighbours in proportion to face area over distance, so
// their condition grows with the square of the cells' aspect ratio. Measured on a 4 x 4 x 6 box of
// 3 x 3 x 3 mm cells stretched along x: 8e7 runs, 8e8 leaves the pressure projection unconverged
// after 2000 iterations (round-off). Refused well below that; real beds are within a factor 10.
constexpr double kMaxCellAspect = 1e6;

void check_cell_shape(const Grid& g) {
  double dz_min = g.dz(0), dz_max = g.dz(0);
  for (int k = 1; k < g.nz; ++k) {
    dz_min = std::min(dz_min, g.dz(k));
    dz_max = std::max(dz_max, g.dz(k));
  }
  const double dx = (g.hi.x - g.lo.x) / g.nx, dy = (g.hi.y - g.lo.y) / g.ny;
  const double aspect = std::max({dx, dy, dz_max}) / std::min({dx, dy, dz_min});
  if (!(aspect <= kMaxCellAspect))
    throw InputError("fluid.cells",
                     fmt::format("cells {:.3g} x {:.3g} m across and {:.3g} to {:.3g} m high: "
                                 "their sides differ by a factor {:.3g}, above {:g}, where the "
                                 "liquid's operators are singular to round-off",
                                 dx, dy, dz_min, dz_max, aspect, kMaxCellAspect),
                     "choose cells (and [domain] size, [effects.fluid] z_stretch) so that a "
                     "cell's sides are within a factor 1e6 of each other");
}
}  // namespace

FluidEffect::FluidEffect(const Params& p, System& sys) {
  const auto& cells = p.real_list("cells");
  if (cells.size() != 3)
    throw InputError("fluid.cells",
                     "needs three numbers [nx, ny, nz], got " + std::to_string(cells.size()),
                     "write e.g. cells = [42, 16, 15]");
  int n[3];
  for (int a = 0; a < 3; ++a) {
    if (cells[a] < 1 || cells[a] != std::floor(cells[a]) || cells[a] > 4096)
      throw InputError("fluid.cells", "cell counts must be whole numbers in [1, 4096]",
                       "write e.g. cells = [42, 16, 15]");
    n[a] = static_cast<int>(cells[a]);
  }
  const double n_cells = static_cast<double>(n[0]) * n[1] * n[2];
  // The grains' kernel weights index cells in 32 bits (coupling/GrainWeights.hpp).
  if (n_cells >= 4294967296.0)
    throw InputError(
        "fluid.cells",
        fmt::format("a grid of {} x {} x {} cells: 2^32 cells or more", n[0], n[1], n[2]),
        "use fewer cells (the grains' weights index cells in 32 bits)");
  check_memory(n_cells * kBytesPerCell, "fluid.cells",
               fmt::format("a grid of {} x {} x {} cells", n[0], n[1], n[2]), "use fewer cells");
  const Domain& d = sys.domain;
  if (!d.periodic[0] || d.periodic[2])
    throw InputError("fluid", "the liquid needs a domain periodic in x and walled in z",
                     "set [domain] periodic_x = true (periodic_y may be either)");
  if (n[2] < 2 || (!d.periodic[1] && n[1] < 2))
    throw InputError("fluid.cells", "needs at least 2 cells across each walled direction",
                     "raise ny and nz");

  auto field = std::make_unique<FluidField>();
  field->grid = Grid::box(d.lo, d.hi, n[0], n[1], n[2], p.real("z_stretch"), d.periodic[1]);
  check_cell_shape(field->grid);
  field->density = p.real("density");
  field->viscosity = p.real("viscosity");
  field->gravity = sys.gravity;
  field->allocate();

  names_ = {p.text("method"), p.text("integrator")};
  VansSettings s;
  s.integrator.adaptive = p.text("integrator") == "adaptive";
  s.integrator.method = p.text("method") == "euler" ? Method::euler : Method::ark324;
  s.integrator.rtol = p.real("rtol");
  s.integrator.atol = p.real("atol");
  s.convection = p.boolean("convection");
  solver_ = std::make_unique<VansSolver>(
      field->grid, VansProperties{field->density, field->viscosity}, [](double) { return 0.0; }, s);
  sys.fluid = std::move(field);
}

namespace {
VansSolver::LidVelocity lid_of(const Domain& d) {
  if (!d.lid) return [](double) { return 0.0; };
  return [schedule = d.lid_schedule](double t) { return schedule.velocity(t); };
}
}  // namespace

void FluidEffect::setup(System& sys) {
  sys.fluid->gravity = sys.gravity;
  solver_->set_lid(lid_of(sys.domain));  // once: the schedule is the scene's, fixed for the run
  solver_->write_views(*sys.fluid, sys.fluid->gravity);
}

void FluidEffect::advance_fluid(System& sys, double dt) {
  try {
    solver_->advance(sys.clock.time, dt, sys.fluid.get());
  } catch (const NumericalError& e) {
    report_solver_failure(sys, dt, names_, e.what());
  }
  solver_->write_views(*sys.fluid, sys.fluid->gravity);
  max_residual_run_ = std::max(max_residual_run_, solver_->max_mass_residual());
}

void FluidEffect::probe(const System&, std::map<std::string, double>& out) const {
  const auto& st = solver_->stats();
  out["fluid/max_mass_residual"] = solver_->max_mass_residual();
  out["fluid/max_mass_residual_run"] = max_residual_run_;
  out["fluid/max_velocity"] = solver_->velocity().cwiseAbs().maxCoeff();
  out["fluid/projection_iterations"] = solver_->projection_iterations();
  out["fluid/sundials_steps"] = static_cast<double>(st.steps);
  out["fluid/sundials_rhs_implicit"] = static_cast<double>(st.rhs_implicit);
  out["fluid/sundials_rhs_explicit"] = static_cast<double>(st.rhs_explicit);
  out["fluid/sundials_linear_iterations"] = static_cast<double>(st.linear_iterations);
  out["fluid/sundials_preconditioner_setups"] = static_cast<double>(st.preconditioner_setups);
  out["fluid/sundials_error_test_failures"] = static_cast<double>(st.error_test_failures);
}

void FluidEffect::publish(const System& sys, std::vector<Dataset>& out) const {
  const FluidField& f = *sys.fluid;
  const std::size_t n = f.grid.cells();
  Dataset u{"fluid/velocity", "m/s", {}, {n, 3}, "interstitial liquid velocity at cell centres"};
  Dataset a{"fluid/alpha", "", {}, {n, 1}, "void fraction"};
  Dataset p{"fluid/pressure",
            "Pa",
            {},
            {n, 1},
            "pressure at cell centres, hydrostatic part rho g.x included"};
  const Eigen::VectorXd& pp = solver_->pressure();
  for (int k = 0; k < f.grid.nz; ++k)
    for (int j = 0; j < f.grid.ny; ++j)
      for (int i = 0; i < f.grid.nx; ++i) {
        const std::size_t c = f.grid.index(i, j, k);
        for (int d = 0; d < 3; ++d) u.data.push_back(f.u[c][d]);
        a.data.push_back(f.alpha[c]);
        const Vec3 x = f.grid.centre(i, j, k);
        p.data.push_back(pp[static_cast<Eigen::Index>(c)] + f.density * dot(f.gravity, x));
      }
  out.push_back(std::move(u));
  out.push_back(std::move(a));
  out.push_back(std::move(p));
}

// The solver restarts its integrator at every step from its State (see VansSolver), so that
// state is exact; the preconditioner and projection caches are rebuilt from the same inputs,
// the projection's x-averaged solver from the coefficients it was last factored at.
void FluidEffect::save(StateWriter& w) const {
  const VansSolver::State s = solver_->state();
  w.put("fluid/velocity", s.u);
  w.put("fluid/velocity_start", s.u_start);
  w.put("fluid/velocity_mean", s.u_mean);
  w.put("fluid/velocity_exchange", s.u_exchange);
  w.put("fluid/alpha_faces", s.alpha_faces);
  w.put("fluid/alpha_cells", s.alpha_cells);
  w.put("fluid/pressure", s.p);
  w.put("fluid/projection_reference", s.projection_reference);
  w.put("fluid/scalars",
        std::vector<double>{s.t_end, s.dt_last, s.h_last, max_residual_run_, s.lid_mean});
}

void FluidEffect::load(const StateReader& r) {
  VansSolver::State s;
  s.u = r.get_real("fluid/velocity");
  s.u_start = r.get_real("fluid/velocity_start");
  s.u_mean = r.get_real("fluid/velocity_mean");
  s.u_exchange = r.get_real("fluid/velocity_exchange");
  s.alpha_faces = r.get_real("fluid/alpha_faces");
  s.alpha_cells = r.get_real("fluid/alpha_cells");
  s.p = r.get_real("fluid/pressure");
  if (!r.has("fluid/projection_reference"))
    throw InputError("checkpoint", "fluid/projection_reference is missing",
                     "restart from a checkpoint written by this version");
  s.projection_reference = r.get_real("fluid/projection_reference");
  const auto sc = r.get_real("fluid/scalars");
  if (sc.size() != 5)
    throw InputError("checkpoint", "fluid/scalars has the wrong length",
                     "restart from a checkpoint written by this version");
  s.t_end = sc[0];
  s.dt_last = sc[1];
  s.h_last = sc[2];
  max_residual_run_ = sc[3];
  s.lid_mean = sc[4];
  solver_->set_state(s);
}

}  // namespace bedshear
