// Frozen bed: plane Couette flow over a fixed, uniform porous layer of grains (Stokes drag,
// centre-cell void fraction, so alpha and beta are exactly uniform in the bed cells). Steady,
// with lambda^2 = beta / (alpha mu) in the bed (0 < z < h_b) and a clear liquid above:
//   u = A sinh(lambda z) in the bed, u = U_s + G (z - h_b) above, u(H) = U_lid.
// The interface condition depends on the viscous term. Model A, alpha div(tau) (the paper's and
// this code's): tau is continuous, u'(h_b-) = u'(h_b+), so
//   U_s = U_lid / (1 + lambda (H - h_b) coth(lambda h_b)).
// CFDEM's div(alpha tau): alpha u' is continuous, U_s = U_lid / (1 + alpha lambda (H - h_b)
// coth(lambda h_b)). The slip velocity at the bed surface on three grids, its GCI (Celik et al.
// 2008) and the extrapolated value tell which one the solver solves.
#include <cmath>
#include <numbers>

#include "analysis/Gci.hpp"
#include "coupling/Drag.hpp"
#include "coupling/VoidFraction.hpp"
#include "fluid/FluidEffect.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/CouplingScene.hpp"

namespace bedshear::verify {

namespace {

constexpr double kMu = 0.651, kH = 0.008, kHb = 0.004, kLid = 0.05, kD = 0.002, kPhi = 0.1;
constexpr int kFinest = 32;  // cells in z of the finest grid; one grain per finest bed cell

struct BedRun {
  double slip = 0;   // u at z = h_b, m/s
  double alpha = 0;  // in the bed
  double beta = 0;   // in the bed, N s/m^4
  double l2 = 0;     // relative L2 error of the profile against model A
  double wall = 0;
};

double model_a_profile(double z, double lambda, double us) {
  if (z <= kHb) return us * std::sinh(lambda * z) / std::sinh(lambda * kHb);
  return us + (kLid - us) * (z - kHb) / (kH - kHb);
}

BedRun run_bed(int nz, double t_end) {
  Timer timer;
  System sys;
  // In-plane spacing so that one grain per finest layer gives solid fraction kPhi.
  const double vp = std::numbers::pi / 6 * kD * kD * kD;
  const double dz_f = kH / kFinest;
  const double s = std::sqrt(vp / (kPhi * dz_f));
  periodic_box(sys, {s, s, kH}, kLid);
  sys.clock.dt = 1e-4;
  sys.clock.coupling_interval = 10;
  for (int k = 0; k < kFinest / 2; ++k) {
    sys.grains.add(k, {0.5 * s, 0.5 * s, (k + 0.5) * dz_f}, kD, 2500, 0);
    sys.grains.fixed.back() = 1;
  }
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(
      make_effect<FluidEffect>(sys, {{"cells", cells(1, 1, nz)}, {"convection", false}}));
  effects.push_back(
      make_effect<VoidFraction>(sys, {{"kernel", std::string("centre")}, {"alpha_min", 0.05}}));
  effects.push_back(make_effect<Drag>(sys, {{"law", std::string("stokes")}}));
  Simulation sim(std::move(sys), std::move(effects));
  while (sim.system().clock.time < t_end - 1e-9) sim.step();
  const FluidField& f = *sim.system().fluid;
  BedRun r;
  const int kb = nz / 2;  // first cell above the bed
  r.slip = 0.5 * (f.u[f.grid.index(0, 0, kb - 1)].x + f.u[f.grid.index(0, 0, kb)].x);
  r.alpha = f.alpha[f.grid.index(0, 0, 0)];
  r.beta = f.beta[f.grid.index(0, 0, 0)];
  const double lambda = std::sqrt(r.beta / (r.alpha * kMu));
  const double us = kLid / (1 + lambda * (kH - kHb) / std::tanh(lambda * kHb));
  double e2 = 0, n2 = 0;
  for (int k = 0; k < nz; ++k) {
    const double ref = model_a_profile(f.grid.zc(k), lambda, us);
    e2 += std::pow(f.u[f.grid.index(0, 0, k)].x - ref, 2);
    n2 += ref * ref;
  }
  r.l2 = std::sqrt(e2 / n2);
  r.wall = timer.seconds();
  return r;
}

}  // namespace

CaseResult frozen_bed(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "frozen_bed";
  r.summary =
      "Couette flow (H = 8 mm, U_lid = 50 mm/s) over a fixed uniform porous layer (h_b = 4 mm, "
      "2 mm grains, solid fraction 0.1, Stokes drag): slip velocity at the bed surface on "
      "three grids against the model-A solution u = A sinh(lambda z) in the bed, linear above, "
      "with tau continuous at the surface; the div(alpha tau) value is shown for contrast.";
  const double t_end = opt.quick ? 0.3 : 0.6;
  const int grids[3] = {kFinest, kFinest / 2, kFinest / 4};
  BedRun runs[3];
  for (int g = 0; g < 3; ++g) runs[g] = run_bed(grids[g], t_end);
  const double alpha = runs[0].alpha, beta = runs[0].beta;
  const double lambda = std::sqrt(beta / (alpha * kMu));
  const double coth = 1 / std::tanh(lambda * kHb);
  const double us_a = kLid / (1 + lambda * (kH - kHb) * coth);
  const double us_b = kLid / (1 + alpha * lambda * (kH - kHb) * coth);
  const double h[3] = {kH / grids[0], kH / grids[1], kH / grids[2]};
  const double phi[3] = {runs[0].slip, runs[1].slip, runs[2].slip};
  const GciResult gc = gci(h, phi);

  Table t("Slip velocity at the bed surface",
          {"cells in z", "dz [mm]", "U_s [mm/s]", "error vs model A [%]", "profile L2 error [%]",
           "wall [s]"});
  for (int g = 2; g >= 0; --g)
    t.add_row({static_cast<long long>(grids[g]), h[g] * 1e3, phi[g] * 1e3,
               100 * (phi[g] / us_a - 1), 100 * runs[g].l2, runs[g].wall});
  r.tables.push_back(t);
  Table s("Analytic references and GCI", {"quantity", "value"});
  s.add_row({std::string("alpha in the bed"), alpha});
  s.add_row({std::string("lambda h_b"), lambda * kHb});
  s.add_row({std::string("U_s model A, alpha div(tau) [mm/s]"), us_a * 1e3});
  s.add_row({std::string("U_s div(alpha tau) [mm/s]"), us_b * 1e3});
  s.add_row({std::string("GCI status"), to_string(gc.status)});
  s.add_row({std::string("apparent order p"), gc.p});
  s.add_row({std::string("U_s extrapolated [mm/s]"), gc.phi_ext * 1e3});
  s.add_row({std::string("GCI_fine [%]"), 100 * gc.gci_fine});
  r.tables.push_back(s);
  r.checks.push_back({"U_s finest grid vs model A", phi[0], us_a, 0.01, true,
                      "analytic, tau continuous at the bed surface"});
  r.checks.push_back({"U_s extrapolated vs model A", gc.phi_ext, us_a, 0.002, true,
                      "analytic, tau continuous at the bed surface"});
  r.checks.push_back({"apparent order of U_s", gc.p, 2.0, 0.5, false, "second-order scheme"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
