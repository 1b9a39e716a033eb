#include "none_solver.hpp"

OVOID_PLUGIN(ovoid::fluid::NoFluid, "fluid", "none", "1.0",
             "no gas: no cells, no drag, no coupling (packing and settling scenes)")
