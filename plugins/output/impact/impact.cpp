// Registers the impact writer (ImpactWriter in impact_writer.cpp).
#include "impact_writer.hpp"

OVOID_PLUGIN(ovoid::output::ImpactWriter, "output", "impact", "1.0.0",
             "Collision figures: contact time, max overlap and force, rebound velocity and spin "
             "and displacement of one particle")
