# coupling: void fraction, fluid forces on grains and the momentum exchange with the liquid.
add_library(bedshear_coupling
  CouplingState.cpp
  GrainWeights.cpp
  GrainSamples.cpp
  BoundVoidFraction.cpp
  VoidFractionCentre.cpp
  VoidFractionDivided.cpp
  VoidFractionKernelGaussian.cpp
  DragLaw.cpp
  SelfInducedBalachandar2019.cpp
  VoidFraction.cpp
  Drag.cpp
  DragAnswer.cpp
  PressureGradientForce.cpp
  ViscousForce.cpp
  VirtualMass.cpp)
add_library(bedshear::coupling ALIAS bedshear_coupling)
target_link_libraries(bedshear_coupling PUBLIC bedshear::sim PRIVATE fmt::fmt bedshear_warnings)
