// Ellipsoid geometry. Areas use Carlson's symmetric elliptic integrals
// (B. C. Carlson, Numer. Algorithms 10 (1995) 13-26, duplication theorem):
// unlike Legendre's form they need no ordering of the semi-axes and stay
// accurate as the ellipsoid approaches a sphere or a spheroid.
#include "ovoid/shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ovoid::shape {
namespace {

constexpr double pi = 3.14159265358979323846;
// Relative tolerance of the duplication iterations; the fifth-order series
// that ends them makes the error ~ tol^6, far below double round-off.
constexpr double carlson_tol = 1e-3;

void check_semi_axes(double a, double b, double c) {
  for (double s : {a, b, c}) {
    if (!(std::isfinite(s) && s > 0)) {
      std::ostringstream msg;
      msg << "ellipsoid semi-axes must be finite and > 0 m; got a = " << a << ", b = " << b
          << ", c = " << c;
      throw std::invalid_argument(msg.str());
    }
  }
}

Vec3 unit_direction(Vec3 d, const char* what) {
  const double n = norm(d);
  if (!(std::isfinite(n) && n > 0))
    throw std::invalid_argument(std::string(what) +
                                " must be a finite, non-zero vector (body frame)");
  return d / n;
}

// R_F(x, y, z) = 1/2 int_0^inf dt / sqrt((t+x)(t+y)(t+z)); x, y, z >= 0, at most one 0.
double carlson_rf(double x, double y, double z) {
  const double a0 = (x + y + z) / 3;
  const double q = std::max({std::abs(a0 - x), std::abs(a0 - y), std::abs(a0 - z)}) / carlson_tol;
  double am = a0, scale = 1;  // scale = 4^-m
  while (scale * q > std::abs(am)) {
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sx * sz + sy * sz;
    x = 0.25 * (x + lambda); y = 0.25 * (y + lambda); z = 0.25 * (z + lambda);
    am = 0.25 * (am + lambda);
    scale *= 0.25;
  }
  // am - x = 4^-m (a0 - x0): the deviations that the series expands in.
  const double X = (am - x) / am, Y = (am - y) / am, Z = -(X + Y);
  const double e2 = X * Y - Z * Z, e3 = X * Y * Z;
  return (1 - e2 / 10 + e3 / 14 + e2 * e2 / 24 - 3 * e2 * e3 / 44) / std::sqrt(am);
}

// R_D(x, y, z) = 3/2 int_0^inf dt / ((t+z) sqrt((t+x)(t+y)(t+z))); z > 0.
double carlson_rd(double x, double y, double z) {
  const double a0 = (x + y + 3 * z) / 5;
  const double q = std::max({std::abs(a0 - x), std::abs(a0 - y), std::abs(a0 - z)}) / carlson_tol;
  double am = a0, scale = 1, sum = 0;
  while (scale * q > std::abs(am)) {
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sx * sz + sy * sz;
    sum += scale / (sz * (z + lambda));
    x = 0.25 * (x + lambda); y = 0.25 * (y + lambda); z = 0.25 * (z + lambda);
    am = 0.25 * (am + lambda);
    scale *= 0.25;
  }
  const double X = (am - x) / am, Y = (am - y) / am, Z = -(X + Y) / 3;
  const double xy = X * Y, z2 = Z * Z;
  const double e2 = xy - 6 * z2, e3 = (3 * xy - 8 * z2) * Z, e4 = 3 * (xy - z2) * z2,
               e5 = xy * z2 * Z;
  const double series = 1 - 3 * e2 / 14 + e3 / 6 + 9 * e2 * e2 / 88 - 3 * e4 / 22 -
                        9 * e2 * e3 / 52 + 3 * e5 / 26;
  return scale * series / (am * std::sqrt(am)) + 3 * sum;
}

// R_G(x, y, z) = 1/(4 pi) int over the unit sphere of sqrt(x s1^2 + y s2^2 + z s3^2).
// 2 R_G = z R_F - (x-z)(y-z) R_D / 3 + sqrt(xyz)/z, with z the middle value so
// that (x-z)(y-z) <= 0 and no term cancels (Carlson 1995, Eq. 1.5).
double carlson_rg(double x, double y, double z) {
  double v[3] = {x, y, z};
  std::sort(v, v + 3);
  // Values below 1e-200 of the largest change R_G by less than 1e-190 of
  // itself; as zeros they cannot overflow R_D (~ 1/mid). R_G(0, 0, z) = sqrt(z)/2.
  const double hi = v[2], lo = v[0] < 1e-200 * hi ? 0 : v[0], mid = v[1] < 1e-200 * hi ? 0 : v[1];
  if (mid == 0) return 0.5 * std::sqrt(hi);
  return 0.5 * (mid * carlson_rf(lo, hi, mid) - (lo - mid) * (hi - mid) * carlson_rd(lo, hi, mid) / 3 +
                std::sqrt(lo * hi / mid));
}

// Eigenvalues l1 >= l2 > 0 of D^-2 restricted to the plane normal to unit d:
// their sum is tr(D^-2) - d.D^-2 d and their product det(D^-2) (d.D^2 d).
void transverse_eigenvalues(double a, double b, double c, Vec3 d, double& l1, double& l2) {
  const double ia = 1 / (a * a), ib = 1 / (b * b), ic = 1 / (c * c);
  const double sum = ia * (1 - d.x * d.x) + ib * (1 - d.y * d.y) + ic * (1 - d.z * d.z);
  const double prod = ia * ib * ic * (a * a * d.x * d.x + b * b * d.y * d.y + c * c * d.z * d.z);
  const double half = 0.5 * sum;
  const double disc = std::sqrt(std::max(0.0, half * half - prod));
  l1 = half + disc;
  l2 = prod / l1;  // from the product: no cancellation for the small root
}

}  // namespace

