// Figures of a fluidized bed read from its pressure drop against the
// superficial gas velocity (seed Figures 2-3): the bed's buoyant weight per
// floor area W, the branches of a velocity ramp, the curve binned by
// velocity, and the minimum fluidization velocity U_mf where the fixed-bed
// line meets the fluidized plateau. Shared by summary.json and the report
// writer so that both give the same numbers from the same samples.
// docs/fluidization.md describes the method and its fit ranges.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ovoid/particles.hpp"

namespace ovoid {

// W = sum over the owned particles of (m - rho_g V) g / A, in Pa: the weight
// less the buoyancy of the gas, per floor area A (m^2). This is the
// frictional pressure drop across a fully fluidized bed (the fluid solvers'
// `pressure_drop` is the inlet pressure less the gas's own hydrostatic head).
// 0 when A or g is not positive.
double buoyant_weight_per_area(const ParticleStore& particles, double gas_density, double gravity,
                               double floor_area);

// Which way the velocity went into each sample: up since the previous
// sample, down, or held (equal, and the first sample).
enum class VelocityBranch { rising, falling, held };
std::vector<VelocityBranch> velocity_branches(const std::vector<double>& velocity);
const char* branch_name(VelocityBranch b);

// Samples of one branch: velocity, pressure_drop_per_weight and bed height
// (any of which may hold NaN where not known; such samples are skipped).
struct BranchSamples {
  std::vector<double> velocity, pressure_drop_per_weight, bed_height;
};
// The samples of `which` among all (same length vectors).
BranchSamples branch_samples(const std::vector<double>& velocity, const std::vector<double>& pressure_drop_per_weight,
                             const std::vector<double>& bed_height, VelocityBranch which);

// Samples binned by velocity in bins [k w, (k+1) w): mean and population
// standard deviation of dP/W and of the bed height per bin, and the bin's mean
// velocity. Bins without a finite sample are left out.
struct VelocityBin {
  double velocity = 0;            // mean velocity of the bin's samples, m/s
  double pressure_drop_per_weight = 0, pressure_drop_per_weight_std = 0;
  double bed_height = 0, bed_height_std = 0;  // m; NaN when no sample had one
  std::size_t samples = 0;
};
std::vector<VelocityBin> bin_by_velocity(const BranchSamples& s, double bin_width);

// A bin width giving about `bins` bins up to the largest velocity (0 when
// there is no positive velocity).
double velocity_bin_width(const std::vector<double>& velocity, int bins = 20);

// U_mf by the intersection of two curves fitted to one branch's samples
// (sorted by velocity): below a split, the fixed bed in the form of Ergun's
// equation, dP/W = a U + b U^2 (least squares through the origin; a line
// when b comes out 0); above it, the fluidized plateau dP/W = P (the mean).
// The split is the one of least total squared residual with at least
// `min_points` (3 or more) samples on each side; U_mf is the smallest positive
// U with a U + b U^2 = P. `found` is false (with `reason`) when there are too
// few samples, the plateau is below `min_plateau` (the bed did not fluidize
// on this branch), the two pieces leave more than 0.9 of the squared
// residual of the fixed-bed form alone over the whole branch (no plateau), or
// the curve does not reach the plateau within the sampled velocities.
struct MinimumFluidization {
  bool found = false;
  std::string reason;
  double u_mf = 0;                       // m/s
  double fixed_bed_linear = 0;           // a, (dP/W) per m/s
  double fixed_bed_quadratic = 0;        // b, (dP/W) per (m/s)^2
  double plateau = 0, plateau_std = 0;   // P and the spread of the samples about it
  double fixed_bed_from = 0, fixed_bed_to = 0;  // velocities of the fixed-bed fit, m/s
  double plateau_from = 0, plateau_to = 0;      // velocities of the plateau fit, m/s
  std::size_t fixed_bed_samples = 0, plateau_samples = 0;
};
MinimumFluidization fit_minimum_fluidization(const std::vector<double>& velocity,
                                             const std::vector<double>& pressure_drop_per_weight,
                                             std::size_t min_points = 3, double min_plateau = 0.7);

}  // namespace ovoid
