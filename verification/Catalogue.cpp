// The one list of verification cases. Each case is a function in its module's folder.
#include "verification/Catalogue.hpp"

namespace bedshear::verify {

// Declarations, grouped by module (each defined in verification/<module>/).
CaseResult gci_celik_example(const Options&);

std::vector<CaseEntry> catalogue() {
  return {
      {"gci_celik", "GCI tool on the worked example of Celik et al. (2008)", gci_celik_example},
  };
}

}  // namespace bedshear::verify
