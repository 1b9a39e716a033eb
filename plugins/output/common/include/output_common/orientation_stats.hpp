// Angular distribution of body axis a (the seed's Figure 5) and the
// orientation tensor Q = <3/2 a (x) a - 1/2 I>.
//
// Longitude alpha of axis a projected on a plane: X-O-Y and X-O-Z measure it
// from +X, Y-O-Z from +Y, counter-clockwise towards the second axis. Axis a
// and -a are one orientation, so alpha is folded to [0, 180) deg and each
// particle counts once; the rose plot draws every bin at alpha and alpha + 180.
// A projection shorter than 1e-9 (axis a within 1e-9 rad of the plane's
// normal) has no longitude: it is counted in normal_to(plane), not in a bin.
// Bin k holds [k w, (k+1) w); a longitude within 1e-9 bins below an edge
// counts above it (round-off of axis-aligned orientations: +Y lands at 90 deg,
// not just below).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid::output {

enum class Plane { xoy = 0, xoz = 1, yoz = 2 };
constexpr std::array<Plane, 3> all_planes = {Plane::xoy, Plane::xoz, Plane::yoz};
const char* plane_name(Plane p);         // "X-O-Y" ...
const char* plane_column(Plane p);       // "xoy" ...
const char* plane_zero_axis(Plane p);    // "+X" or "+Y": where alpha = 0
const char* plane_quarter_axis(Plane p); // where alpha = 90 deg

// Longitude in [0, 180) deg of the projection of unit vector a on the plane,
// or a negative value when the projection vanishes.
double folded_longitude_deg(Vec3 a, Plane p);

class OrientationStats {
 public:
  // bin_degrees must divide 180 (checked by the writer).
  explicit OrientationStats(double bin_degrees);

  void add(Vec3 unit_axis_a);  // one particle
  void clear();

  double bin_degrees() const { return bin_degrees_; }
  std::size_t bins() const { return counts_[0].size(); }
  const std::vector<std::uint64_t>& counts(Plane p) const { return counts_[static_cast<int>(p)]; }
  std::uint64_t normal_to(Plane p) const { return normal_[static_cast<int>(p)]; }
  std::uint64_t samples() const { return samples_; }

  // Eigenvalues of Q, largest first (they sum to 0). The largest is the order
  // parameter S: 1 all parallel, 0 isotropic, 1/4 spread evenly in one plane.
  std::array<double, 3> q_eigenvalues() const;
  Vec3 mean_abs_axis() const;  // <|a_x|>, <|a_y|>, <|a_z|>

  // Binary, for a checkpoint; load throws std::runtime_error for counts of
  // another bin width.
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  double bin_degrees_;
  std::array<std::vector<std::uint64_t>, 3> counts_;
  std::array<std::uint64_t, 3> normal_{};
  std::array<double, 6> aa_sum_{};  // sums of a_x a_x, a_y a_y, a_z a_z, a_x a_y, a_x a_z, a_y a_z
  Vec3 abs_sum_;
  std::uint64_t samples_ = 0;
};

}  // namespace ovoid::output
