#include "fluid/VansSolver.hpp"

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

VansSolver::VansSolver(const Grid& grid, const VansProperties& props, LidVelocity lid,
                       const VansSettings& settings)
    : ops_(grid),
      props_(props),
      nu_(props.viscosity / props.density),
      lid_(std::move(lid)),
      settings_(settings),
      projection_(ops_),
      convection_(ops_) {
  const auto N = static_cast<Eigen::Index>(ops_.lay.size);
  u_ = Eigen::VectorXd::Zero(N);
  p_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ops_.lay.cells()));
  alpha_f_ = Eigen::VectorXd::Ones(N);
  u_mean_ = u_exchange_ = Eigen::VectorXd::Zero(N);
  alpha_c_ = Eigen::VectorXd::Ones(p_.size());
  convection_.set_alpha(alpha_f_, alpha_c_);
  drag_ = source_ = Eigen::VectorXd::Zero(N);
  dalpha_dt_ = Eigen::VectorXd::Zero(p_.size());
  kdiag_ = ops_.K.diagonal().cwiseQuotient(ops_.volume);
  const Eigen::VectorXd nu_over_v = nu_ * ops_.volume.cwiseInverse();
  viscous_ = ViscousStencil(ops_.lay, SpMat(nu_over_v.asDiagonal() * ops_.K));
  lid_scaled_ = nu_ * ops_.lid_K.cwiseQuotient(ops_.volume);
  for (int a = 0; a < 3; ++a)
    K_blocks_[a] = ops_.K.block(ops_.begin(a), ops_.begin(a), ops_.length(a), ops_.length(a));
  work_.resize(N);
  work2_.resize(N);
  integrator_ = make_arkode_integrator(*this, settings_.integrator);
}

VansSolver::~VansSolver() = default;

void VansSolver::exchange_terms(const FluidField* ex, double dt) {
  const auto C = p_.size();
  const double rho = props_.density;
  source_ = -(ops_.G * p_) / rho;
  if (!ex) {
    alpha_f_.setOnes();
    alpha_c_.setOnes(C);
    drag_.setZero();
    dalpha_dt_.setZero();
    convection_.set_alpha(alpha_f_, alpha_c_);
    return;
  }
  Eigen::Map<const Eigen::VectorXd> alpha(ex->alpha.data(), C), alpha0(ex->alpha_prev.data(), C);
  Eigen::Map<const Eigen::VectorXd> beta(ex->beta.data(), C);
  // Faces see the cells through from_centres, the adjoint of the sampling at the centres, so the
  // liquid takes exactly what the grains get; alpha is held at its new value over the step.
  // Its four products (alpha of both steps, beta, and the explicit forces of each face's own
  // component) in one pass over its entries. Each face sums in the order of the sparse products
  // this pass replaced (alpha from 1, subtracting term by term), so with their bits.
  const auto N = u_.size();
  Eigen::VectorXd alpha_f0 = Eigen::VectorXd::Ones(N);
  alpha_f_.setOnes(N);
  Eigen::VectorXd beta_f = Eigen::VectorXd::Zero(N), force_f = Eigen::VectorXd::Zero(N);
  const SpMat& F = ops_.from_centres;
  const Eigen::Index b1 = ops_.begin(1), b2 = ops_.begin(2);
  for (Eigen::Index c = 0; c < F.outerSize(); ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double m0 = -(1.0 - alpha0[c]), m1 = -(1.0 - alpha[c]), bc = beta[c];
    const Vec3 v = ex->beta_up[i] + ex->explicit_force[i];
    for (SpMat::InnerIterator it(F, c); it; ++it) {
      const Eigen::Index f = it.row();
      const double w = it.value();
      alpha_f0[f] += w * m0;
      alpha_f_[f] += w * m1;
      beta_f[f] += w * bc;
      force_f[f] += w * (f < b1 ? v.x : (f < b2 ? v.y : v.z));
    }
  }
  alpha_c_ = alpha;
  // The unknown is the momentum rho alpha u: when alpha changes between steps the velocity
  // follows it, u alpha_f0 / alpha_f (model A in conservation form).
  u_.array() *= alpha_f0.array() / alpha_f_.array();
  dalpha_dt_ = (alpha - alpha0) / dt;
  drag_ = beta_f.cwiseQuotient(alpha_f_) / rho;
  source_ += force_f.cwiseQuotient(alpha_f_) / rho;
  convection_.set_alpha(alpha_f_, alpha_c_);
}

