// Plugin entry of the hertz-mindlin contact model (see hertz_mindlin_model.hpp).
#include "hertz_mindlin_model.hpp"

OVOID_PLUGIN(ovoid::contact::hertz::HertzMindlin, "contact", "hertz-mindlin", "1.0.0",
             "Hertz-Mindlin with the seed's Table 1 damping, Coulomb limit and rolling friction")
