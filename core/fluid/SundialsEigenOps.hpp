#pragma once
// Part of the SUNDIALS adapter (ArkodeIntegrator.cpp): the serial vector's hot operations done
// with Eigen, whose reductions and updates are vectorised (the library's own are plain scalar
// loops). A vector created from one prepared here, and every clone of it, uses them.
#include <nvector/nvector_serial.h>

namespace bedshear {

void use_eigen_ops(N_Vector v);

}  // namespace bedshear
