#include "fluid/VansSolver.hpp"

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

namespace {
// x-average of each line of each component block, spread back over the line.
Eigen::VectorXd x_average(const MacOperators& ops, const Eigen::VectorXd& v) {
  const int nx = ops.lay.n[0];
  Eigen::VectorXd m(v.size());
  for (int a = 0; a < 3; ++a) {
    const Eigen::Index lines = ops.length(a) / nx;
    Eigen::Map<const Eigen::MatrixXd> c(v.data() + ops.begin(a), nx, lines);
    Eigen::Map<Eigen::MatrixXd>(m.data() + ops.begin(a), nx, lines) =
        c.colwise().mean().replicate(nx, 1);
  }
  return m;
}
}  // namespace

VansSolver::VansSolver(const Grid& grid, const VansProperties& props, LidVelocity lid,
                       const VansSettings& settings)
    : ops_(grid),
      props_(props),
      nu_(props.viscosity / props.density),
      lid_(std::move(lid)),
      settings_(settings),
      projection_(ops_) {
  const auto N = static_cast<Eigen::Index>(ops_.lay.size);
  u_ = Eigen::VectorXd::Zero(N);
  p_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ops_.lay.cells()));
  alpha_f_ = Eigen::VectorXd::Ones(N);
  drag_ = source_ = Eigen::VectorXd::Zero(N);
  dalpha_dt_ = Eigen::VectorXd::Zero(p_.size());
  kdiag_ = ops_.K.diagonal().cwiseQuotient(ops_.volume);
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
  if (!ex) {
    alpha_f_.setOnes();
    drag_.setZero();
    dalpha_dt_.setZero();
    source_ = -(ops_.G * p_) / rho;
    return;
  }
  Eigen::Map<const Eigen::VectorXd> alpha(ex->alpha.data(), C), alpha0(ex->alpha_prev.data(), C);
  Eigen::Map<const Eigen::VectorXd> beta(ex->beta.data(), C);
  alpha_f_ = ops_.to_faces * alpha;
  dalpha_dt_ = (alpha - alpha0) / dt;
  drag_ = ops_.to_faces * (beta.cwiseQuotient(alpha) / rho);
  source_ = -(ops_.G * p_) / rho;
  Eigen::VectorXd cellv(C);
  for (int a = 0; a < 3; ++a) {
    for (Eigen::Index c = 0; c < C; ++c) {
      const auto i = static_cast<std::size_t>(c);
      cellv[c] = (ex->beta_up[i][a] + ex->explicit_force[i][a]) / (alpha[c] * rho);
    }
    source_.segment(ops_.begin(a), ops_.length(a)) +=
        (ops_.to_faces * cellv).segment(ops_.begin(a), ops_.length(a));
  }
}

void VansSolver::advance(double t, double dt, const FluidField* ex) {
  if (!(dt > 0)) throw NumericalError("fluid: step must be positive");
  exchange_terms(ex, dt);
  u_start_ = u_;
  integrator_->advance(t, dt, u_.data());

  // Project onto d(alpha)/dt + div(alpha u) = 0 with the drag-weighted operator.
  const double s = dt / props_.density;
  const Eigen::VectorXd w = (1.0 + dt * drag_.array()).inverse().matrix();
  projection_.set_coefficients(alpha_f_.cwiseProduct(w));
  const Eigen::VectorXd rhs =
      (ops_.D * alpha_f_.cwiseProduct(u_) + ops_.cell_volume.cwiseProduct(dalpha_dt_)) / s;
  Eigen::VectorXd phi;
  projection_iterations_ = projection_.solve(rhs, phi, incompatibility_);
  incompatibility_ *= s;
  u_ -= s * w.cwiseProduct(ops_.G * phi);
  p_ += phi;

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
  work_.noalias() = ops_.K * Y;
  work_ -= lid_(t) * ops_.lid_K;
  F = -nu_ * work_.cwiseQuotient(ops_.volume) - drag_.cwiseProduct(Y) + source_;
}

void VansSolver::convection(double t, const Eigen::VectorXd& y, Eigen::VectorXd& out) const {
  out.setZero(y.size());
  const double U = lid_(t);
  for (int b = 0; b < 3; ++b) {
    work2_.noalias() = ops_.derivative[b] * y;
    work2_ += U * ops_.lid_D[b];
    out += (ops_.advecting[b] * y).cwiseProduct(work2_);
  }
}

