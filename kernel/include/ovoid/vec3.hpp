// Plain 3-vectors and unit quaternions: the data that crosses the plugin
// boundary. Plain structs on purpose (no Eigen fixed-size members), so a plugin
// built with other vector flags still agrees on the layout; use Eigen::Map
// inside an implementation when a matrix view helps.
#pragma once
#include <cmath>

namespace ovoid {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
  double& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline Vec3& operator+=(Vec3& a, Vec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
inline Vec3& operator-=(Vec3& a, Vec3 b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
inline Vec3& operator*=(Vec3& a, double s) { a.x *= s; a.y *= s; a.z *= s; return a; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
constexpr double norm2(Vec3 a) { return dot(a, a); }
// Unit vector of a; the zero vector stays zero (no NaN for a vanished direction).
inline Vec3 normalized(Vec3 a) {
  const double n = norm(a);
  return n > 0 ? a / n : Vec3{};
}
inline bool all_finite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Unit quaternion q = (w, x, y, z) rotating body-frame vectors into the world
// frame: v_world = q v_body q*. Body axes x', y', z' carry semi-axes a, b, c.
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

constexpr Quat operator*(Quat p, Quat q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
          p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
          p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}
constexpr Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quat normalized(Quat q) {
  const double inv = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}
// Rotation by angle (rad) about a unit axis.
inline Quat axis_angle(Vec3 unit_axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), s * unit_axis.x, s * unit_axis.y, s * unit_axis.z};
}
// Body frame -> world frame.
inline Vec3 rotate(Quat q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// World frame -> body frame.
inline Vec3 rotate_inverse(Quat q, Vec3 v) { return rotate(conjugate(q), v); }

// Rotation matrix R (row-major, R[3*r+c]) with v_world = R v_body; its columns
// are the body axes in the world frame.
inline void rotation_matrix(Quat q, double R[9]) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  R[0] = ww + xx - yy - zz; R[1] = 2 * (q.x * q.y - q.w * q.z); R[2] = 2 * (q.x * q.z + q.w * q.y);
  R[3] = 2 * (q.x * q.y + q.w * q.z); R[4] = ww - xx + yy - zz; R[5] = 2 * (q.y * q.z - q.w * q.x);
  R[6] = 2 * (q.x * q.z - q.w * q.y); R[7] = 2 * (q.y * q.z + q.w * q.x); R[8] = ww - xx - yy + zz;
}

}  // namespace ovoid
