#include "coupling/VoidFraction.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/Error.hpp"
#include "coupling/BoundVoidFraction.hpp"
#include "coupling/CouplingState.hpp"
#include "coupling/VoidFractionCentre.hpp"
#include "coupling/VoidFractionDivided.hpp"
#include "coupling/VoidFractionKernelGaussian.hpp"

namespace bedshear {

SectionSchema VoidFraction::schema() {
  return {"void_fraction",
          "Void fraction of the liquid from the grains; every coupling term then samples the "
          "fluid and spreads its reaction with the same kernel.",
          {choice("kernel", {"divided", "gaussian", "centre"},
                  "divided: CFDEM's 29 satellite points; gaussian: smooth, mesh-independent "
                  "(Capecelatro & Desjardins 2013); centre: whole grain in the cell of its centre")
               .def(std::string("divided")),
           real("width", "", "gaussian: standard deviation of the kernel in grain diameters")
               .def(0.5)
               .range(0.1, 5),
           real("alpha_min", "",
                "lowest void fraction; excess solid volume moves to neighbouring cells")
               .def(0.3)
               .range(0.01, 0.9)},
          {"fluid"}};
}

namespace {

// The divided kernel puts 1/29 of a grain at each satellite point, so alpha jumps whenever a
// satellite crosses a face, and continuity turns the jump into a liquid jet of about
// (jump) h / dt_fluid. Measured on the reduced settled bed under the liquid with the implicit
// return flow: a jump of 0.04 (the paper's cells) gives jets of 1-6 m/s, 0.33 (half the paper's
// cells) 6-8 m/s, against 0.1 mm/s with the Gaussian kernel (docs/coupling.md).
constexpr double kMaxSatelliteJump = 0.03;

}  // namespace

std::vector<std::string> VoidFraction::advice(const System& sys) const {
  // Fixed grains never cross a face: the divided kernel is exact for them in any cells.
  const auto& fixed = sys.grains.fixed;
  if (!divided_ || !sys.fluid || std::all_of(fixed.begin(), fixed.end(), [](int f) { return f; }))
    return {};
  const Grid& grid = sys.fluid->grid;
  double cell = grid.volume(0), grain = 0;
  for (int k = 0; k < grid.nz; ++k) cell = std::min(cell, grid.volume(k));
  for (std::size_t i = 0; i < sys.grains.size(); ++i) grain = std::max(grain, sys.grains.volume(i));
  const auto points = static_cast<double>(VoidFractionDivided::unit_offsets().size());
  const double jump = grain / (points * cell);
  if (jump <= kMaxSatelliteJump) return {};
  return {fmt::format(
      "kernel = \"divided\" with cells of {:.3g} mm^3 and grains up to {:.3g} mm^3: one "
      "satellite crossing a face changes alpha by {:.2g}, which the liquid's continuity turns "
      "into jets of metres per second that stir the bed; for bed profiles use kernel = "
      "\"gaussian\" (mesh-independent), or cells of at least {:.3g} mm^3",
      cell * 1e9, grain * 1e9, jump, grain / (points * kMaxSatelliteJump) * 1e9)};
}

VoidFraction::VoidFraction(const Params& p, System& sys) {
  CouplingState& s = coupling_state(sys);
  const std::string& k = p.text("kernel");
  if (k == "divided") {
    s.kernel = std::make_unique<VoidFractionDivided>();
    divided_ = true;
  } else if (k == "gaussian")
    s.kernel = std::make_unique<VoidFractionKernelGaussian>(p.real("width"));
  else if (k == "centre")
    s.kernel = std::make_unique<VoidFractionCentre>();
  else
    throw InputError("void_fraction.kernel", "unknown kernel '" + k + "'",
                     "choose divided, gaussian or centre");
  s.alpha_min = p.real("alpha_min");
  s.bound = true;
  s.weights_step = -1;
}

void VoidFraction::grains_to_cells(System& sys) {
  FluidField& f = *sys.fluid;
  const std::vector<double>& solid = solid_in_cells(sys);
  const std::vector<double>& vol = cell_volumes(sys);
  // alpha_prev: the alpha of the previous fluid step (after a restart: the saved one); none at
  // the first step of a run. Called twice at the first step (initialise, then step): no shift.
  const bool new_step = written_step_ != sys.clock.step;
  bool first = false;
  if (new_step) {
    if (!restored_.empty() && restored_.size() == f.alpha.size()) {
      f.alpha_prev = restored_;
      restored_.clear();
    } else if (written_step_ >= 0) {
      f.alpha_prev = f.alpha;
    } else {
      first = true;
    }
  }
  double total = 0, grid_solid = 0;
  min_alpha_ = 1;
  for (std::size_t c = 0; c < solid.size(); ++c) {
    f.alpha[c] = 1 - solid[c] / vol[c];
    min_alpha_ = std::min(min_alpha_, f.alpha[c]);
    grid_solid += (1 - f.alpha[c]) * vol[c];
  }
  for (std::size_t i = 0; i < sys.grains.size(); ++i) total += sys.grains.volume(i);
  solid_error_ = total > 0 ? std::abs(grid_solid - total) / total : 0;
  if (first) f.alpha_prev = f.alpha;
  written_step_ = sys.clock.step;
  last_alpha_ = f.alpha;
}

void VoidFraction::probe(const System& sys, std::map<std::string, double>& out) const {
  out["void_fraction/min_alpha"] = min_alpha_;
  out["void_fraction/solid_volume_error"] = solid_error_;
  if (sys.coupling) {
    const BoundReport& b = sys.coupling->bound_report;
    out["void_fraction/bound_sweeps"] = b.sweeps;
    out["void_fraction/bound_moved"] = b.moved;
    out["void_fraction/bound_growth"] =
        b.entries_in > 0 ? static_cast<double>(b.entries) / static_cast<double>(b.entries_in) : 1;
    const std::size_t n = sys.coupling->weights.grains();
    out["void_fraction/weights_per_grain"] =
        n > 0 ? static_cast<double>(sys.coupling->weights.cell.size()) / static_cast<double>(n)
              : 0.0;
  }
}

void VoidFraction::save(StateWriter& w) const {
  // alpha of the last fluid step becomes alpha_prev of the next one after a restart.
  w.put("void_fraction/alpha", last_alpha_);
}

void VoidFraction::load(const StateReader& r) {
  if (r.has("void_fraction/alpha")) restored_ = r.get_real("void_fraction/alpha");
}

}  // namespace bedshear
