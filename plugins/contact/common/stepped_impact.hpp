// How well a time step resolves a contact: a head-on impact of a law's
// non-dimensional normal force, integrated as the kernel's step does it, so a
// model can choose dt = auto by the restitution it must meet and tell a user
// what a given dt costs in restitution.
//
// The kernel's step (docs/stability.md): half kick, drift, the contact force
// from the drifted overlap and the half-step velocity, half kick; a contact
// exists while the drifted overlap is > 0. The impact is scaled to unit
// approach speed; `accel(x, v)` is the law's acceleration at overlap x and
// overlap rate v > 0 closing, and `contact_time` its undamped contact time in
// the same units. Where in a step the contact begins changes the rebound, so
// each figure is the lowest and highest over 32 evenly spread start offsets.
#pragma once
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "ovoid/contact.hpp"

namespace ovoid::contact {

struct ReboundError {
  double low = 0, high = 0;  // (rebound speed / e) - 1, lowest and highest over the start offsets
  double worst() const { return std::max(std::abs(low), std::abs(high)); }
};

template <class Accel>
double stepped_rebound(Accel accel, double h, double start_offset) {
  double x = -start_offset * h, v = 1, a = 0;
  bool touched = false;
  for (int s = 0; s < 1000000; ++s) {
    v += 0.5 * h * a;
    x += v * h;
    if (x > 0) {
      a = accel(x, v);
      touched = true;
    } else {
      if (touched) return -v;  // separated: no more force
      a = 0;
    }
    v += 0.5 * h * a;
  }
  return 0;  // never separated (overdamped)
}

template <class Accel>
ReboundError stepped_restitution_error(Accel accel, double contact_time, double restitution,
                                       double steps_per_contact) {
  const int offsets = 32;
  const double h = contact_time / steps_per_contact;
  ReboundError r{1e300, -1e300};
  for (int k = 0; k < offsets; ++k) {
    const double err = stepped_rebound(accel, h, (k + 0.5) / offsets) / restitution - 1;
    r.low = std::min(r.low, err);
    r.high = std::max(r.high, err);
  }
  return r;
}

// Fewest steps per (undamped) contact from a ladder, at least `min_steps`,
// whose restitution error stays within `tolerance`; the ladder's top when
// none does (its error is then above the tolerance).
template <class Accel>
double steps_for_restitution(Accel accel, double contact_time, double restitution, double tolerance,
                             double min_steps) {
  double n = min_steps;
  for (double s : {50.0, 60.0, 70.0, 80.0, 100.0, 120.0, 150.0, 200.0, 250.0, 300.0, 400.0}) {
    if (s < min_steps) continue;
    n = s;
    if (stepped_restitution_error(accel, contact_time, restitution, s).worst() <= tolerance) break;
  }
  return n;
}

// The restitution error at 3 ... 50 steps per contact, for TimeStepLimit.
template <class Accel>
std::vector<RestitutionErrorPoint> restitution_error_table(Accel accel, double contact_time, double restitution) {
  std::vector<RestitutionErrorPoint> t;
  for (double s : {3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 30.0, 50.0}) {
    const ReboundError e = stepped_restitution_error(accel, contact_time, restitution, s);
    t.push_back({s, e.low, e.high});
  }
  return t;
}

}  // namespace ovoid::contact