double volume(double a, double b, double c) {
  check_semi_axes(a, b, c);
  return 4.0 / 3.0 * pi * a * b * c;
}

double volume_equivalent_diameter(double a, double b, double c) {
  check_semi_axes(a, b, c);
  const double abc = a * b * c;
  if (std::isnormal(abc) && std::isfinite(abc)) return 2 * std::cbrt(abc);
  return 2 * std::cbrt(a) * std::cbrt(b) * std::cbrt(c);  // abc beyond the doubles, d_v within them
}

double surface_area(double a, double b, double c) {
  check_semi_axes(a, b, c);
  // R_G is homogeneous of degree 1/2: scale by the largest semi-axis so that
  // 1/a^2 cannot overflow or underflow for any physical size.
  const double s = std::max({a, b, c}), m = std::min({a, b, c});
  if (s > 1e100 * m) {
    // (s/m)^2 would overflow: S = 4 pi (abc/m) R_G((m/a)^2, (m/b)^2, (m/c)^2),
    // every argument <= 1 (abc/m, the product of the other two semi-axes).
    const double x = m / a, y = m / b, z = m / c;
    return 4 * pi * (a * b / m) * c * carlson_rg(x * x, y * y, z * z);
  }
  const double x = s / a, y = s / b, z = s / c;
  return 4 * pi * (a / s) * (b / s) * (c / s) * carlson_rg(x * x, y * y, z * z) * s * s;
}

double surface_area_thomsen(double a, double b, double c) {
  check_semi_axes(a, b, c);
  constexpr double p = 1.6075;
  const double ap = std::pow(a, p), bp = std::pow(b, p), cp = std::pow(c, p);
  const double area = 4 * pi * std::pow((ap * bp + ap * cp + bp * cp) / 3, 1 / p);
  if (std::isnormal(area) && std::isfinite(area)) return area;
  // the powers left the doubles: the same with the semi-axes over the largest
  const double s = std::max({a, b, c});
  const double as = std::pow(a / s, p), bs = std::pow(b / s, p), cs = std::pow(c / s, p);
  return 4 * pi * s * s * std::pow((as * bs + as * cs + bs * cs) / 3, 1 / p);
}

double sphericity(double a, double b, double c) {
  check_semi_axes(a, b, c);
  if (a == b && b == c) return 1.0;  // exact, not 1 - ulp: drag laws are steep at phi = 1
  const double dv = volume_equivalent_diameter(a, b, c), area = surface_area(a, b, c);
  const double phi = pi * dv * dv / area;
  if (!(std::isnormal(phi) && std::isnormal(area) && std::isfinite(area) && std::isnormal(dv * dv))) {
    // d_v^2 or the area beyond the doubles: phi does not depend on the size
    const double s = std::max({a, b, c});
    if (s != 1) return sphericity(a / s, b / s, c / s);
  }
  return std::min(1.0, phi);  // round-off can exceed 1 by ulps
}

