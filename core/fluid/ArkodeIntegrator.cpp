// The only file that speaks SUNDIALS: ARKODE's ARKStep with SPGMR and user preconditioning.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "common/Error.hpp"
#include "fluid/SundialsEigenOps.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace bedshear {

namespace {

// IMEX Euler as an additive pair, ARS(1,1,1): stage 1 is y_n, stage 2 backward Euler for f_I
// with f_E(y_n) explicit; y_{n+1} is stage 2. No embedding: fixed steps only.
struct EulerTables {
  ARKodeButcherTable implicit = nullptr, explicit_ = nullptr;
  EulerTables() {
    double c[2] = {0, 1}, ai[4] = {0, 0, 0, 1}, bi[2] = {0, 1}, ae[4] = {0, 0, 1, 0},
           be[2] = {1, 0};
    implicit = ARKodeButcherTable_Create(2, 1, 0, c, ai, bi, nullptr);
    explicit_ = ARKodeButcherTable_Create(2, 1, 0, c, ae, be, nullptr);
  }
  ~EulerTables() {
    ARKodeButcherTable_Free(implicit);
    ARKodeButcherTable_Free(explicit_);
  }
  EulerTables(const EulerTables&) = delete;
  EulerTables& operator=(const EulerTables&) = delete;
};

class Arkode final : public TimeIntegrator {
 public:
  Arkode(SplitOde& ode, const IntegratorSettings& s) : ode_(ode), set_(s) {
    if (s.method == Method::euler && s.adaptive)
      throw InputError("fluid.method", "euler has no error estimate to adapt its steps with",
                       "use method = \"ark324\" with integrator = \"adaptive\", or fixed steps");
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(static_cast<sunindextype>(ode.size()), ctx_);
    N_VConst(0.0, y_);
    use_eigen_ops(y_);  // before anything clones it
    yn_ = N_VClone(y_);
    stage_sum_ = N_VClone(y_);
    mean_ = N_VClone(y_);
    mem_ = ARKStepCreate(ode.has_explicit() ? fe : nullptr, fi, 0.0, y_, ctx_);
    if (!mem_) throw NumericalError("fluid: ARKStepCreate failed");
    ARKStepSetErrHandlerFn(mem_, quiet, this);
    // Lagrange dense output needs no right-hand side at the step ends (Hermite costs two more
    // f_E + f_I per step); nothing here reads dense output.
    check(ARKStepSetInterpolantType(mem_, ARK_INTERP_LAGRANGE), "ARKStepSetInterpolantType");
    ARKStepSetUserData(mem_, this);
    check(ARKStepSStolerances(mem_, s.rtol, s.atol), "ARKStepSStolerances");
    const bool ex = ode.has_explicit();
    if (s.method == Method::euler) {
      check(ARKStepSetTables(mem_, 1, 0, euler_.implicit, ex ? euler_.explicit_ : nullptr),
            "ARKStepSetTables");
    } else {
      check(ARKStepSetTableNum(mem_, ARKODE_ARK324L2SA_DIRK_4_2_3,
                               ex ? ARKODE_ARK324L2SA_ERK_4_2_3 : ARKODE_ERK_NONE),
            "ARKStepSetTableNum");
    }
    ARKodeButcherTable bi = nullptr, be = nullptr;
    check(ARKStepGetCurrentButcherTables(mem_, &bi, &be), "ARKStepGetCurrentButcherTables");
    c_.assign(bi->c, bi->c + bi->stages);
    b_.assign(bi->b, bi->b + bi->stages);
    for (int i = 0; i < bi->stages; ++i) a_.emplace_back(bi->A[i], bi->A[i] + bi->stages);
    stiffly_accurate_ = true;
    for (int i = 0; i < bi->stages; ++i)
      stiffly_accurate_ = stiffly_accurate_ && bi->A[bi->stages - 1][i] == bi->b[i];
    check(ARKStepSetPostprocessStageFn(mem_, stage_done), "ARKStepSetPostprocessStageFn");
    check(ARKStepSetPostprocessStepFn(mem_, step_done), "ARKStepSetPostprocessStepFn");
    ls_ = SUNLinSol_SPGMR(y_, SUN_PREC_RIGHT, 30, ctx_);
    check(ARKStepSetLinearSolver(mem_, ls_, nullptr), "ARKStepSetLinearSolver");
    check(ARKStepSetPreconditioner(mem_, psetup, psolve), "ARKStepSetPreconditioner");
    check(ARKStepSetJacTimes(mem_, nullptr, jtimes), "ARKStepSetJacTimes");
    check(ARKStepSetLinear(mem_, 0), "ARKStepSetLinear");  // affine f_I, constant Jacobian
    check(ARKStepSetMaxNumSteps(mem_, s.max_steps), "ARKStepSetMaxNumSteps");
  }
  ~Arkode() override {
    ARKStepFree(&mem_);
    N_VDestroy(yn_);
    N_VDestroy(stage_sum_);
    N_VDestroy(mean_);
    SUNLinSolFree(ls_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }

  void advance(double t, double dt, double* y, double* mean) override {
    const auto n = static_cast<sunindextype>(ode_.size());
    std::copy(y, y + n, N_VGetArrayPointer(y_));
    // With a mean requested, f_I is evaluated at each stage solution: then y_{n+1} - y_n =
    // h sum b_i f(Y_i) holds to round-off, which the exact exchange relies on. Without, f_I is
    // deduced from the stage equation, which keeps the Krylov residual out of y_{n+1}: better for
    // steps far beyond the viscous time (there f_I(Y) amplifies it by h |J|).
    const bool deduce = mean == nullptr;
    if (deduce != deduce_)
      check(ARKStepSetDeduceImplicitRhs(mem_, deduce ? SUNTRUE : SUNFALSE),
            "ARKStepSetDeduceImplicitRhs");
    deduce_ = deduce;
    N_VScale(1.0, y_, yn_);
    N_VConst(0.0, mean_);
    nodes_.clear();
    steps_.clear();
    tn_ = t;
    dt_ = dt;
    seen_.assign(c_.size(), false);
    check(ARKStepReInit(mem_, ode_.has_explicit() ? fe : nullptr, fi, t, y_), "ARKStepReInit");
    check(ARKStepSetStopTime(mem_, t + dt), "ARKStepSetStopTime");
    if (set_.adaptive) {
      check(ARKStepSetFixedStep(mem_, 0.0), "ARKStepSetFixedStep");
      if (h0_ > 0) check(ARKStepSetInitStep(mem_, std::min(h0_, dt)), "ARKStepSetInitStep");
    } else {
      const double h = set_.fixed_step > 0 ? dt / std::ceil(dt / set_.fixed_step - 1e-9) : dt;
      check(ARKStepSetFixedStep(mem_, h), "ARKStepSetFixedStep");
    }
    double tret = t;
    check(ARKStepEvolve(mem_, t + dt, y_, &tret, ARK_NORMAL), "ARKStepEvolve");
    // The result is the last step's own solution (step_done keeps it), not what Evolve returns
    // at the stop time: that is the dense-output interpolant, of degree 0 (a mean of the two
    // ends) for a first-order table.
    std::copy(N_VGetArrayPointer(yn_), N_VGetArrayPointer(yn_) + n, y);
    if (mean) std::copy(N_VGetArrayPointer(mean_), N_VGetArrayPointer(mean_) + n, mean);

    long v = 0, e = 0, i = 0;
    ARKStepGetNumSteps(mem_, &v), stats_.steps += v;
    ARKStepGetNumRhsEvals(mem_, &e, &i), stats_.rhs_explicit += e, stats_.rhs_implicit += i;
    ARKStepGetNumLinIters(mem_, &v), stats_.linear_iterations += v;
    ARKStepGetNumPrecEvals(mem_, &v), stats_.preconditioner_setups += v;
    ARKStepGetNumErrTestFails(mem_, &v), stats_.error_test_failures += v;
    if (set_.adaptive) ARKStepGetLastStep(mem_, &h0_);
  }
  const IntegratorStats& stats() const override { return stats_; }
  const std::vector<Node>& quadrature() const override { return nodes_; }
  Response response(double lambda) const override {
    Response r{0, 0};
    responses(&lambda, 1, &r.end, &r.mean);
    return r;
  }
  void responses(const double* lambda, std::size_t n, double* end, double* mean) const override {
    // Each step solves (I + z A) Y = y 1 + h c (A lower triangular: forward substitution), for
    // every rate in turn within a stage so that the loops run over contiguous rates.
    const std::size_t s = c_.size();
    std::fill(end, end + n, 0.0);
    std::fill(mean, mean + n, 0.0);
    stage_scratch_.resize(s * n);
    double* Y = stage_scratch_.data();
    for (double h : steps_) {
      for (std::size_t i = 0; i < s; ++i)
        for (std::size_t f = 0; f < n; ++f) {
          const double z = lambda[f] * h;
          double rhs = end[f] + h * c_[i];
          for (std::size_t j = 0; j < i; ++j) rhs -= z * a_[i][j] * Y[j * n + f];
          Y[i * n + f] = rhs / (1 + z * a_[i][i]);
        }
      for (std::size_t f = 0; f < n; ++f) {
        double bY = 0;
        for (std::size_t i = 0; i < s; ++i) bY += b_[i] * Y[i * n + f];
        mean[f] += (h / dt_) * bY;
        end[f] += h * (1 - lambda[f] * bY);
      }
    }
  }
  double last_step() const override { return h0_; }
  void set_initial_step(double h) override { h0_ = h; }
  const char* method() const override {
    if (set_.method == Method::euler)
      return ode_.has_explicit() ? "ARKODE ARKStep IMEX Euler ARS(1,1,1), SPGMR"
                                 : "ARKODE ARKStep backward Euler, SPGMR";
    return ode_.has_explicit() ? "ARKODE ARKStep IMEX ARK3(2)4L[2]SA, SPGMR"
                               : "ARKODE ARKStep ESDIRK ARK3(2)4L[2]SA, SPGMR";
  }

 private:
  static Arkode& self(void* p) { return *static_cast<Arkode*>(p); }
  static int fe(sunrealtype t, N_Vector y, N_Vector f, void* p) {
    self(p).ode_.explicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(f));
    return 0;
  }
  static int fi(sunrealtype t, N_Vector y, N_Vector f, void* p) {
    self(p).ode_.implicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(f));
    return 0;
  }
  static int jtimes(N_Vector v, N_Vector jv, sunrealtype, N_Vector, N_Vector, void* p, N_Vector) {
    self(p).ode_.jacobian_times(N_VGetArrayPointer(v), N_VGetArrayPointer(jv));
    return 0;
  }
  static int psetup(sunrealtype, N_Vector, N_Vector, sunbooleantype, sunbooleantype* jcur,
                    sunrealtype gamma, void* p) {
    self(p).ode_.setup_preconditioner(gamma);
    *jcur = SUNTRUE;
    return 0;
  }
  static int psolve(sunrealtype, N_Vector, N_Vector, N_Vector r, N_Vector z, sunrealtype gamma,
                    sunrealtype, int, void* p) {
    self(p).ode_.preconditioner_solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z), gamma);
    return 0;
  }
  // Stage bookkeeping for the time average. A stage is known by its time t_n + c_i h; a stage at
  // or before the last one seen starts a new attempt of the step (the previous one failed).
  static int stage_done(sunrealtype t, N_Vector y, void* p) {
    Arkode& a = self(p);
    sunrealtype h = 0;
    ARKStepGetCurrentStep(a.mem_, &h);
    std::size_t i = 0;
    for (std::size_t k = 1; k < a.c_.size(); ++k)
      if (std::abs(t - (a.tn_ + a.c_[k] * h)) < std::abs(t - (a.tn_ + a.c_[i] * h))) i = k;
    const bool restart =
        std::find(a.seen_.begin() + static_cast<long>(i), a.seen_.end(), true) != a.seen_.end();
    if (restart || h != a.h_) {
      a.seen_.assign(a.c_.size(), false);
      N_VConst(0.0, a.stage_sum_);
    }
    a.h_ = h;
    a.seen_[i] = true;
    N_VLinearSum(1.0, a.stage_sum_, a.b_[i], y, a.stage_sum_);
    return 0;
  }
  static int step_done(sunrealtype t, N_Vector y, void* p) {
    Arkode& a = self(p);
    // Stages ARKODE may not report: an explicit first stage is y_n, the last stage of a stiffly
    // accurate table is y_{n+1}. Any other unreported stage would make the average wrong.
    const std::size_t s = a.c_.size();
    if (!a.seen_[0]) N_VLinearSum(1.0, a.stage_sum_, a.b_[0], a.yn_, a.stage_sum_);
    if (s > 1 && !a.seen_[s - 1]) {
      if (!a.stiffly_accurate_) return a.unreported(s - 1);
      N_VLinearSum(1.0, a.stage_sum_, a.b_[s - 1], y, a.stage_sum_);
    }
    for (std::size_t i = 1; i + 1 < s; ++i)
      if (!a.seen_[i] && a.b_[i] != 0) return a.unreported(i);
    if (std::none_of(a.seen_.begin(), a.seen_.end(), [](bool b) { return b; }))
      ARKStepGetCurrentStep(a.mem_, &a.h_);
    const double w = a.h_ / a.dt_;
    a.steps_.push_back(a.h_);
    N_VLinearSum(1.0, a.mean_, w, a.stage_sum_, a.mean_);
    for (std::size_t i = 0; i < a.c_.size(); ++i)
      if (a.b_[i] != 0) a.nodes_.push_back({a.tn_ + a.c_[i] * a.h_, w * a.b_[i]});
    a.tn_ = t;
    N_VScale(1.0, y, a.yn_);
    a.seen_.assign(a.c_.size(), false);
    N_VConst(0.0, a.stage_sum_);
    return 0;
  }
  int unreported(std::size_t i) {
    last_error_ = "stage " + std::to_string(i) + " was not reported: no time average";
    return -1;
  }
  static void quiet(int, const char*, const char* fn, char* msg, void* p) {
    self(p).last_error_ = std::string(fn) + ": " + msg;
  }
  void check(int flag, const char* what) {
    if (flag >= 0) return;
    char* name = ARKStepGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    const std::string flag_name = name ? name : "?";
    std::free(name);
    throw NumericalError(std::string("fluid: ") + what + " failed (" + flag_name + ")" +
                         (last_error_.empty() ? "" : ": " + last_error_));
  }

  SplitOde& ode_;
  IntegratorSettings set_;
  EulerTables euler_;
  std::vector<double> c_, b_;           // implicit nodes and weights
  std::vector<std::vector<double>> a_;  // implicit stage matrix
  mutable std::vector<double> stage_scratch_;
  std::vector<double> steps_;  // accepted steps of the last advance
  std::vector<bool> seen_;     // stages of the current attempt
  bool stiffly_accurate_ = false;
  bool deduce_ = false;  // ARKODE's default
  N_Vector yn_ = nullptr, stage_sum_ = nullptr, mean_ = nullptr;
  std::vector<Node> nodes_;
  double tn_ = 0, dt_ = 0, h_ = 0;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  IntegratorStats stats_;
  double h0_ = 0;
  std::string last_error_;
};

}  // namespace

std::unique_ptr<TimeIntegrator> make_arkode_integrator(SplitOde& ode, const IntegratorSettings& s) {
  return std::make_unique<Arkode>(ode, s);
}

}  // namespace bedshear