void VansSolver::advance(double t, double dt, const FluidField* ex) {
  if (!(dt > 0)) throw NumericalError("fluid: step must be positive");
  exchange_terms(ex, dt);
  u_start_ = u_;
  // With grains, the exchange needs the integrator's exact time average; clear liquid asks for
  // none and takes the end of the step for its views.
  integrator_->advance(t, dt, u_.data(), ex ? u_mean_.data() : nullptr);
  const Eigen::VectorXd u_integrated = u_;

  // Project onto d(alpha)/dt + div(alpha u) = 0 with the drag-weighted operator. A face answers a
  // pressure correction held over the step as the integrator answers a constant force against
  // its drag: w = end(drag) / dt (1 / (1 + dt drag) for backward Euler). A weight that is not
  // the integrator's own leaves part of each correction to the next step, and in a dense bed
  // that lag feeds the grains' pressure force back with a gain above one (docs/fluid.md).
  const double s = dt / props_.density;
  const Eigen::VectorXd rate = (drag_.array() > 0).select(drag_, 0.0);
  Eigen::VectorXd w(u_.size());
  mean_share_.resize(u_.size());
  integrator_->responses(rate.data(), static_cast<std::size_t>(rate.size()), w.data(),
                         mean_share_.data());
  mean_share_.array() /= w.array();  // mean / end
  w /= dt;
  projection_.set_coefficients(alpha_f_.cwiseProduct(w));
  const Eigen::VectorXd rhs =
      (ops_.D * alpha_f_.cwiseProduct(u_) + ops_.cell_volume.cwiseProduct(dalpha_dt_)) / s;
  Eigen::VectorXd phi;
  projection_iterations_ = projection_.solve(rhs, phi, incompatibility_);
  incompatibility_ *= s;
  u_ -= s * w.cwiseProduct(ops_.G * phi);
  p_ += phi;
  if (ex) {
    // The correction is a force held over the step, so drag acted on its time average too: over
    // the step the liquid took beta (u_exchange - u_p) dt exactly, with
    // u_exchange = mean + (mean / end)(u - u_integrated).
    u_exchange_ = u_mean_ + mean_share_.cwiseProduct(u_ - u_integrated);
    lid_mean_ = 0;
    for (const auto& q : integrator_->quadrature()) lid_mean_ += q.w * lid_(q.t);
  } else {
    u_mean_ = u_exchange_ = u_;
    lid_mean_ = lid_(t + dt);
  }

  const Eigen::VectorXd residual =
      dalpha_dt_ + (ops_.D * alpha_f_.cwiseProduct(u_)).cwiseQuotient(ops_.cell_volume);
  mass_residual_ = residual.cwiseAbs().maxCoeff();
  if (!std::isfinite(mass_residual_) || !u_.allFinite())
    throw NumericalError("fluid: the velocity became non-finite at t = " + std::to_string(t + dt));
  t_end_ = t + dt;
  dt_last_ = dt;
}

void VansSolver::implicit_rhs(double t, const double* y, double* f) {
  const auto N = u_.size();
  Eigen::Map<const Eigen::VectorXd> Y(y, N);
  Eigen::Map<Eigen::VectorXd> F(f, N);
  viscous_.apply(y, f);
  F = lid_(t) * lid_scaled_ - F - drag_.cwiseProduct(Y) + source_;
}

