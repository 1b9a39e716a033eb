#include "geometry/cylinder_contact.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace ovoid::geometry {

namespace {
// The part of v across the axis.
Vec3 across(const CylinderWall& w, Vec3 v) { return v - dot(v, w.axis) * w.axis; }

// A unit vector across the axis, for a point on it.
Vec3 any_radial(const CylinderWall& w) {
  const Vec3 trial = std::abs(w.axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 r = across(w, trial);
  return r / norm(r);
}

// |u(s)|^2 = sum gamma_i^2 / (s - h_i)^2 and its derivative's factor
// sum gamma_i^2 / (s - h_i)^3, over the components with gamma_i != 0.
struct Secular {
  Eigen::Vector3d h, gamma;
  double norm2(double s) const {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      if (gamma[i] != 0) sum += gamma[i] * gamma[i] / ((s - h[i]) * (s - h[i]));
    return sum;
  }
  double cubes(double s) const {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      if (gamma[i] != 0) sum += gamma[i] * gamma[i] / ((s - h[i]) * (s - h[i]) * (s - h[i]));
    return sum;
  }
  // The root of psi(s) = 1 / |u(s)| - 1 in (lo, hi), psi rising from
  // below zero at lo to at least zero at hi: Newton (psi is nearly linear
  // in s), kept in the bracket by bisection.
  double root(double lo, double hi) const {
    double s = hi;
    for (int it = 0; it < 100; ++it) {
      const double n2 = norm2(s), n = std::sqrt(n2);
      const double psi = 1 / n - 1;
      if (std::abs(psi) < 1e-15) break;
      (psi < 0 ? lo : hi) = s;
      const double slope = cubes(s) / (n2 * n);  // d psi / d s
      double next = s - psi / slope;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == s || hi - lo <= 1e-16 * std::max(std::abs(hi), 1.0)) break;
      s = next;
    }
    return s;
  }
};

// The unit u of the extremum of |d + B u| (farthest from the axis when
// `farthest`, else nearest), in the body's frame of M's columns.
Eigen::Vector3d extremum(const Eigen::Matrix3d& B, const Eigen::Vector3d& d, bool farthest) {
  const Eigen::Matrix3d H = B.transpose() * B;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
  const Eigen::Matrix3d V = eig.eigenvectors();  // ascending eigenvalues
  Secular f{eig.eigenvalues(), V.transpose() * (B.transpose() * d)};
  const double scale = std::max(f.h[2], 1e-300);
  const double g_norm = f.gamma.norm();
  for (int i = 0; i < 3; ++i)  // round-off of a component that is zero
    if (std::abs(f.gamma[i]) <= 1e-13 * std::sqrt(scale) * (norm(Vec3{d.x(), d.y(), d.z()}) + std::sqrt(scale)))
      f.gamma[i] = 0;
  Eigen::Vector3d u_eig;
  if (farthest) {
    // lambda > h_max, or the hard case: lambda = h_max with the top
    // eigenvector taking what is left of |u| = 1.
    const double h_max = f.h[2];
    const double tie = 1e-12 * scale;
    double rest2 = 0, top_gamma2 = 0;
    for (int i = 0; i < 3; ++i) {
      if (h_max - f.h[i] <= tie) top_gamma2 += f.gamma[i] * f.gamma[i];
      else rest2 += f.gamma[i] * f.gamma[i] / ((h_max - f.h[i]) * (h_max - f.h[i]));
    }
    if (top_gamma2 == 0 && rest2 <= 1) {
      for (int i = 0; i < 3; ++i) u_eig[i] = h_max - f.h[i] <= tie ? 0.0 : f.gamma[i] / (h_max - f.h[i]);
      u_eig[2] = std::sqrt(std::max(0.0, 1 - rest2));
    } else {
      const double lambda = f.root(h_max, h_max + g_norm);
      for (int i = 0; i < 3; ++i) u_eig[i] = f.gamma[i] / (lambda - f.h[i]);
    }
  } else {
    // lambda = -mu <= 0 (h_min is 0: the axis direction is in H's kernel).
    // The free minimum inside the ball reaches the axis: the nearest point is 0 away.
    const Secular g{-f.h, f.gamma};  // |u(mu)|^2 = sum gamma^2 / (mu + h)^2
    if (g.norm2(0) <= 1 || g_norm == 0) {
      for (int i = 0; i < 3; ++i) u_eig[i] = f.h[i] > 0 ? -f.gamma[i] / f.h[i] : 0.0;
    } else {
      const double mu = g.root(0, g_norm);
      for (int i = 0; i < 3; ++i) u_eig[i] = -f.gamma[i] / (mu + f.h[i]);
    }
  }
  return V * u_eig;
}
}  // namespace

