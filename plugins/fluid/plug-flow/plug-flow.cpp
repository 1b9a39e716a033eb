#include "plug_flow_solver.hpp"

OVOID_PLUGIN(ovoid::fluid::PlugFlow, "fluid", "plug-flow", "1.0",
             "prescribed 1-D gas flow along z; pressure from the layer momentum balance")
