target_sources(bedshear_verification PRIVATE StabilityScan.cpp HardDem.cpp HardCoupling.cpp)
foreach(name hard_stiff_drag hard_damping_kept hard_damping_clipped hard_small_cells
             hard_light_grains hard_overlap hard_resuspension hard_lid hard_alpha_floor)
  bedshear_verification_case(${name})
endforeach()