void VansSolver::explicit_rhs(double t, const double* y, double* f) {
  const auto N = u_.size();
  Eigen::VectorXd out;
  convection(t, Eigen::Map<const Eigen::VectorXd>(y, N), out);
  Eigen::Map<Eigen::VectorXd>(f, N) = -out;
}

void VansSolver::jacobian_times(const double* v, double* jv) {
  const auto N = u_.size();
  Eigen::Map<const Eigen::VectorXd> V(v, N);
  work_.noalias() = ops_.K * V;
  Eigen::Map<Eigen::VectorXd>(jv, N) =
      -nu_ * work_.cwiseQuotient(ops_.volume) - drag_.cwiseProduct(V);
}

// (I - gamma J) = I + gamma (nu V^-1 K + diag(drag)). While gamma nu K_ii/V_i < 1 the matrix is
// strongly diagonally dominant and Jacobi is enough; beyond, the periodic-x direct solver on
// V + gamma nu K + gamma V diag(x-averaged drag) (exact when the drag is uniform along x).
void VansSolver::setup_preconditioner(double gamma) {
  jacobi_ = gamma * nu_ * kdiag_.maxCoeff() < 1;
  if (jacobi_) return;
  const Eigen::VectorXd dbar = x_average(ops_, drag_);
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
  Eigen::VectorXd lap = ops_.K * u_ - lid_(t_end_) * ops_.lid_K;
  lap = -lap.cwiseQuotient(ops_.volume);
  Eigen::VectorXd conv;
  convection(t_end_, u_, conv);
  const Eigen::VectorXd du =
      dt_last_ > 0 ? Eigen::VectorXd((u_ - u_start_) / dt_last_) : Eigen::VectorXd::Zero(u_.size());
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd uc = ops_.to_centres[a] * u_;
    const Eigen::VectorXd gc = ops_.grad_to_centres[a] * gp;
    const Eigen::VectorXd tc = ops_.to_centres[a] * lap;
    const Eigen::VectorXd dc = ops_.to_centres[a] * (du + conv);
    for (Eigen::Index c = 0; c < C; ++c) {
      const auto i = static_cast<std::size_t>(c);
      f.u[i][a] = uc[c];
      f.grad_p[i][a] = gc[c] + rho * gravity[a];
      f.div_tau[i][a] = mu * tc[c];
      f.dudt[i][a] = dc[c];
    }
  }
}

VansSolver::State VansSolver::state() const {
  State s;
  s.u.assign(u_.begin(), u_.end());
  s.p.assign(p_.begin(), p_.end());
  if (u_start_.size() == u_.size())
    s.u_start.assign(u_start_.begin(), u_start_.end());
  else
    s.u_start = s.u;
  s.t_end = t_end_;
  s.dt_last = dt_last_;
  s.h_last = integrator_->last_step();
  return s;
}

void VansSolver::set_state(const State& s) {
  if (static_cast<Eigen::Index>(s.u.size()) != u_.size() ||
      static_cast<Eigen::Index>(s.u_start.size()) != u_.size() ||
      static_cast<Eigen::Index>(s.p.size()) != p_.size())
    throw InputError("checkpoint", "the fluid state does not match the grid of this scene",
                     "restart with the same fluid.cells and domain");
  auto map = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  u_ = map(s.u);
  p_ = map(s.p);
  u_start_ = map(s.u_start);
  t_end_ = s.t_end;
  dt_last_ = s.dt_last;
  integrator_->set_initial_step(s.h_last);
}

double VansSolver::bottom_force_x() const {
  const auto& L = ops_.lay;
  double F = 0;
  for (int j = 0; j < L.n[1]; ++j)
    for (int i = 0; i < L.n[0]; ++i) {
      const long f = L.face(0, {i, j, 0});
      F += props_.viscosity * u_[f] / (0.5 * L.widths[2][0]) * L.widths[0][i] * L.widths[1][j];
    }
  return F;
}

double VansSolver::lid_force_x(double t) const {
  const auto& L = ops_.lay;
  const int k = L.n[2] - 1;
  double F = 0;
  for (int j = 0; j < L.n[1]; ++j)
    for (int i = 0; i < L.n[0]; ++i) {
      const long f = L.face(0, {i, j, k});
      F -= props_.viscosity * (lid_(t) - u_[f]) / (0.5 * L.widths[2][k]) * L.widths[0][i] *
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
