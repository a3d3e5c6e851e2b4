// The one list of verification cases. Each case is a function in its module's folder.
#include "verification/Catalogue.hpp"

namespace bedshear::verify {

// Declarations, grouped by module (each defined in verification/<module>/).
CaseResult gci_celik_example(const Options&);
// dem
CaseResult hertz_normal(const Options&);
CaseResult restitution(const Options&);
CaseResult hertz_dt_convergence(const Options&);
CaseResult oblique_impact(const Options&);
CaseResult settled_bed(const Options&);
// fluid
CaseResult couette_plane(const Options&);
CaseResult couette_startup(const Options&);
CaseResult duct_box(const Options&);
CaseResult duct_gci(const Options&);
// coupling
CaseResult settling_sphere(const Options&);
CaseResult settling_sphere_steady(const Options&);
CaseResult buoyancy(const Options&);
CaseResult frozen_bed(const Options&);
CaseResult exchange_momentum(const Options&);
CaseResult settled_bed_in_liquid(const Options&);
// hard: the stability suite
CaseResult hard_stiff_drag(const Options&);
CaseResult hard_damping_kept(const Options&);
CaseResult hard_damping_clipped(const Options&);
CaseResult hard_small_cells(const Options&);
CaseResult hard_light_grains(const Options&);
CaseResult hard_overlap(const Options&);
CaseResult hard_resuspension(const Options&);
CaseResult hard_lid(const Options&);
CaseResult hard_alpha_floor(const Options&);

std::vector<CaseEntry> catalogue() {
  return {
      {"gci_celik", "GCI tool on the worked example of Celik et al. (2008)", gci_celik_example},
      {"hertz_normal", "Hertz normal impacts: peak overlap, force, contact time", hertz_normal},
      {"restitution", "Restitution e_out vs e_in at dt = 1e-6 s, force kept and clipped",
       restitution},
      {"hertz_dt_convergence", "Damped Hertz impact: error and cost against the step",
       hertz_dt_convergence},
      {"oblique_impact", "Sliding oblique impacts against rigid-body Coulomb theory",
       oblique_impact},
      {"settled_bed", "Bidisperse bed settled under gravity: energy, escapes, packing",
       settled_bed},
      {"couette_plane", "Plane Couette flow kept and reached to round-off", couette_plane},
      {"couette_startup", "Start-up Couette vs series: time error, order and cost",
       couette_startup},
      {"duct_box", "Paper's box as a lid-driven duct vs series on four meshes", duct_box},
      {"duct_gci", "GCI of the duct study; the lid force reported as not converging", duct_gci},
      {"settling_sphere", "One grain settling: Stokes + added mass, drag law, cell size",
       settling_sphere},
      {"settling_sphere_steady",
       "Two-way settling to the box's steady state, with the self-induced velocity correction",
       settling_sphere_steady},
      {"buoyancy", "Grains resting in still liquid feel rho_f V_p g", buoyancy},
      {"frozen_bed", "Couette over a fixed porous layer: slip velocity, model A, GCI", frozen_bed},
      {"exchange_momentum", "Momentum budget of grains and liquid with the staggered solver",
       exchange_momentum},
      {"settled_bed_in_liquid",
       "The paper's step 2, reduced: a settled bed under the sheared liquid",
       settled_bed_in_liquid},
      {"hard_stiff_drag",
       "Stability: implicit drag in a dense bed (alpha 0.36) under the sheared liquid",
       hard_stiff_drag},
      {"hard_damping_kept", "Stability: e = 0.051 impacts up to 0.9 m/s, end-of-contact force kept",
       hard_damping_kept},
      {"hard_damping_clipped", "Stability: e = 0.051 impacts up to 0.9 m/s, force clipped at zero",
       hard_damping_clipped},
      {"hard_small_cells", "Stability: cells of 0.3 grain, Gaussian kernel; divided refused",
       hard_small_cells},
      {"hard_light_grains", "Stability: grains of rho_f / 2 rising under implicit virtual mass",
       hard_light_grains},
      {"hard_overlap", "Stability: initial overlaps of 20 % of a radius released", hard_overlap},
      {"hard_resuspension", "Stability: dense bed under a lid started at 534 mm/s",
       hard_resuspension},
      {"hard_lid", "Stability: grains pressed against the lid moving at 534 mm/s", hard_lid},
      {"hard_alpha_floor", "Stability: alpha held at its floor by the void-fraction bound",
       hard_alpha_floor},
  };
}

}  // namespace bedshear::verify