void VansSolver::explicit_rhs(double, const double* y, double* f) {
  const auto N = u_.size();
  work2_ = Eigen::Map<const Eigen::VectorXd>(y, N);
  convection_.apply(work2_, conv_);
  Eigen::Map<Eigen::VectorXd>(f, N) = -conv_.cwiseQuotient(alpha_f_);
}

void VansSolver::jacobian_times(const double* v, double* jv) {
  const auto N = u_.size();
  Eigen::Map<const Eigen::VectorXd> V(v, N);
  Eigen::Map<Eigen::VectorXd> JV(jv, N);
  viscous_.apply(v, jv);
  JV = -JV - drag_.cwiseProduct(V);
}

// (I - gamma J) = I + gamma (nu V^-1 K + diag(drag)). While gamma nu K_ii/V_i < 1 the matrix is
// strongly diagonally dominant and Jacobi is enough; beyond, the periodic-x direct solver on
// V + gamma nu K + gamma V diag(x-averaged drag) (exact when the drag is uniform along x).
void VansSolver::setup_preconditioner(double gamma) {
  jacobi_ = gamma * nu_ * kdiag_.maxCoeff() < 1;
  if (jacobi_) return;
  const Eigen::VectorXd dbar = ops_.x_average(drag_);
  if (gamma == pre_gamma_ && pre_drag_.size() == dbar.size() && pre_drag_ == dbar) return;
  pre_gamma_ = gamma;
  pre_drag_ = dbar;
  const int nx = ops_.lay.n[0];
  for (int a = 0; a < 3; ++a) {
    if (ops_.length(a) == 0) continue;
    const auto seg = ops_.volume.segment(ops_.begin(a), ops_.length(a));
    const Eigen::VectorXd diag = seg.cwiseProduct(
        (1.0 + gamma * dbar.segment(ops_.begin(a), ops_.length(a)).array()).matrix());
    SpMat M = gamma * nu_ * K_blocks_[a];
    M += SpMat(diag.asDiagonal());
    pre_[a].factor(M, nx, ops_.lay.lines(a));
  }
}

void VansSolver::preconditioner_solve(const double* r, double* z, double gamma) {
  const auto N = u_.size();
  Eigen::Map<const Eigen::VectorXd> R(r, N);
  Eigen::Map<Eigen::VectorXd> Z(z, N);
  if (jacobi_) {
    Z = R.cwiseQuotient((1.0 + gamma * (nu_ * kdiag_ + drag_).array()).matrix());
    return;
  }
  work_ = R.cwiseProduct(ops_.volume);
  for (int a = 0; a < 3; ++a)
    if (ops_.length(a) > 0) pre_[a].solve(work_.data() + ops_.begin(a), z + ops_.begin(a));
}

void VansSolver::write_views(FluidField& f, const Vec3& gravity) const {
  const auto C = p_.size();
  const double rho = props_.density, mu = props_.viscosity;
  const Eigen::VectorXd gp = ops_.G * p_;
  // The viscous stress the liquid applied over the step: at the integrator's mean velocity,
  // -(K u_mean - lid K_lid) / V, from the stencil of nu V^-1 K the integrator uses.
  Eigen::VectorXd lap(u_.size());
  viscous_.apply(u_mean_.data(), lap.data());
  lap = (lid_mean_ * lid_scaled_ - lap) / nu_;
  convection_.apply(u_, conv_);
  const Eigen::VectorXd du =
      dt_last_ > 0 ? Eigen::VectorXd((u_ - u_start_) / dt_last_) : Eigen::VectorXd::Zero(u_.size());
  const Eigen::VectorXd material = du + conv_.cwiseQuotient(alpha_f_);
  Eigen::VectorXd uc(C), ue(C), tc(C), dc(C);
  for (int a = 0; a < 3; ++a) {
    // Four fields on the same averaging in one pass over its entries, each with the additions
    // of its own sparse product (column by column from zero), so the same bits.
    const SpMat& T = ops_.to_centres[a];
    uc.setZero();
    ue.setZero();
    tc.setZero();
    dc.setZero();
    for (Eigen::Index j = 0; j < T.outerSize(); ++j)
      for (SpMat::InnerIterator it(T, j); it; ++it) {
        const Eigen::Index c = it.row();
        const double v = it.value();
        uc[c] += v * u_[j];
        ue[c] += v * u_exchange_[j];
        tc[c] += v * lap[j];
        dc[c] += v * material[j];
      }
    const Eigen::VectorXd gc = ops_.grad_to_centres[a] * gp;
    for (Eigen::Index c = 0; c < C; ++c) {
      const auto i = static_cast<std::size_t>(c);
      f.u[i][a] = uc[c];
      f.u_exchange[i][a] = ue[c];
      f.grad_p[i][a] = gc[c] + rho * gravity[a];
      f.div_tau[i][a] = mu * tc[c];
      f.dudt[i][a] = dc[c];
    }
  }
}

