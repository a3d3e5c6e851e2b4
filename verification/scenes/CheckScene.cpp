// Checks the output of a scene in this folder, run through `bedshear run`, against its analytic
// reference, printing what it measured:
//   check_scene buoyancy OUTPUT_FOLDER     F_fp,z = rho_f V_p g on every grain, within 1 %
//   check_scene settled_bed OUTPUT_FOLDER  floor load = -M g within 0.1 %; momentum budget
//   check_scene frozen_bed OUTPUT_FOLDER   slip velocity at the bed surface, model A, 1 %
// Exit status 0 when the reference holds, 1 when not, 2 on bad arguments.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"

namespace {

using namespace bedshear;

constexpr double kG = 9.81, kRhoGrain = 2500, kRhoLiquid = 931;  // as in the scenes

double volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

bool report(const std::string& what, double measured, double bound) {
  const bool ok = std::fabs(measured) <= bound;
  std::cout << fmt::format("{:<58} {:>11.3e}  (bound {:.1e})  {}\n", what, measured, bound,
                           ok ? "ok" : "FAILED");
  return ok;
}

// Archimedes: the liquid's force on each held grain in still liquid is rho_f V_p g upwards.
bool buoyancy(const std::string& folder) {
  const Snapshot s = read_snapshot(list_snapshots(folder).back());
  double worst = 0, side = 0;
  for (std::size_t i = 0; i < s.grains.radius.size(); ++i) {
    const double archimedes = kRhoLiquid * volume(s.grains.radius[i]) * kG;
    const Vec3& F = s.grains.force_fluid.at(i);
    worst = std::max(worst, std::fabs(F.z / archimedes - 1));
    side = std::max(side, std::hypot(F.x, F.y) / archimedes);
  }
  bool ok = report("max |F_fp,z / (rho_f V_p g) - 1| over the grains", worst, 0.01);
  ok &= report("max |F_fp,x, F_fp,y| / (rho_f V_p g)", side, 0.01);
  return ok;
}

// The floor carries the settled bed's weight; the grains' momentum has changed by their
// weight's impulse minus the walls' impulses.
bool settled_bed(const std::string& folder) {
  const Snapshot s = read_snapshot(list_snapshots(folder).back());
  double M = 0;
  for (double r : s.grains.radius) M += kRhoGrain * volume(r);
  const h5::File f = h5::File::open((std::filesystem::path(folder) / "timeseries.h5").string());
  auto column = [&](const std::string& name) { return f.read_real("timeseries/" + name); };
  const auto t = column("time"), floor = column("wall_force/floor/z");
  const auto p = column("momentum/grains_z");
  const double T = t.back() - t.front();
  double walls = 0;
  for (const char* w : {"floor", "lid"})
    walls += column(std::string("wall_force/") + w + "/impulse_z").back();
  bool ok = report("floor load / (M g) + 1 at the end", floor.back() / (M * kG) + 1, 1e-3);
  ok &= report("(momentum change + M g T + wall impulses) / (M g T)",
               (p.back() - p.front() + M * kG * T + walls) / (M * kG * T), 1e-9);
  return ok;
}

// Couette over a uniform porous layer of held grains, one per cell of the lower half: in the
// bed alpha = 1 - V_p / V_cell and beta = 3 pi mu d / V_cell (Stokes), lambda^2 = beta /
// (alpha mu); model A's slip velocity U_s = U_lid / (1 + lambda (H - h_b) coth(lambda h_b)).
bool frozen_bed(const std::string& folder) {
  constexpr double kMu = 0.651, kLid = 0.05;  // as in the scene
  const std::string last = list_snapshots(folder).back();
  const Snapshot s = read_snapshot(last);
  const h5::File snap = h5::File::open(last);
  const double H = s.box_hi.z - s.box_lo.z;
  const double dz = H / static_cast<double>(snap.attribute_int("fluid", "nz"));
  const double cell = (s.box_hi.x - s.box_lo.x) * (s.box_hi.y - s.box_lo.y) * dz;
  const double d = 2 * s.grains.radius.at(0), hb = dz * static_cast<double>(s.grains.radius.size());
  const double alpha = 1 - volume(0.5 * d) / cell;
  const double beta = 3 * std::numbers::pi * kMu * d / cell;
  const double lambda = std::sqrt(beta / (alpha * kMu));
  const double us = kLid / (1 + lambda * (H - hb) / std::tanh(lambda * hb));
  const h5::File f = h5::File::open((std::filesystem::path(folder) / "timeseries.h5").string());
  const double measured = f.read_real("timeseries/fluid_velocity/0/x").back();
  std::cout << fmt::format(
      "alpha {:.4f}, lambda h_b {:.4f}, U_s model A {:.5g} m/s, measured "
      "{:.5g} m/s\n",
      alpha, lambda * hb, us, measured);
  return report("U_s / U_s(model A) - 1", measured / us - 1, 0.01);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: check_scene buoyancy|settled_bed|frozen_bed OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string which = argv[1], folder = argv[2];
  try {
    if (which == "buoyancy") return buoyancy(folder) ? 0 : 1;
    if (which == "settled_bed") return settled_bed(folder) ? 0 : 1;
    if (which == "frozen_bed") return frozen_bed(folder) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "check_scene: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "check_scene: no check named '" << which << "'\n";
  return 2;
}
