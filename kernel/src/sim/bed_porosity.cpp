#include "sim/bed_porosity.hpp"

#include <algorithm>
#include <cmath>

namespace ovoid {

namespace {
// Half extent of the ellipsoid along world axis k: sqrt(e_k^T R S^2 R^T e_k), m.
double half_extent(const ParticleType& t, Quat q, int k) {
  const Vec3 ax = rotate(q, Vec3{t.a, 0, 0}), ay = rotate(q, Vec3{0, t.b, 0}), az = rotate(q, Vec3{0, 0, t.c});
  return std::sqrt(ax[k] * ax[k] + ay[k] * ay[k] + az[k] * az[k]);
}

// An ellipsoid's volume along any axis is distributed as a ball's: density
// (3/4)(1 - t^2) over t in [-1, 1] (t in half extents from the centre).
// Antiderivatives of that density times 1 and times t.
double moment0(double t) { return 0.75 * (t - t * t * t / 3); }
double moment1(double t) { return 0.75 * (t * t / 2 - t * t * t * t / 4); }

// Part of the volume of a body centred at c with half extent h under the
// window that rises linearly from 0 at a to 1 at b (a step at a when a = b).
double under_rising_ramp(double c, double h, double a, double b) {
  const double ta = std::clamp((a - c) / h, -1.0, 1.0), tb = std::clamp((b - c) / h, -1.0, 1.0);
  double part = moment0(1) - moment0(tb);  // beyond b: weight 1
  if (tb > ta) part += ((c - a) * (moment0(tb) - moment0(ta)) + h * (moment1(tb) - moment1(ta))) / (b - a);
  return part;
}
}  // namespace

double BedRegion::volume() const {
  double v = 1;
  for (int k = 0; k < 3; ++k) v *= std::max(0.0, hi[k] - lo[k]);
  return v;
}

MotionSums motion_sums(const ParticleStore& p, std::size_t n, double floor) {
  MotionSums s;
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    const Vec3 wb = rotate_inverse(p.orientation[i], p.angular_velocity[i]);
    s.kinetic_energy += 0.5 * t.mass * norm2(p.velocity[i]) +
                        0.5 * (t.inertia.x * wb.x * wb.x + t.inertia.y * wb.y * wb.y + t.inertia.z * wb.z * wb.z);
    s.speed2 += norm2(p.velocity[i]);
    s.height += p.position[i].z - floor;
  }
  return s;
}

double bed_height(const ParticleStore& p, double floor) {
  if (p.size() == 0) return 0;
  double sum = 0;
  for (const auto& x : p.position) sum += x.z - floor;
  return 2 * sum / static_cast<double>(p.size());
}

BedRegion bed_porosity_region(const ParticleStore& p, const Box& box, double height) {
  double dmax = 0;
  for (const auto& t : p.types) dmax = std::max(dmax, t.d_v);
  BedRegion r;
  r.lo = box.lo;
  r.hi = box.hi;
  for (int k = 0; k < 2; ++k) {
    r.bounded[k] = !box.periodic[k];
    if (box.periodic[k]) continue;
    r.lo[k] += dmax;
    r.hi[k] -= dmax;
  }
  r.lo.z = box.lo.z + dmax;
  r.hi.z = box.lo.z + height - dmax;
  for (int k = 0; k < 3; ++k)
    if (r.hi[k] <= r.lo[k]) r.hi[k] = r.lo[k];  // empty
  // Faces ramp over the particles' mean extent along each axis.
  const Vec3 sum = half_extent_sums(p, p.size());
  for (int k = 0; k < 3; ++k) r.ramp[k] = p.size() ? sum[k] / static_cast<double>(p.size()) : 0.0;
  return r;
}

Vec3 half_extent_sums(const ParticleStore& p, std::size_t n) {
  Vec3 sum;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) sum[k] += half_extent(p.types[p.type[i]], p.orientation[i], k);
  return sum;
}

double porosity_in_region(const ParticleStore& p, const BedRegion& r) {
  const double volume = r.volume();
  if (!(volume > 0)) return -1;
  return 1 - solid_in_region(p, r, p.size()) / volume;
}

double solid_in_region(const ParticleStore& p, const BedRegion& r, std::size_t n) {
  double solid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    const Vec3 x = p.position[i];
    double fraction = 1;
    for (int k = 0; k < 3 && fraction > 0; ++k) {
      if (!r.bounded[k]) continue;
      const double h = half_extent(t, p.orientation[i], k);
      const double ramp = std::clamp(r.ramp[k], 0.0, 0.5 * (r.hi[k] - r.lo[k]));
      if (x[k] - h >= r.lo[k] + ramp && x[k] + h <= r.hi[k] - ramp) continue;  // weight 1 throughout
      // Window = rising ramp at lo + falling ramp at hi - 1 (the ramps do not overlap).
      const double rising = under_rising_ramp(x[k], h, r.lo[k] - ramp, r.lo[k] + ramp);
      const double falling = 1 - under_rising_ramp(x[k], h, r.hi[k] - ramp, r.hi[k] + ramp);
      fraction *= std::max(0.0, rising + falling - 1);
    }
    solid += t.volume * fraction;
  }
  return solid;
}

double bed_porosity(const ParticleStore& p, const Box& box, double height) {
  return porosity_in_region(p, bed_porosity_region(p, box, height));
}

}  // namespace ovoid
