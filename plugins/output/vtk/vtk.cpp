// Registers the vtk writer (VtkWriter in vtk_writer.cpp).
#include "vtk_writer.hpp"

OVOID_PLUGIN(ovoid::output::VtkWriter, "output", "vtk", "1.0.0",
             "ParaView VTK XML: particles (.vtp with orientation, shape tensor, forces), gas cells "
             "(.vti) and .pvd time collections")
