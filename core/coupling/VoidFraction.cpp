#include "coupling/VoidFraction.hpp"

#include <algorithm>
#include <cmath>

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

VoidFraction::VoidFraction(const Params& p, System& sys) {
  CouplingState& s = coupling_state(sys);
  const std::string& k = p.text("kernel");
  if (k == "divided")
    s.kernel = std::make_unique<VoidFractionDivided>();
  else if (k == "gaussian")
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

void VoidFraction::before_fluid(System& sys) {
  FluidField& f = *sys.fluid;
  const GrainWeights& w = grain_weights(sys);
  const std::vector<double>& vol = cell_volumes(sys);
  const std::vector<double> solid = solid_volume(sys.grains, w, f.grid.cells());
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

void VoidFraction::probe(const System&, std::map<std::string, double>& out) const {
  out["void_fraction/min_alpha"] = min_alpha_;
  out["void_fraction/solid_volume_error"] = solid_error_;
}

void VoidFraction::save(StateWriter& w) const {
  // alpha of the last fluid step becomes alpha_prev of the next one after a restart.
  w.put("void_fraction/alpha", last_alpha_);
}

void VoidFraction::load(const StateReader& r) {
  if (r.has("void_fraction/alpha")) restored_ = r.get_real("void_fraction/alpha");
}

}  // namespace bedshear
