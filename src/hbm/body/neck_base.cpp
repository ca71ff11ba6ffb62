#include "hbm/body/neck_base.hpp"

#include <algorithm>
#include <cmath>

namespace hbm::body {

namespace {
// p in the top level's plane: its polar position about that level's ray centre against C.
bool in_cavity(const TrunkGeometry& trunk, const Frame& top, const Vec3& p) {
  const Vec3 q = p - top.origin;
  const double x = q.dot(top.e1), y = q.dot(top.e2);
  return std::hypot(x, y) <= trunk.cavity_radius(1.0, std::atan2(y, x));
}
}  // namespace

double inlet_rim_distance(const TrunkGeometry& trunk, const Vec3& origin, const Vec3& direction) {
  // From far out inward: the first point inside C brackets the outer crossing.
  constexpr double kFar = 250.0, kStep = 0.5;
  const Frame top = trunk.frame(1.0);
  double out = kFar;
  for (double r = kFar - kStep; r > 0.0; r -= kStep) {
    if (!in_cavity(trunk, top, origin + r * direction)) {
      out = r;
      continue;
    }
    double lo = r, hi = out;  // lo inside, hi outside
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (in_cavity(trunk, top, origin + mid * direction) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return -1.0;
}

double clear_inlet_rim(const TubeSpec& spec, TubeLevel& level, const TrunkGeometry& trunk, double margin) {
  double largest = 0.0;
  for (int j = 0; j < spec.n_theta; ++j) {
    const double rim = inlet_rim_distance(trunk, level.frame.origin, ray_direction(spec, level, j));
    if (rim < 0.0) continue;
    double& r = level.outer[static_cast<std::size_t>(j)];
    if (r >= rim && r < rim + margin) {
      largest = std::max(largest, rim + margin - r);
      r = rim + margin;
    }
  }
  return largest;
}

}  // namespace hbm::body
