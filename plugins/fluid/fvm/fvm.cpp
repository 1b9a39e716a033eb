#include "fvm_solver.hpp"

OVOID_PLUGIN(ovoid::fluid::FvmSolver, "fluid", "fvm", "1.0",
             "finite-volume volume-averaged gas (staggered grid, SIMPLEC, implicit drag, laminar or k-epsilon)")
