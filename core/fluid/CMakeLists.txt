# Volume-averaged Navier-Stokes on a staggered grid; SUNDIALS appears only in the adapter
# (ArkodeIntegrator.cpp and its vector operations, SundialsEigenOps.cpp).
add_library(bedshear_fluid MacLayout.cpp InterleavedLdlt.cpp PeriodicXSolver.cpp MacOperators.cpp PoissonOperator.cpp Projection.cpp
            SmoothedModePreconditioner.cpp PoissonStencil.cpp
            Convection.cpp ViscousStencil.cpp ArkodeIntegrator.cpp SundialsEigenOps.cpp
            VansSolver.cpp SolverFailure.cpp
            FluidEffect.cpp)
add_library(bedshear::fluid ALIAS bedshear_fluid)
target_link_libraries(bedshear_fluid PUBLIC bedshear::sim Eigen3::Eigen
                      PRIVATE SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                              SUNDIALS::sunlinsolspgmr_shared bedshear_warnings)
# The interleaved mode solves: selects instead of branches (no trapping) and no contraction, so
# that every instruction set gives the bits of Eigen's solve per mode.
set_source_files_properties(InterleavedLdlt.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-trapping-math;-ffp-contract=off")
