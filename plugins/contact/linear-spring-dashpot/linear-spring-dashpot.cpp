// Plugin entry of the linear-spring-dashpot contact model (see linear_spring_dashpot_model.hpp).
#include "linear_spring_dashpot_model.hpp"

OVOID_PLUGIN(ovoid::contact::linear::LinearSpringDashpot, "contact", "linear-spring-dashpot", "1.0.0",
             "Linear spring-dashpot with restitution damping, Coulomb friction and rolling friction")