double cylinder_gap(const CylinderWall& w, Vec3 x) {
  const double rho = norm(across(w, x - w.axis_point));
  return w.inside ? w.radius - rho : rho - w.radius;
}

void cylinder_tangent_plane(const CylinderWall& w, Vec3 x, Vec3& point, Vec3& normal) {
  const Vec3 rel = x - w.axis_point;
  const Vec3 r = across(w, rel);
  const double rho = norm(r);
  const Vec3 e_r = rho > 0 ? r / rho : any_radial(w);
  point = w.axis_point + dot(rel, w.axis) * w.axis + w.radius * e_r;
  normal = w.inside ? -e_r : e_r;
}

namespace {
// 1 / sqrt(det) of the relative curvature in the tangent plane: the
// particle's (k1, k2 along dir1, dir2) minus (inside) or plus (outside)
// the cylinder's 1/R along its circumference t. A surface that conforms
// (det <= 0, a particle as wide as the bore) keeps the flat-wall value.
double relative_r_star(double k1, double k2, Vec3 dir1, Vec3 dir2, Vec3 t, const CylinderWall& w, double flat) {
  const double t1 = dot(t, dir1), t2 = dot(t, dir2);
  const double kappa = (w.inside ? -1.0 : 1.0) / w.radius;
  const double det = k1 * k2 + kappa * (k1 * t2 * t2 + k2 * t1 * t1);
  return det > 0 ? 1 / std::sqrt(det) : flat;
}
}  // namespace

ContactGeometry sphere_cylinder(Vec3 x, double r, const CylinderWall& w) {
  Vec3 point, normal;
  cylinder_tangent_plane(w, x, point, normal);
  ContactGeometry g;
  const double gap = cylinder_gap(w, x);
  g.overlap = r - gap;
  g.touching = g.overlap > 0;
  g.normal = -normal;
  g.deepest_a = x - r * normal;
  g.deepest_b = point;
  g.point = x - (gap + 0.5 * g.overlap) * normal;
  const double k = 1 / r, kappa = (w.inside ? -1.0 : 1.0) / w.radius;
  g.r_star = k + kappa > 0 ? 1 / std::sqrt(k * (k + kappa)) : r;
  return g;
}

ContactGeometry ellipsoid_cylinder(const Ellipsoid& A, const CylinderWall& w) {
  // M's columns: the semi-axes in the world frame.
  const Vec3 ax = rotate(A.orientation, Vec3{A.a, 0, 0}), ay = rotate(A.orientation, Vec3{0, A.b, 0}),
             az = rotate(A.orientation, Vec3{0, 0, A.c});
  Eigen::Matrix3d B;
  const Vec3 cols[3] = {across(w, ax), across(w, ay), across(w, az)};
  for (int k = 0; k < 3; ++k) B.col(k) << cols[k].x, cols[k].y, cols[k].z;
  const Vec3 d3 = across(w, A.centre - w.axis_point);
  const Eigen::Vector3d u = extremum(B, Eigen::Vector3d(d3.x, d3.y, d3.z), w.inside);
  const Vec3 deepest = A.centre + u[0] * ax + u[1] * ay + u[2] * az;
  Vec3 point, normal;
  cylinder_tangent_plane(w, deepest, point, normal);
  ContactGeometry g = ellipsoid_plane(A, point, normal);
  double k1 = 0, k2 = 0;
  Vec3 dir1, dir2;
  principal_curvatures(A, g.deepest_a, k1, k2, dir1, dir2);
  g.r_star = relative_r_star(k1, k2, dir1, dir2, cross(w.axis, normal), w, g.r_star);
  return g;
}

}  // namespace ovoid::geometry