double projected_area(double a, double b, double c, Vec3 d_body) {
  check_semi_axes(a, b, c);
  const Vec3 d = unit_direction(d_body, "projection direction");
  const double q = d.x * d.x / (a * a) + d.y * d.y / (b * b) + d.z * d.z / (c * c);
  const double area = pi * a * b * c * std::sqrt(q);
  if (std::isfinite(area) && std::isnormal(area)) return area;
  // 1/a^2 or abc beyond the doubles: pi sqrt((bc d_x)^2 + (ac d_y)^2 + (ab d_z)^2), over the largest semi-axis
  const double s = std::max({a, b, c}), as = a / s, bs = b / s, cs = c / s;
  return pi * s * s * std::hypot(bs * cs * d.x, as * cs * d.y, as * bs * d.z);
}

double mean_longitudinal_projected_area(double a, double b, double c, Vec3 flow_dir_body) {
  check_semi_axes(a, b, c);
  const Vec3 d = unit_direction(flow_dir_body, "flow direction");
  double l1 = 0, l2 = 0;
  transverse_eigenvalues(a, b, c, d, l1, l2);
  // Mean over the circle of pi abc sqrt(l1 cos^2 + l2 sin^2) = 4 abc R_G(0, l1, l2).
  const double area = 4 * a * b * c * carlson_rg(0.0, l1, l2);
  if (std::isfinite(area) && std::isnormal(area)) return area;
  // 1/a^2 beyond the doubles: the eigenvalues of (D/s)^-2 for s each of the
  // semi-axes in turn, a term of zero weight left out (inf * 0 is NaN), and
  // R_G(0, l1, l2) = R_G(0, l1', l2') / s.
  for (double scale : {a, b, c}) {
    const auto term = [](double weight, double x) { return weight == 0 ? 0.0 : weight * x; };
    const double ia = (scale / a) * (scale / a), ib = (scale / b) * (scale / b), ic = (scale / c) * (scale / c);
    const double sum = term(1 - d.x * d.x, ia) + term(1 - d.y * d.y, ib) + term(1 - d.z * d.z, ic);
    const double prod = term(d.x * d.x, ib * ic) + term(d.y * d.y, ia * ic) + term(d.z * d.z, ia * ib);
    const double half = 0.5 * sum, disc = std::sqrt(std::max(0.0, half * half - prod));
    const double k1 = half + disc, k2 = k1 > 0 ? prod / k1 : 0;
    const double scaled = 4 * (a * b / scale) * c * carlson_rg(0.0, k1, k2);
    if (std::isfinite(scaled) && std::isnormal(scaled)) return scaled;
  }
  return area;
}

double crosswise_sphericity(double a, double b, double c, Vec3 flow_dir_body) {
  const double dv = volume_equivalent_diameter(a, b, c);
  return 0.25 * pi * dv * dv / projected_area(a, b, c, flow_dir_body);
}

double lengthwise_sphericity(double a, double b, double c, Vec3 flow_dir_body) {
  const double dv = volume_equivalent_diameter(a, b, c);
  const double side = 0.5 * surface_area(a, b, c) -
                      mean_longitudinal_projected_area(a, b, c, flow_dir_body);
  return 0.25 * pi * dv * dv / side;
}

double bounding_radius(double a, double b, double c) {
  check_semi_axes(a, b, c);
  return std::max({a, b, c});
}

Vec3 principal_inertia(double mass, double a, double b, double c) {
  check_semi_axes(a, b, c);
  if (!(std::isfinite(mass) && mass >= 0)) {
    std::ostringstream msg;
    msg << "particle mass must be finite and >= 0 kg; got " << mass;
    throw std::invalid_argument(msg.str());
  }
  return {mass * (b * b + c * c) / 5, mass * (a * a + c * c) / 5, mass * (a * a + b * b) / 5};
}

}  // namespace ovoid::shape
