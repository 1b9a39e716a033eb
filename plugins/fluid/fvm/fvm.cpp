#include "fvm_solver.hpp"

OVOID_PLUGIN(ovoid::fluid::FvmSolver, "fluid", "fvm", "1.0",
             "finite-volume volume-averaged gas (staggered grid, SIMPLEC with the pressure by PETSc KSP or Eigen, "
             "implicit drag, laminar or k-epsilon)")
