// Registers the orientation writer (OrientationWriter in orientation_writer.cpp).
#include "orientation_writer.hpp"

OVOID_PLUGIN(ovoid::output::OrientationWriter, "output", "orientation", "1.0.0",
             "angular distributions of particle axis a on X-O-Y, X-O-Z, Y-O-Z (CSV + SVG roses) "
             "and the orientation order parameter")
