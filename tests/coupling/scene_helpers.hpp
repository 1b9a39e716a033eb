// Builds a Simulation from run-file text (the registry lives for the process).
#pragma once
#include <memory>
#include <string>

#include "ovoid/drag.hpp"
#include "sim/simulation.hpp"

namespace ovoid::testing {

std::unique_ptr<Simulation> build_scene(const std::string& run_file_text);
// Steps until the simulated time reaches t (s).
void run_until(Simulation& sim, double t);
// Terminal velocity of particle 0's type and orientation in still gas from the
// drag law alone: K(v) v = (m - rho_f V) g, solved by bisection (m/s).
double terminal_speed(const Simulation& sim, DragLaw& law, double porosity);

}  // namespace ovoid::testing
