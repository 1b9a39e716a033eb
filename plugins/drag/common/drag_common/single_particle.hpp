// One particle handed to a drag law the way the kernel does it (a store with
// one type, a batch of one): used by `ovoid drag` and by the drag tests.
// Also turns K back into the drag coefficient C_D = 2 F / (rho_f |u-v|^2 A_ref),
// A_ref = pi d_v^2 / 4, F = K |u - v|.
#pragma once
#include <cmath>
#include <cstdint>

#include "drag_common/closures.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/particles.hpp"

namespace ovoid::drag {

struct SingleParticle {
  ParticleStore store;
  // Semi-axes (m); the slip makes angle_rad with body axis a (x'), in the x'-y' plane.
  SingleParticle(double a, double b, double c, double density = 1000) {
    store.types.push_back(ParticleType::make("probe", a, b, c, density));
    store.add(0, Vec3{});
  }
  const ParticleType& type() const { return store.types[0]; }

  // Slip speed (m/s) giving the particle Reynolds number re at this porosity.
  double slip_for(double re, double porosity, const GasProperties& gas) const {
    return re * gas.viscosity / (gas.density * type().d_v * porosity);
  }

  // K (kg/s) for slip speed along the direction at angle_rad from body axis a.
  double k(const DragLaw& law, double slip_speed, double angle_rad, double porosity,
           const GasProperties& gas, Quat orientation = {}, DragTally* tally = nullptr) const {
    const Vec3 dir_body{std::cos(angle_rad), std::sin(angle_rad), 0};
    const Vec3 slip = slip_speed * rotate(orientation, dir_body);
    return single_particle_drag(law, DragContext{&store, gas}, 0, orientation, slip, porosity, tally);
  }

  // C_D defined back from the force at Reynolds number re (> 0).
  double cd(const DragLaw& law, double re, double angle_rad, double porosity,
            const GasProperties& gas) const {
    const double w = slip_for(re, porosity, gas);
    const double force = k(law, w, angle_rad, porosity, gas) * w;
    const double area = 0.25 * pi * type().d_v * type().d_v;
    return 2 * force / (gas.density * w * w * area);
  }
};

}  // namespace ovoid::drag
