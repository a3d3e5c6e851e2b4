#pragma once
// Volume-averaged Navier-Stokes, "model A" of the paper (Eqs. 6-7):
//   d(alpha rho u)/dt + div(alpha rho u u) = -alpha grad p - f_exch + alpha div(tau) + alpha rho g,
//   d(alpha)/dt + div(alpha u) = 0,   f_exch = beta u - beta_up (implicit in u).
// The unknown is the momentum alpha rho u on the faces, alpha held at its new value over a step
// (u rescaled by alpha_old / alpha_new when it changes), so within a step
//   du/dt = -div(alpha u u)/alpha - grad(p')/rho + nu lap(u) - (beta u - beta_up)/(alpha rho)
//           + f/(alpha rho),
// where p = rho g.x + p' (the hydrostatic part cancels alpha rho g exactly) and, in model A,
// alpha div(tau) = alpha mu (lap u + grad(div u)/3): its gradient part is absorbed into p'.
// Exchange terms reach the faces through MacOperators::from_centres and the views report the
// velocity the drag acted on (the integrator's time average): momentum of liquid and grains is
// conserved to round-off.
// Staggered finite volumes (MacOperators); each step: the momentum predictor is integrated by the
// TimeIntegrator (ARKODE) from t to t + dt with grad p' frozen, then projected onto the discrete
// continuity equation with the drag-weighted Poisson operator (Projection), p' += phi.
#include <functional>
#include <memory>

#include "common/Vec3.hpp"
#include "fluid/Convection.hpp"
#include "fluid/MacOperators.hpp"
#include "fluid/Projection.hpp"
#include "fluid/TimeIntegrator.hpp"
#include "fluid/ViscousStencil.hpp"
#include "mesh/FluidField.hpp"

namespace bedshear {

struct VansProperties {
  double density;    // kg/m^3
  double viscosity;  // Pa s
};

struct VansSettings {
  IntegratorSettings integrator;
  bool convection = true;  // false: Stokes flow (no explicit part)
};

class VansSolver final : private SplitOde {
 public:
  using LidVelocity = std::function<double(double)>;  // lid velocity in x at time t, m/s
  VansSolver(const Grid& grid, const VansProperties& props, LidVelocity lid,
             const VansSettings& settings = {});
  ~VansSolver() override;

  void set_lid(LidVelocity lid) { lid_ = std::move(lid); }
  // Advances from t to t + dt. `ex` supplies alpha, alpha_prev, beta, beta_up and
  // explicit_force on the cells (null: clear liquid, alpha = 1, no exchange).
  void advance(double t, double dt, const FluidField* ex = nullptr);
  // Cell-centred views at the end of the last step; `gravity` adds the hydrostatic gradient.
  void write_views(FluidField& f, const Vec3& gravity) const;

  const MacOperators& operators() const { return ops_; }
  Eigen::VectorXd& velocity() { return u_; }  // staggered unknowns
  const Eigen::VectorXd& velocity() const { return u_; }
  Eigen::VectorXd& pressure() { return p_; }  // p' at cell centres (no hydrostatic part)
  const Eigen::VectorXd& pressure() const { return p_; }
  double max_mass_residual() const { return mass_residual_; }  // 1/s, of the last step
  double incompatibility() const { return incompatibility_; }  // 1/s, see Projection
  int projection_iterations() const { return projection_iterations_; }
  const IntegratorStats& stats() const { return integrator_->stats(); }
  const char* method() const { return integrator_->method(); }
  double last_internal_step() const { return integrator_->last_step(); }
  void set_last_internal_step(double h) { integrator_->set_initial_step(h); }

  // Everything the next step depends on (the integrator restarts at every step): restart is
  // bit-for-bit when this is restored.
  struct State {
    std::vector<double> u, p, u_start, u_mean, u_exchange, alpha_faces, alpha_cells;
    std::vector<double> projection_reference;  // Projection::reference
    double t_end = 0, dt_last = 0, h_last = 0, lid_mean = 0;
  };
  State state() const;
  void set_state(const State& s);

  // Diagnostics in the paper's box: x-force of the liquid on the bottom wall and on the lid
  // (N), flow rate through the plane x = lo.x (m^3/s), x-velocity at the cell centres.
  double bottom_force_x() const { return bottom_force_x(u_); }
  double lid_force_x(double t) const { return lid_force_x(u_, lid_(t)); }
  // The same forces at a given face velocity and lid speed; at mean_velocity() and
  // mean_lid_velocity() they are the mean forces the integrator applied over the last step.
  double bottom_force_x(const Eigen::VectorXd& u) const;
  double lid_force_x(const Eigen::VectorXd& u, double lid) const;
  const Eigen::VectorXd& mean_velocity() const { return u_mean_; }
  double mean_lid_velocity() const { return lid_mean_; }
  double flow_rate_x() const;
  Eigen::VectorXd centre_velocity(int component) const;

 private:
  std::size_t size() const override { return static_cast<std::size_t>(u_.size()); }
  bool has_explicit() const override { return settings_.convection; }
  void explicit_rhs(double t, const double* y, double* f) override;
  void implicit_rhs(double t, const double* y, double* f) override;
  void jacobian_times(const double* v, double* jv) override;
  void setup_preconditioner(double gamma) override;
  void preconditioner_solve(const double* r, double* z, double gamma) override;
  void exchange_terms(const FluidField* ex, double dt);

  MacOperators ops_;
  VansProperties props_;
  double nu_;
  LidVelocity lid_;
  VansSettings settings_;
  Projection projection_;
  Convection convection_;
  std::unique_ptr<TimeIntegrator> integrator_;

  Eigen::VectorXd u_, p_, u_start_;
  Eigen::VectorXd alpha_f_, drag_, source_, dalpha_dt_;  // of the current step
  Eigen::VectorXd alpha_c_;                              // cell void fraction of the step
  Eigen::VectorXd u_mean_, u_exchange_;  // integrator's time average; velocity drag acted on
  Eigen::VectorXd mean_share_;           // per face: mean / end of the response to a force
  double lid_mean_ = 0;                  // lid velocity averaged as the integrator applied it
  Eigen::VectorXd kdiag_;                // K_ii / V_i
  std::array<SpMat, 3> K_blocks_;
  ViscousStencil viscous_;      // nu V^-1 K
  Eigen::VectorXd lid_scaled_;  // nu V^-1 lid_K
  std::array<PeriodicXSolver, 3> pre_;
  double pre_gamma_ = -1;
  Eigen::VectorXd pre_drag_;
  bool jacobi_ = true;
  mutable Eigen::VectorXd work_, work2_, conv_;
  double t_end_ = 0, dt_last_ = 0;
  double mass_residual_ = 0, incompatibility_ = 0;
  int projection_iterations_ = 0;
};

}  // namespace bedshear
