// The only file that speaks SUNDIALS: ARKODE's ARKStep with SPGMR and user preconditioning.
#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "common/Error.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace bedshear {

namespace {

class Arkode final : public TimeIntegrator {
 public:
  Arkode(SplitOde& ode, const IntegratorSettings& s) : ode_(ode), set_(s) {
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(static_cast<sunindextype>(ode.size()), ctx_);
    N_VConst(0.0, y_);
    mem_ = ARKStepCreate(ode.has_explicit() ? fe : nullptr, fi, 0.0, y_, ctx_);
    if (!mem_) throw NumericalError("fluid: ARKStepCreate failed");
    ARKStepSetErrHandlerFn(mem_, quiet, this);
    ARKStepSetUserData(mem_, this);
    check(ARKStepSStolerances(mem_, s.rtol, s.atol), "ARKStepSStolerances");
    if (ode.has_explicit())
      check(ARKStepSetTableNum(mem_, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ARK324L2SA_ERK_4_2_3),
            "ARKStepSetTableNum");
    else
      check(ARKStepSetTableNum(mem_, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ERK_NONE),
            "ARKStepSetTableNum");
    ls_ = SUNLinSol_SPGMR(y_, SUN_PREC_RIGHT, 30, ctx_);
    check(ARKStepSetLinearSolver(mem_, ls_, nullptr), "ARKStepSetLinearSolver");
    check(ARKStepSetPreconditioner(mem_, psetup, psolve), "ARKStepSetPreconditioner");
    check(ARKStepSetJacTimes(mem_, nullptr, jtimes), "ARKStepSetJacTimes");
    check(ARKStepSetLinear(mem_, 0), "ARKStepSetLinear");  // affine f_I, constant Jacobian
    // f_I at a stage solution follows from the stage equation: saves one f_I per stage.
    check(ARKStepSetDeduceImplicitRhs(mem_, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
    check(ARKStepSetMaxNumSteps(mem_, s.max_steps), "ARKStepSetMaxNumSteps");
  }
  ~Arkode() override {
    ARKStepFree(&mem_);
    SUNLinSolFree(ls_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }

  void advance(double t, double dt, double* y) override {
    const auto n = static_cast<sunindextype>(ode_.size());
    std::copy(y, y + n, N_VGetArrayPointer(y_));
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
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n, y);

    long v = 0, e = 0, i = 0;
    ARKStepGetNumSteps(mem_, &v), stats_.steps += v;
    ARKStepGetNumRhsEvals(mem_, &e, &i), stats_.rhs_explicit += e, stats_.rhs_implicit += i;
    ARKStepGetNumLinIters(mem_, &v), stats_.linear_iterations += v;
    ARKStepGetNumPrecEvals(mem_, &v), stats_.preconditioner_setups += v;
    ARKStepGetNumErrTestFails(mem_, &v), stats_.error_test_failures += v;
    if (set_.adaptive) ARKStepGetLastStep(mem_, &h0_);
  }
  const IntegratorStats& stats() const override { return stats_; }
  double last_step() const override { return h0_; }
  void set_initial_step(double h) override { h0_ = h; }
  const char* method() const override {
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
