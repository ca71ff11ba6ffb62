#pragma once
// Small geometric helpers of the occupant generator: frames, planes, smooth blends and the
// four-radius "egg" cross-section used by every body segment.
//
// Frame of the whole generator (docs/body_model.md): the VIVA+ 50M seated frame of
// ../shared/reference/anthropometry-m50.md section 1, x forward, y to the occupant's left,
// z up, origin near the mid-point of the hip joint centres; millimetres.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hbm/core/types.hpp"

namespace hbm::body {

inline constexpr double kPi = std::numbers::pi;

inline double clamp01(double t) { return std::clamp(t, 0.0, 1.0); }
inline double lerp(double a, double b, double t) { return a + (b - a) * t; }
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }
// Hermite smoothstep on [0, 1].
inline double smoothstep(double t) {
  t = clamp01(t);
  return t * t * (3.0 - 2.0 * t);
}
inline double deg(double degrees) { return degrees * kPi / 180.0; }

// Mirror a right-side point (y < 0) to the left side.
inline Vec3 mirror_y(const Vec3& p) { return {p.x(), -p.y(), p.z()}; }

// Unit vector of v with its component along `axis` removed (axis unit).
inline Vec3 perpendicular(const Vec3& v, const Vec3& axis) { return (v - v.dot(axis) * axis).normalized(); }

// Normalised interpolation of two unit vectors (spherical for small angles, exact enough
// for the level frames, which never rotate by more than 90 degrees).
inline Vec3 blend_directions(const Vec3& a, const Vec3& b, double t) {
  const double c = std::clamp(a.dot(b), -1.0, 1.0);
  const double angle = std::acos(c);
  if (angle < 1e-9) return a;
  const double s = std::sin(angle);
  return ((std::sin((1.0 - t) * angle) / s) * a + (std::sin(t * angle) / s) * b).normalized();
}

// A plane through `point` with unit `normal`; signed distance positive on the normal side.
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double distance(const Vec3& p) const { return (p - point).dot(normal); }
};

// An orthonormal section frame: origin, in-plane axes e1 ("front", theta = 0) and e2
// (theta = 90 degrees); the plane normal is e1 x e2.
struct Frame {
  Vec3 origin = Vec3::Zero();
  Vec3 e1 = Vec3::UnitX();
  Vec3 e2 = Vec3::UnitY();
  Vec3 normal() const { return e1.cross(e2); }
  Vec3 direction(double theta) const { return std::cos(theta) * e1 + std::sin(theta) * e2; }
};

// A frame whose normal is `normal` and whose e1 is `front` made perpendicular to it.
inline Frame make_frame(const Vec3& origin, const Vec3& normal, const Vec3& front) {
  Frame f;
  f.origin = origin;
  f.e1 = perpendicular(front, normal);
  f.e2 = normal.cross(f.e1).normalized();
  return f;
}

// Cross-section outline with four half-axes: `front` along theta = 0 (e1), `left` along
// 90 degrees (e2), `back` along 180, `right` along 270; between them a superellipse of
// exponent `p` (2 = ellipse quadrants; larger is squarer).
// `p_back` (0: same as p) is the exponent of the two back quadrants.
struct Egg {
  double front = 1, back = 1, left = 1, right = 1;
  double p = 2.0;
  double p_back = 0.0;

  double radius(double theta) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double a = c >= 0 ? front : back;
    const double b = s >= 0 ? left : right;
    const double q = c >= 0 || p_back <= 0 ? p : p_back;
    const double term = std::pow(std::abs(c) / a, q) + std::pow(std::abs(s) / b, q);
    return term > 0 ? std::pow(term, -1.0 / q) : std::min(a, b);
  }
  Egg scaled(double f) const { return {front * f, back * f, left * f, right * f, p, p_back}; }
  // Radii within and beyond radius(theta) at every angle, for inside tests that skip the
  // angle. With exponents q >= 2 the outline is nowhere nearer than the smallest of the
  // four radii and nowhere farther than the largest times 2^(1/2 - 1/q) < sqrt(2); with
  // 1 <= q <= 2, nowhere farther than the largest. The margins are far above the rounding
  // of radius(), so a test against them answers as one against radius() would.
  double inner_bound() const {
    if (p < 2.0 || (p_back > 0.0 && p_back < 2.0)) return 0.0;
    return std::min({front, back, left, right}) * (1.0 - 1e-9);
  }
  double outer_bound() const {
    const double q = std::max(p, p_back), q_min = p_back > 0.0 ? std::min(p, p_back) : p;
    if (q_min < 1.0) return std::numeric_limits<double>::infinity();
    return std::max({front, back, left, right}) * (q <= 2.0 ? 1.0 : std::sqrt(2.0)) * (1.0 + 1e-9);
  }
};

inline Egg lerp(const Egg& a, const Egg& b, double t) {
  return {lerp(a.front, b.front, t), lerp(a.back, b.back, t), lerp(a.left, b.left, t), lerp(a.right, b.right, t),
          lerp(a.p, b.p, t), lerp(a.p_back, b.p_back, t)};
}

// Perimeter of an egg outline (numerical, for sizing the circumferential division).
inline double perimeter(const Egg& egg, int n = 256) {
  // (the Egg's radius is star-shaped about the origin, so a polygon through n rays will do)
  double length = 0.0;
  double x0 = egg.radius(0.0), y0 = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double t = 2.0 * kPi * i / n;
    const double r = egg.radius(t);
    const double x = r * std::cos(t), y = r * std::sin(t);
    length += std::hypot(x - x0, y - y0);
    x0 = x;
    y0 = y;
  }
  return length;
}

}  // namespace hbm::body
