#include "output_common/orientation_stats.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "output_common/state_io.hpp"

namespace ovoid::output {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double vanishing_projection = 1e-9;
constexpr double edge_snap = 1e-9;  // in bins

struct PlaneAxes {
  int u, v;  // the plane's first axis (alpha = 0) and second axis (alpha = 90 deg)
};
PlaneAxes axes_of(Plane p) {
  switch (p) {
    case Plane::xoy: return {0, 1};
    case Plane::xoz: return {0, 2};
    case Plane::yoz: return {1, 2};
  }
  return {0, 1};
}
}  // namespace

const char* plane_name(Plane p) {
  static const char* names[] = {"X-O-Y", "X-O-Z", "Y-O-Z"};
  return names[static_cast<int>(p)];
}
const char* plane_column(Plane p) {
  static const char* names[] = {"xoy", "xoz", "yoz"};
  return names[static_cast<int>(p)];
}
const char* plane_zero_axis(Plane p) { return p == Plane::yoz ? "+Y" : "+X"; }
const char* plane_quarter_axis(Plane p) { return p == Plane::xoy ? "+Y" : "+Z"; }

double folded_longitude_deg(Vec3 a, Plane p) {
  const PlaneAxes ax = axes_of(p);
  const double u = a[ax.u], v = a[ax.v];
  if (std::hypot(u, v) < vanishing_projection) return -1;
  double alpha = std::atan2(v, u) * (180.0 / pi);  // (-180, 180]
  if (alpha < 0) alpha += 180;
  if (alpha >= 180) alpha -= 180;
  return alpha;
}

OrientationStats::OrientationStats(double bin_degrees) : bin_degrees_(bin_degrees) {
  const auto n = static_cast<std::size_t>(std::lround(180.0 / bin_degrees));
  for (auto& c : counts_) c.assign(n, 0);
}

void OrientationStats::add(Vec3 a) {
  for (Plane p : all_planes) {
    const double alpha = folded_longitude_deg(a, p);
    const int k = static_cast<int>(p);
    if (alpha < 0) { ++normal_[k]; continue; }
    // Snap to a lower bin edge within edge_snap bins, so an axis along +Y
    // whose round-off gives 89.99999999999999 deg counts at 90; the bin past
    // 180 is 0 again (the same orientation).
    const auto bin = static_cast<std::size_t>(std::floor(alpha / bin_degrees_ + edge_snap)) % bins();
    ++counts_[k][bin];
  }
  aa_sum_[0] += a.x * a.x; aa_sum_[1] += a.y * a.y; aa_sum_[2] += a.z * a.z;
  aa_sum_[3] += a.x * a.y; aa_sum_[4] += a.x * a.z; aa_sum_[5] += a.y * a.z;
  abs_sum_ += Vec3{std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)};
  ++samples_;
}

void OrientationStats::clear() { *this = OrientationStats(bin_degrees_); }

std::array<double, 3> OrientationStats::q_eigenvalues() const {
  if (samples_ == 0) return {0, 0, 0};
  const double n = static_cast<double>(samples_);
  Eigen::Matrix3d aa;
  aa << aa_sum_[0], aa_sum_[3], aa_sum_[4],  //
      aa_sum_[3], aa_sum_[1], aa_sum_[5],    //
      aa_sum_[4], aa_sum_[5], aa_sum_[2];
  const Eigen::Matrix3d q = 1.5 * aa / n - 0.5 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(q, Eigen::EigenvaluesOnly).eigenvalues();
  return {ev[2], ev[1], ev[0]};  // Eigen sorts ascending
}

Vec3 OrientationStats::mean_abs_axis() const {
  return samples_ == 0 ? Vec3{} : abs_sum_ / static_cast<double>(samples_);
}

void OrientationStats::save(std::ostream& out) const {
  state::put(out, bin_degrees_);
  for (const auto& c : counts_) state::put(out, c);
  state::put(out, normal_); state::put(out, aa_sum_); state::put(out, abs_sum_); state::put(out, samples_);
}

void OrientationStats::load(std::istream& in) {
  double width = 0;
  state::get(in, width);
  if (width != bin_degrees_)
    throw std::runtime_error("the saved counts have bins of " + std::to_string(width) + " deg, the run file " +
                             std::to_string(bin_degrees_) + " deg (bin_degrees): restart with the same bins");
  for (auto& c : counts_) {
    const std::size_t n = c.size();
    state::get(in, c);
    if (c.size() != n) throw std::runtime_error("the saved orientation counts are damaged");
  }
  state::get(in, normal_); state::get(in, aa_sum_); state::get(in, abs_sum_); state::get(in, samples_);
}

}  // namespace ovoid::output