VansSolver::State VansSolver::state() const {
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.begin(), v.end()); };
  State s;
  s.u = vec(u_);
  s.p = vec(p_);
  s.u_start = u_start_.size() == u_.size() ? vec(u_start_) : s.u;
  s.u_mean = vec(u_mean_);
  s.u_exchange = vec(u_exchange_);
  s.alpha_faces = vec(alpha_f_);
  s.alpha_cells = vec(alpha_c_);
  s.t_end = t_end_;
  s.dt_last = dt_last_;
  s.h_last = integrator_->last_step();
  s.lid_mean = lid_mean_;
  s.projection_reference = projection_.reference();
  return s;
}

void VansSolver::set_state(const State& s) {
  const auto N = static_cast<std::size_t>(u_.size()), C = static_cast<std::size_t>(p_.size());
  bool fits = s.p.size() == C && s.alpha_cells.size() == C;
  for (const auto* v : {&s.u, &s.u_start, &s.u_mean, &s.u_exchange, &s.alpha_faces})
    fits = fits && v->size() == N;
  if (!fits)
    throw InputError("checkpoint", "the fluid state does not match the grid of this scene",
                     "restart with the same fluid.cells and domain");
  auto map = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  u_ = map(s.u);
  p_ = map(s.p);
  u_start_ = map(s.u_start);
  u_mean_ = map(s.u_mean);
  u_exchange_ = map(s.u_exchange);
  alpha_f_ = map(s.alpha_faces);
  alpha_c_ = map(s.alpha_cells);
  convection_.set_alpha(alpha_f_, alpha_c_);
  t_end_ = s.t_end;
  dt_last_ = s.dt_last;
  lid_mean_ = s.lid_mean;
  projection_.set_reference(s.projection_reference);
  integrator_->set_initial_step(s.h_last);
}

double VansSolver::bottom_force_x(const Eigen::VectorXd& u) const {
  const auto& L = ops_.lay;
  double F = 0;
  for (int j = 0; j < L.n[1]; ++j)
    for (int i = 0; i < L.n[0]; ++i) {
      const long f = L.face(0, {i, j, 0});
      F += props_.viscosity * u[f] / (0.5 * L.widths[2][0]) * L.widths[0][i] * L.widths[1][j];
    }
  return F;
}

double VansSolver::lid_force_x(const Eigen::VectorXd& u, double lid) const {
  const auto& L = ops_.lay;
  const int k = L.n[2] - 1;
  double F = 0;
  for (int j = 0; j < L.n[1]; ++j)
    for (int i = 0; i < L.n[0]; ++i) {
      const long f = L.face(0, {i, j, k});
      F -= props_.viscosity * (lid - u[f]) / (0.5 * L.widths[2][k]) * L.widths[0][i] *
           L.widths[1][j];
    }
  return F;
}

double VansSolver::flow_rate_x() const {
  const auto& L = ops_.lay;
  double Q = 0;
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j) Q += u_[L.face(0, {0, j, k})] * L.face_area(0, {0, j, k});
  return Q;
}

Eigen::VectorXd VansSolver::centre_velocity(int component) const {
  return ops_.to_centres[component] * u_;
}

}  // namespace bedshear
