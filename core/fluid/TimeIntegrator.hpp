#pragma once
// The small contract between the liquid and its time integrator, so that SUNDIALS appears in one
// adapter (ArkodeIntegrator.cpp). The semi-discrete system is split
//   dy/dt = f_E(t, y) + f_I(t, y),   f_I affine in y with Jacobian J (constant over a step),
// with f_E non-stiff (convection) and f_I stiff (viscosity, drag, the lid, constant sources).
#include <cstddef>
#include <memory>
#include <vector>

namespace bedshear {

class SplitOde {
 public:
  virtual ~SplitOde() = default;
  virtual std::size_t size() const = 0;
  virtual bool has_explicit() const = 0;
  virtual void explicit_rhs(double t, const double* y, double* f) = 0;
  virtual void implicit_rhs(double t, const double* y, double* f) = 0;
  virtual void jacobian_times(const double* v, double* jv) = 0;
  // Prepare an approximation of (I - gamma J)^{-1}; preconditioner_solve applies it.
  virtual void setup_preconditioner(double gamma) = 0;
  virtual void preconditioner_solve(const double* r, double* z, double gamma) = 0;
};

enum class Method {
  ark324,  // ARK3(2)4L[2]SA (Kennedy & Carpenter 2003): third order, embedded second order
  euler,   // IMEX Euler, ARS(1,1,1) (Ascher, Ruuth & Spiteri 1997): first order, one solve
};

struct IntegratorSettings {
  Method method = Method::ark324;
  bool adaptive = false;    // false: fixed steps of `fixed_step` (0: one step per advance)
  double fixed_step = 0;    // s
  double rtol = 1e-6;       // relative tolerance (adaptive error control; Krylov tolerance always)
  double atol = 1e-9;       // absolute tolerance, in the unknowns' units (m/s)
  long max_steps = 100000;  // per advance
};

struct IntegratorStats {
  long steps = 0;
  long rhs_explicit = 0;
  long rhs_implicit = 0;
  long linear_iterations = 0;
  long preconditioner_setups = 0;
  long error_test_failures = 0;
};

class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  // Advances y from t to t + dt. The method restarts at t (a one-step method keeps no history),
  // so the result depends only on (t, dt, y, initial step): restarts are exact.
  // `mean` (may be null) receives the method's own time average of y over [t, t + dt],
  //   mean = sum_k (h_k / dt) sum_i b_i Y_ki   (internal steps k, stages Y_ki, implicit weights b),
  // so that for f_I affine in y the integrator applied exactly dt f_I(mean) (constant part aside):
  // the impulse of any linear term (drag, wall shear) follows from it to round-off. Without a
  // mean the adapter may compute y more accurately for very stiff steps (ArkodeIntegrator.cpp).
  virtual void advance(double t, double dt, double* y, double* mean = nullptr) = 0;
  // Nodes and weights (t_ki, (h_k / dt) b_i) of that average in the last advance; they sum to 1.
  // Time-dependent forcing (the lid) averages with them as the method applied it.
  struct Node {
    double t, w;
  };
  virtual const std::vector<Node>& quadrature() const = 0;
  // What the last advance did to a unit constant force against a linear decay: for
  // dy/dt = -lambda y + 1 from y = 0, the method's own y at the end and its time average (as in
  // `mean`), in s. Exact for any lambda >= 0, so a pressure correction can be scaled by exactly
  // the response the integrator gives a force held over the step (VansSolver's projection).
  struct Response {
    double end, mean;
  };
  virtual Response response(double lambda) const = 0;
  // The same for n rates at once (each entry with the bits of response(lambda[f])).
  virtual void responses(const double* lambda, std::size_t n, double* end, double* mean) const = 0;
  virtual const IntegratorStats& stats() const = 0;
  // Last internal step (adaptive mode): the first trial step of the next advance.
  virtual double last_step() const = 0;
  virtual void set_initial_step(double h) = 0;
  virtual const char* method() const = 0;
};

// ARKODE ARKStep with the tables of `s.method`: explicit convection, (ES)DIRK for the rest,
// Krylov (GMRES) linear solves with our preconditioner. Throws InputError("fluid.method") for
// adaptive steps with a method that has no embedded error estimate.
std::unique_ptr<TimeIntegrator> make_arkode_integrator(SplitOde& ode, const IntegratorSettings& s);

}  // namespace bedshear
