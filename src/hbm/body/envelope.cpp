#include "hbm/body/envelope.hpp"

#include <cmath>
#include <stdexcept>

namespace hbm::body {

LimbEnvelope::LimbEnvelope(std::string n, const Vec3& a, const Vec3& b, const Vec3& front)
    : name(std::move(n)), p0(a), p1(b) {
  axis = (b - a).normalized();
  length = (b - a).norm();
  e1 = perpendicular(front, axis);
  e2 = axis.cross(e1);
}

Egg LimbEnvelope::egg_at(double t) const {
  if (stations.empty()) throw std::logic_error("limb envelope " + name + " has no stations");
  if (t <= stations.front().t) return stations.front().egg;
  if (t >= stations.back().t) return stations.back().egg;
  for (std::size_t i = 1; i < stations.size(); ++i) {
    if (t <= stations[i].t) {
      const double u = (t - stations[i - 1].t) / (stations[i].t - stations[i - 1].t);
      return lerp(stations[i - 1].egg, stations[i].egg, u);
    }
  }
  return stations.back().egg;
}

bool LimbEnvelope::inside(const Vec3& p, double clearance) const {
  for (const Plane& c : clips)
    if (c.distance(p) > clearance) return false;
  const Vec3 q = p - p0;
  const double t = q.dot(axis);
  // Beyond the first and last station the end sections continue; the clip planes end it.
  const Vec3 radial = q - t * axis;
  const double rho = radial.norm();
  // Most points cast_ray and the exclusions ask about are well inside or well outside:
  // no angle needed for them.
  const Egg egg = egg_at(t);
  if (rho <= egg.inner_bound() + clearance) return true;
  if (rho > egg.outer_bound() + clearance) return false;
  const double theta = std::atan2(radial.dot(e2), radial.dot(e1));
  return rho <= egg.radius(theta) + clearance;
}

void LimbEnvelope::bounds(Vec3& lo, Vec3& hi) const {
  double r = 0.0;
  for (const Station& s : stations) r = std::max({r, s.egg.front, s.egg.back, s.egg.left, s.egg.right});
  const Vec3 a = p0 + stations.front().t * axis, b = p0 + stations.back().t * axis;
  lo = a.cwiseMin(b) - Vec3::Constant(r);
  hi = a.cwiseMax(b) + Vec3::Constant(r);
}

HeadEnvelope::HeadEnvelope(const Vec3& c, const std::function<bool(const Vec3&)>& inside_primitive,
                           double max_radius)
    : centre(c), n_polar_(91), n_azimuth_(180) {
  table_.assign(static_cast<std::size_t>(n_polar_) * n_azimuth_, 0.0);
  lo_ = hi_ = c;
  for (int ip = 0; ip < n_polar_; ++ip) {
    const double polar = kPi * ip / (n_polar_ - 1);
    for (int ia = 0; ia < n_azimuth_; ++ia) {
      const double az = 2.0 * kPi * ia / n_azimuth_;
      const Vec3 d(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
      // The last radius along the ray still inside the primitives (fills re-entrant gaps).
      double last = 0.0;
      for (double r = 0.5; r <= max_radius; r += 0.5)
        if (inside_primitive(c + r * d)) last = r;
      double lo = last, hi = last + 0.5;
      for (int it = 0; it < 20; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (inside_primitive(c + mid * d)) lo = mid;
        else hi = mid;
      }
      table_[ip * n_azimuth_ + ia] = lo;
      lo_ = lo_.cwiseMin(c + lo * d);
      hi_ = hi_.cwiseMax(c + lo * d);
    }
  }
}

double HeadEnvelope::radius(const Vec3& d) const {
  const double polar = std::acos(std::clamp(d.z(), -1.0, 1.0));
  double az = std::atan2(d.y(), d.x());
  if (az < 0) az += 2.0 * kPi;
  const double fp = polar / kPi * (n_polar_ - 1), fa = az / (2.0 * kPi) * n_azimuth_;
  const int ip = std::min(static_cast<int>(fp), n_polar_ - 2);
  const int ia = static_cast<int>(fa) % n_azimuth_;
  const int ib = (ia + 1) % n_azimuth_;
  const double up = fp - ip, ua = fa - std::floor(fa);
  auto at = [&](int p, int a) { return table_[p * n_azimuth_ + a]; };
  const double r0 = lerp(at(ip, ia), at(ip, ib), ua), r1 = lerp(at(ip + 1, ia), at(ip + 1, ib), ua);
  return lerp(r0, r1, up);
}

bool HeadEnvelope::inside(const Vec3& p, double clearance) const {
  const Vec3 q = p - centre;
  const double r = q.norm();
  if (r < 1e-9) return true;
  return r <= radius(q / r) + clearance;
}

void Exclusion::add(std::function<bool(const Vec3&, double)> inside, const Vec3& lo, const Vec3& hi) {
  items_.push_back({std::move(inside), lo, hi});
}

void Exclusion::add(const LimbEnvelope& limb) {
  Vec3 lo, hi;
  limb.bounds(lo, hi);
  add([limb](const Vec3& p, double c) { return limb.inside(p, c); }, lo, hi);
}

void Exclusion::add(const HeadEnvelope& head) {
  Vec3 lo, hi;
  head.bounds(lo, hi);
  add([head](const Vec3& p, double c) { return head.inside(p, c); }, lo, hi);
}

bool Exclusion::contains(const Vec3& p, double clearance) const {
  for (const Item& item : items_) {
    if ((p.array() < item.lo.array() - clearance).any() || (p.array() > item.hi.array() + clearance).any()) continue;
    if (item.inside(p, clearance)) return true;
  }
  return false;
}

double cast_ray(const Vec3& origin, const Vec3& d, double rho_min, double rho_max,
                const std::function<bool(const Vec3&)>& inside, const Exclusion* exclusion, double clearance,
                double step, double tolerance) {
  auto ok = [&](double rho) {
    const Vec3 p = origin + rho * d;
    if (!inside(p)) return false;
    return !(exclusion && exclusion->contains(p, clearance));
  };
  if (!ok(rho_min)) return rho_min;
  double lo = rho_min;
  double hi = rho_max;
  for (double rho = rho_min + step; rho <= rho_max + 1e-9; rho += step) {
    if (!ok(rho)) {
      hi = rho;
      break;
    }
    lo = rho;
  }
  if (lo >= rho_max) return rho_max;
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (ok(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

void lipschitz_lower(std::vector<std::vector<double>>& rho, double slope_theta, const std::vector<double>& ds,
                     double slope_axial) {
  const int K = static_cast<int>(rho.size());
  if (K == 0) return;
  const int n = static_cast<int>(rho[0].size());
  const double dtheta = 2.0 * kPi / n;
  for (int sweep = 0; sweep < 6; ++sweep) {
    bool changed = false;
    for (int k = 0; k < K; ++k) {
      double mean = 0.0;
      for (double r : rho[k]) mean += r;
      const double limit = slope_theta * (mean / n) * dtheta;
      // Two laps each way so that the periodic wrap settles.
      for (int lap = 0; lap < 2 * n; ++lap) {
        const int j = lap % n, prev = (j + n - 1) % n;
        if (rho[k][j] > rho[k][prev] + limit) {
          rho[k][j] = rho[k][prev] + limit;
          changed = true;
        }
      }
      for (int lap = 2 * n - 1; lap >= 0; --lap) {
        const int j = lap % n, next = (j + 1) % n;
        if (rho[k][j] > rho[k][next] + limit) {
          rho[k][j] = rho[k][next] + limit;
          changed = true;
        }
      }
    }
    for (int k = 1; k < K; ++k)
      for (int j = 0; j < n; ++j)
        if (rho[k][j] > rho[k - 1][j] + slope_axial * ds[k - 1]) {
          rho[k][j] = rho[k - 1][j] + slope_axial * ds[k - 1];
          changed = true;
        }
    for (int k = K - 2; k >= 0; --k)
      for (int j = 0; j < n; ++j)
        if (rho[k][j] > rho[k + 1][j] + slope_axial * ds[k]) {
          rho[k][j] = rho[k + 1][j] + slope_axial * ds[k];
          changed = true;
        }
    if (!changed) break;
  }
}

}  // namespace hbm::body
