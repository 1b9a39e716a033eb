// The bed's porosity as summary.json and the series report it, and the
// region it samples. One owner for the measure: monitors and reports call
// these.
#pragma once
#include "ovoid/particles.hpp"
#include "sim/box.hpp"

namespace ovoid {

// An axis-aligned region, m, with soft faces: the window weighs the space
// 1 inside, 0 outside and rises linearly across each face over lo - ramp ..
// lo + ramp (falls over hi - ramp .. hi + ramp), so its volume is that of the
// box lo..hi. ramp 0: hard faces. Along a periodic axis the region is the
// whole period (`bounded` false): every particle's whole volume belongs to it.
struct BedRegion {
  Vec3 lo, hi;
  std::array<bool, 3> bounded{true, true, true};
  Vec3 ramp;  // half width of each face's ramp, m
  double volume() const;  // m^3
};

// Bed height: twice the mean centre height above the floor, m. For a bed of
// uniform density the mean centre height is half the bed height; it does not
// hinge on the few loose particles on top.
double bed_height(const ParticleStore& p, double floor);

// Sums over the particles [0, n): kinetic energy (translation and
// rotation, J), squared speed (m^2/s^2), height above the floor (m).
struct MotionSums {
  double kinetic_energy = 0, speed2 = 0, height = 0;
};
MotionSums motion_sums(const ParticleStore& p, std::size_t n, double floor);

// The region bed_porosity samples: the box, one d_v (largest type) away from
// every wall, from one d_v above the floor to one d_v below bed_height; the
// whole period along periodic axes. Its faces ramp over the particles' mean
// extent along each axis (ramp = mean half extent): on a lattice of touching
// particles that window is the box smoothed over one lattice spacing, and
// any periodic solid fraction averages to its mean under it, wherever the
// faces fall. Empty (volume 0) when the bed is too shallow or narrow for it.
BedRegion bed_porosity_region(const ParticleStore& p, const Box& box, double bed_height);

// Porosity of a region: 1 - (solid volume under the window) / (its volume).
// Each particle's volume under the window is exact along one axis (an
// ellipsoid's volume is distributed along any axis as a ball's); for a
// particle under the ramps of two or more axes (an edge or corner of the
// region) the product of the per-axis parts. Returns -1 for an empty region.
double porosity_in_region(const ParticleStore& p, const BedRegion& region);

// The parts of the two above over particles [0, n) (summed over ranks):
// the sums of the half extents along x, y, z (m) and the solid volume
// within the region, each particle weighted as porosity_in_region does (m^3).
Vec3 half_extent_sums(const ParticleStore& p, std::size_t n);
double solid_in_region(const ParticleStore& p, const BedRegion& region, std::size_t n);

// The bed porosity of summary.json and the series: porosity_in_region over
// bed_porosity_region. -1 when the bed is too shallow for the region.
double bed_porosity(const ParticleStore& p, const Box& box, double bed_height);

}  // namespace ovoid
