// The one list of verification cases. Each case is a function in its module's folder.
#include "verification/Catalogue.hpp"

namespace bedshear::verify {

// Declarations, grouped by module (each defined in verification/<module>/).
CaseResult gci_celik_example(const Options&);
// coupling
CaseResult settling_sphere(const Options&);
CaseResult buoyancy(const Options&);
CaseResult frozen_bed(const Options&);
CaseResult exchange_momentum(const Options&);

std::vector<CaseEntry> catalogue() {
  return {
      {"gci_celik", "GCI tool on the worked example of Celik et al. (2008)", gci_celik_example},
      {"settling_sphere", "One grain settling: Stokes + added mass, drag law, cell size", settling_sphere},
      {"buoyancy", "Grains resting in still liquid feel rho_f V_p g", buoyancy},
      {"frozen_bed", "Couette over a fixed porous layer: slip velocity, model A, GCI", frozen_bed},
      {"exchange_momentum", "Momentum budget of grains and liquid with the staggered solver",
       exchange_momentum},
  };
}

}  // namespace bedshear::verify
