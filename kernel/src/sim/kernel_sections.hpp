// The kernel's own run-file sections, declared once: validation, `ovoid
// describe kernel` and the docs come from these lists.
#pragma once
#include <string>
#include <vector>

#include "ovoid/params.hpp"

namespace ovoid::sections {

// The most steps a run may take: beyond it time, summed step by step, is no
// longer counted reliably (dt near the round-off of end_time), and no run
// would end in a useful time.
constexpr double kMaxSteps = 1e15;

ParamSpecs run();        // [run]
ParamSpecs domain();     // [domain]
ParamSpecs gas();        // [gas]
ParamSpecs type();       // [type.NAME]
ParamSpecs insert();     // [insert.NAME]
ParamSpecs particle();   // [particle.NAME]
ParamSpecs plane();      // [plane.NAME]     a wall anywhere
ParamSpecs cylinder();   // [cylinder.NAME]  a cylindrical wall
ParamSpecs contact();    // [contact]   kernel keys (model) + the model's
ParamSpecs fluid();      // [fluid]     kernel keys + the solver's
ParamSpecs drag();       // [drag]      kernel keys + the law's
ParamSpecs output();     // [output.LABEL] kernel keys + the writer's
ParamSpecs study();      // [study]     quantities of interest for `ovoid study`

// Section names a run file may use (patterns with NAME), for suggestions.
std::vector<std::string> known();
// Merges plugin specs into kernel specs; a plugin key that shadows a kernel key is an error.
ParamSpecs merged(const ParamSpecs& kernel, const ParamSpecs& plugin, const std::string& plugin_name);

}  // namespace ovoid::sections
