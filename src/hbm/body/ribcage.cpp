// Rib cage. Tables retyped from ../shared/reference/skeleton-geometry.md:
//   2.1 Holcombe et al. 2016 male mean rib centroid lengths (C from the S coefficients);
//   2.2 rib plane estimate: head at the vertebral centre + (-15, +/-22, 0) mm, descent,
//       azimuth, roll -25 degrees (E);
//   2.3 cortical shell 0.75 mm (specification), section 11-14 x 5-7 mm (E): here a diamond
//       16.4 mm high and 8.8 mm deep, whose 9.32 mm sides keep the shell time step above
//       2.8 microseconds (the article's value) at 0.75 mm, E 14.7 GPa, 2.0e-6 kg/mm^3;
//   2.4 costal cartilage joins the sternum for ribs 1-7 and the cartilage above for 8-10;
//       sternum 176 mm (jugular notch to xiphoid, C), manubrium 50-60 mm and body 25-40 mm
//       wide, 10-15 mm thick (E); clavicle diameter 12-15 mm (E).
#include "hbm/body/ribcage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hbm/body/anthropometry.hpp"
#include "hbm/body/rib_ties.hpp"

namespace hbm::body {

namespace {

struct RibRow {
  double descent, azimuth, length;  // deg, deg, mm
};
// skeleton-geometry.md 2.2 (descent, azimuth: E) and 2.1 (centroid length: C).
const RibRow kRibs[12] = {{30, 9.7, 113.2},  {35, 2.8, 212.8},  {38, 5.9, 265.8},  {40, 12.4, 293.8},
                          {40, 17.3, 309.3}, {40, 22.0, 314.1}, {38, 26.6, 311.5}, {35, 28.4, 299.9},
                          {32, 29.5, 280.3}, {30, 33.6, 247.7}, {27, 39.0, 194.5}, {25, 50.5, 106.1}};
constexpr double kRoll = -25.0;        // deg (E)
// Costal cartilage lengths (E, skeleton-geometry.md 2.4 for 1-7; 8-10 to the cartilage above).
const double kCartilage[10] = {30, 35, 50, 70, 90, 110, 135, 80, 70, 60};
// The rib bends about the section's short axis only (see make_sections), so a quadrilateral
// of the shell has its inner and outer long edges in the ratio (R - a)/(R + a) with a the
// half-depth and R the radius of the centre line, and a characteristic length of about
// side x (1 + ratio)/2 (LS-DYNA's area / longest side). The anterior ribs bend to R = 35-40 mm,
// so the diamond's sides are 9.32 mm: 2.8 us (7.96 mm at c = 2842 m/s) down to R = 26 mm.
// Its area, 72 mm^2, is that of a 13.1 x 7.0 mm ellipse, inside the 11-14 x 5-7 mm estimate
// of skeleton-geometry.md 2.3.
constexpr double kHalfDepth = 4.4;     // rib section, radial half-depth (mm)
constexpr double kHalfHeight = 8.2;    // rib section, half-height (mm)
constexpr double kSternumDepth = 12.0; // sternum thickness (mm)
// Costal notches along the sternum from the jugular notch (fraction of its length, E).
const double kNotch[7] = {0.12, 0.27, 0.41, 0.54, 0.67, 0.79, 0.90};

struct SurfacePoint {
  double u, theta;
};

// Sternum half-width (mm) at fraction t from the jugular notch (E).
double sternum_half_width(double t) { return t < 0.28 ? lerp(28.0, 17.0, t / 0.28) : 16.0; }

// Resamples a polyline to n + 1 points equally spaced in arc length.
std::vector<SurfacePoint> resample(const std::vector<SurfacePoint>& path, const std::vector<Vec3>& xyz, int n) {
  std::vector<double> s(xyz.size(), 0.0);
  for (std::size_t i = 1; i < xyz.size(); ++i) s[i] = s[i - 1] + (xyz[i] - xyz[i - 1]).norm();
  std::vector<SurfacePoint> out;
  std::size_t seg = 1;
  for (int i = 0; i <= n; ++i) {
    const double target = s.back() * i / n;
    while (seg + 1 < s.size() && s[seg] < target) ++seg;
    const double t = s[seg] > s[seg - 1] ? (target - s[seg - 1]) / (s[seg] - s[seg - 1]) : 0.0;
    out.push_back({lerp(path[seg - 1].u, path[seg].u, t), lerp(path[seg - 1].theta, path[seg].theta, t)});
  }
  return out;
}

// A tube of n_around nodes per station along surface stations; the section is a diamond
// (n_around = 4) or an octagon (8) with its outer node on C.
struct TubeSections {
  std::vector<std::vector<int>> ring;  // [station][m], m = 0 the node on the section's radial axis
  std::vector<int> outer;              // [station]: the section's node on C (tied to the flesh)
};

// Outward unit normal of C at (u, theta), by central differences of on_cavity.
Vec3 cavity_normal(const TrunkGeometry& trunk, double u, double theta) {
  const double u0 = std::max(0.0, u - 1e-4), u1 = std::min(1.0, u + 1e-4), dt = 1e-4;
  const Vec3 pu = trunk.on_cavity(u1, theta, 0.0) - trunk.on_cavity(u0, theta, 0.0);
  const Vec3 pt = trunk.on_cavity(u, theta + dt, 0.0) - trunk.on_cavity(u, theta - dt, 0.0);
  Vec3 n = pu.cross(pt).normalized();
  if (n.dot(trunk.frame(u).direction(theta)) < 0) n = -n;
  return n;
}

// The section centre lies `centre_inset` inside C along C's normal (not along the level's ray,
// which meets C obliquely behind the lungs' gutters), and the section is perpendicular to the
// centre line with its outer node on the normal: an inset along the ray would shear the outer
// quadrilaterals into parallelograms (115 degrees seen) and cut their time step by 10 %.
//
// Over the bony rib (stations up to n_plane) the section's height axis is the rib plane's
// normal instead of C's tangent: the rib is a planar curve, so all its curvature then bends
// the section about its short (radial) axis. With the height along C the geodesic part of the
// curvature acts on the 15 mm height and the quadrilaterals' long edges differ by a quarter
// (shell time step 2.4 instead of 2.8 us). The section is rolled from C by the angle between
// the rib plane and C's normal; the cartilage beyond (off the plane) keeps C's frame, blended
// over two stations.
TubeSections make_sections(Mesh& mesh, const TrunkGeometry& trunk, const std::vector<SurfacePoint>& st, int n_around,
                           double half_depth, double half_height, double centre_inset, const Vec3& plane_normal,
                           int n_plane) {
  TubeSections t;
  const int n = static_cast<int>(st.size());
  std::vector<Vec3> centre(n), normal(n);
  std::vector<Vec3> raw(n);
  for (int i = 0; i < n; ++i) raw[i] = cavity_normal(trunk, st[i].u, st[i].theta);
  // C's normal swings quickly over the paravertebral gutters; a running mean over +-2
  // stations keeps the section from twisting there (a twist shears the quadrilaterals).
  for (int i = 0; i < n; ++i) {
    Vec3 sum = Vec3::Zero();
    for (int d = -2; d <= 2; ++d) sum += (3.0 - std::abs(d)) * raw[std::clamp(i + d, 0, n - 1)];
    normal[i] = sum.normalized();
    centre[i] = trunk.on_cavity(st[i].u, st[i].theta, 0.0) - centre_inset * normal[i];
  }
  std::vector<double> lift;
  for (int i = 0; i < n; ++i) {
    const Vec3 tangent = (centre[std::min(i + 1, n - 1)] - centre[std::max(i - 1, 0)]).normalized();
    const Vec3 wall = perpendicular(normal[i], tangent);
    Vec3 in_plane = perpendicular(plane_normal, tangent).cross(tangent).normalized();
    if (in_plane.dot(wall) < 0) in_plane = -in_plane;
    const double w = i <= n_plane ? 1.0 : std::max(0.0, 1.0 - (i - n_plane) / 3.0);
    const Vec3 radial = blend_directions(wall, in_plane, w);
    const Vec3 binormal = tangent.cross(radial);
    std::vector<int> ring(n_around);
    for (int m = 0; m < n_around; ++m) {
      const double phi = 2.0 * kPi * m / n_around;
      ring[m] = mesh.add_node(centre[i] + half_depth * std::cos(phi) * radial + half_height * std::sin(phi) * binormal);
    }
    // The section touches C with its outermost node, which it is tied to the flesh by: rolled
    // into the rib plane, that is not always m = 0 (whose depth is then up to 2 mm, while a
    // corner of the height axis stood 2 mm out in the flesh), so the section moves along C's
    // normal until its outermost node lies on C's tangent plane; the moves are averaged over
    // +-2 stations (as the normal): station by station they bend the rib in its height
    // direction and cost 1 % of its shells' time step. seat_cage (rib_ties.hpp) does the rest.
    const Vec3 on_c = trunk.on_cavity(st[i].u, st[i].theta, 0.0);
    int top = 0;
    double out = -1e30;
    for (int m = 0; m < n_around; ++m) {
      const double e = (mesh.nodes[ring[m]] - on_c).dot(normal[i]);
      if (e > out + 1e-9) {
        out = e;
        top = m;
      }
    }
    t.ring.push_back(ring);
    t.outer.push_back(ring[top]);
    lift.push_back(out);
  }
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, w = 0.0;
    for (int d = -2; d <= 2; ++d) {
      const int j = i + d;
      if (j < 0 || j >= n) continue;
      sum += (3.0 - std::abs(d)) * lift[j];
      w += 3.0 - std::abs(d);
    }
    for (int m = 0; m < n_around; ++m) mesh.nodes[t.ring[i][m]] -= sum / w * normal[i];
  }
  return t;
}

void emit_tube(Mesh& mesh, const TubeSections& t, int first, int last, int shell_part, int core_part) {
  const int na = static_cast<int>(t.ring[0].size());
  for (int i = first; i < last; ++i) {
    const auto& a = t.ring[i];
    const auto& b = t.ring[i + 1];
    for (int m = 0; m < na; ++m) {
      const int m1 = (m + 1) % na;
      if (shell_part >= 0) mesh.add_quad(shell_part, {a[m], a[m1], b[m1], b[m]});
    }
    if (core_part < 0) continue;
    if (na == 4) {
      mesh.add_hex(core_part, {a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]});
    } else {
      // Octagon as three quadrilaterals: (7 0 1 2), (2 3 6 7), (3 4 5 6).
      const int q[3][4] = {{7, 0, 1, 2}, {2, 3, 6, 7}, {3, 4, 5, 6}};
      for (const auto& c : q) mesh.add_hex(core_part, {a[c[0]], a[c[1]], a[c[2]], a[c[3]], b[c[0]], b[c[1]], b[c[2]], b[c[3]]});
    }
  }
}

// The rib's centroid path on C (inset by the half-depth) for the left side: the intersection
// of the rib plane with that surface, from the rib head forward, `length` long.
std::vector<SurfacePoint> rib_path(const TrunkGeometry& trunk, const Vec3& head, const Vec3& normal, double u_head,
                                   double theta_start, double length) {
  std::vector<SurfacePoint> path;
  std::vector<Vec3> xyz;
  auto f = [&](double u, double theta) { return (trunk.on_cavity(u, theta, kHalfDepth) - head).dot(normal); };
  double u_prev = u_head;
  double travelled = 0.0;
  for (double theta = theta_start; theta > deg(1.0); theta -= deg(0.25)) {
    // Root of f along u nearest to the previous level.
    double best = std::numeric_limits<double>::quiet_NaN();
    for (double w = 0.01; w <= 0.4 && std::isnan(best); w += 0.01) {
      const double lo = std::max(0.0, u_prev - w), hi = std::min(1.0, u_prev + w);
      const int n = 40;
      double prev_u = lo, prev_f = f(lo, theta);
      double closest = 1e9;
      for (int i = 1; i <= n; ++i) {
        const double uu = lo + (hi - lo) * i / n;
        const double fu = f(uu, theta);
        if ((prev_f <= 0) != (fu <= 0)) {
          double a = prev_u, b = uu, fa = prev_f;
          for (int it = 0; it < 40; ++it) {
            const double m = 0.5 * (a + b), fm = f(m, theta);
            if ((fa <= 0) == (fm <= 0)) {
              a = m;
              fa = fm;
            } else {
              b = m;
            }
          }
          const double root = 0.5 * (a + b);
          if (std::abs(root - u_prev) < closest) {
            closest = std::abs(root - u_prev);
            best = root;
          }
        }
        prev_u = uu;
        prev_f = fu;
      }
    }
    if (std::isnan(best)) break;
    const Vec3 p = trunk.on_cavity(best, theta, kHalfDepth);
    if (!xyz.empty()) {
      const double step = (p - xyz.back()).norm();
      if (travelled + step >= length) {
        const double t = (length - travelled) / step;
        path.push_back({lerp(path.back().u, best, t), lerp(path.back().theta, theta, t)});
        xyz.push_back(lerp(xyz.back(), p, t));
        travelled = length;
        break;
      }
      travelled += step;
    }
    path.push_back({best, theta});
    xyz.push_back(p);
    u_prev = best;
  }
  return path;
}

std::vector<Vec3> to_xyz(const TrunkGeometry& trunk, const std::vector<SurfacePoint>& path, double inset) {
  std::vector<Vec3> xyz;
  for (const SurfacePoint& p : path) xyz.push_back(trunk.on_cavity(p.u, p.theta, inset));
  return xyz;
}

// A smooth surface path from a (with direction da in (u, theta)) to b arriving along db.
std::vector<SurfacePoint> hermite(const SurfacePoint& a, const SurfacePoint& da, const SurfacePoint& b,
                                  const SurfacePoint& db, int n) {
  std::vector<SurfacePoint> out;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
    const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
    out.push_back({h00 * a.u + h10 * da.u + h01 * b.u + h11 * db.u,
                   h00 * a.theta + h10 * da.theta + h01 * b.theta + h11 * db.theta});
  }
  return out;
}

SurfacePoint mirror(const SurfacePoint& p) { return {p.u, -p.theta}; }

}  // namespace

RibCage build_ribcage(BodyModel& model, const TrunkGeometry& trunk, const Skeleton& s) {
  Mesh& mesh = model.mesh;
  RibCage cage;
  const std::size_t first_node = mesh.nodes.size();
  const double h = model.h;
  // Rib stations 10 mm apart at the default and coarser flesh sizes (the article's 8-10 mm
  // rib mesh): at least the diamond's 9.3 mm side, so that the side is not the longest edge
  // of the inner quadrilaterals; longer ones gain nothing on a curved rib (see kHalfDepth).
  const double spacing = h >= 8.5 ? 10.0 : std::max(h, 2.5);
  const int n_around = h >= 6.0 ? 4 : 8;

  // Sternum extent along the surface.
  double u_top, th, r;
  trunk.locate(s.jugular_notch, u_top, th, r);
  const double u_bottom = trunk.diaphragm_level();
  auto sternum_level = [&](double t) { return lerp(u_top, u_bottom, t); };
  auto sternum_theta = [&](double t) {
    const double u = sternum_level(t);
    return sternum_half_width(t) / std::max(trunk.cavity_radius(u, 0.0), 30.0);
  };

  // ---------------------------------------------------------------- sternum
  const double sternum_length = (s.xiphoid - s.jugular_notch).norm();
  const int n_long = std::max(2, static_cast<int>(std::lround(sternum_length / spacing)));
  // Across: the posterior face is about 3/4 of the anterior width (its nodes are 12 mm
  // further in along converging rays), and it must keep 8 mm cells for the time step.
  const int n_across = std::max(2, static_cast<int>(std::floor(0.75 * 2.0 * 16.0 / std::max(spacing, 8.5))));
  const int sternum_shell = model.part("sternum", "sternum, cortical shell", "thorax", "", "sternum_cortical",
                                       "shell_rib", Family::Shell);
  const int sternum_core = model.part("sternum_core", "sternum, trabecular core", "thorax", "",
                                      "sternum_trabecular", "solid_hex", Family::Solid);
  std::vector<std::vector<std::array<int, 2>>> sn(n_long + 1, std::vector<std::array<int, 2>>(n_across + 1));
  for (int i = 0; i <= n_long; ++i) {
    const double t = double(i) / n_long;
    const double u = sternum_level(t), tw = sternum_theta(t);
    for (int j = 0; j <= n_across; ++j) {
      const double theta = -tw + 2.0 * tw * j / n_across;
      sn[i][j][0] = mesh.add_node(trunk.on_cavity(u, theta, 0.0));
      sn[i][j][1] = mesh.add_node(trunk.on_cavity(u, theta, kSternumDepth));
      cage.tie_nodes.push_back(sn[i][j][0]);
      cage.tie_groups.push_back({sn[i][j][0], sn[i][j][1]});
    }
  }
  for (int i = 0; i < n_long; ++i)
    for (int j = 0; j < n_across; ++j) {
      const auto &a = sn[i][j], &b = sn[i][j + 1], &c = sn[i + 1][j + 1], &d = sn[i + 1][j];
      mesh.add_hex(sternum_core, {a[0], b[0], c[0], d[0], a[1], b[1], c[1], d[1]});
      mesh.add_quad(sternum_shell, {a[0], d[0], c[0], b[0]});  // anterior
      mesh.add_quad(sternum_shell, {a[1], b[1], c[1], d[1]});  // posterior
    }
  // The lateral faces, on which the costal cartilages 1-7 end (costosternal joints).
  std::vector<std::array<int, 4>> sternum_lateral;
  for (int i = 0; i < n_long; ++i) {
    sternum_lateral.push_back({sn[i][0][0], sn[i][0][1], sn[i + 1][0][1], sn[i + 1][0][0]});
    sternum_lateral.push_back({sn[i][n_across][0], sn[i + 1][n_across][0], sn[i + 1][n_across][1], sn[i][n_across][1]});
  }
  for (const auto& q : sternum_lateral) mesh.add_quad(sternum_shell, q);
  for (int j = 0; j < n_across; ++j) {
    mesh.add_quad(sternum_shell, {sn[0][j][0], sn[0][j + 1][0], sn[0][j + 1][1], sn[0][j][1]});
    mesh.add_quad(sternum_shell, {sn[n_long][j][0], sn[n_long][j][1], sn[n_long][j + 1][1], sn[n_long][j + 1][0]});
  }
  auto sternum_node_at = [&](double t) { return sn[std::lround(t * n_long)][n_across / 2][0]; };
  cage.sternum_upper_node = sternum_node_at(kNotch[1]);
  // Mid-sternum as the thorax impact tests take it: the 4th intercostal space, between the
  // notches of cartilages 4 and 5 (load-cases.md 1; the notch of 4 itself lay a space higher).
  cage.sternum_mid_node = sternum_node_at(0.5 * (kNotch[3] + kNotch[4]));
  cage.sternum_lower_node = sternum_node_at(0.97);

  // ---------------------------------------------------------------- ribs
  struct Built {
    std::vector<SurfacePoint> stations;
    TubeSections sections;
    int cartilage_first = 0;
    int tip = -1;  // cartilages 8-10: the node of the end section tied to the cartilage above
  };
  std::array<std::vector<Built>, 2> built;
  std::vector<Vec3> prev_cart;  // centre lines of the cartilages above, 5 on (left side)
  std::vector<Vec3> prev_rib;   // centre line of the bony rib above
  for (int k = 1; k <= 12; ++k) {
    const RibRow& row = kRibs[k - 1];
    const std::string vertebra = fmt::format("T{}", k);
    const double u_head = trunk.level_of(vertebra);
    const Frame f = trunk.frame(u_head);
    const Vec3 z = f.normal(), x = f.e1, y = f.e2;
    const Vec3 centre = s.thoracic[k - 1].centre;
    // Left-side rib plane; the right side is its mirror image.
    const Vec3 head = centre - 15.0 * x + 22.0 * y;
    const double dl = deg(row.descent), az = deg(row.azimuth);
    const Vec3 X = std::cos(dl) * std::cos(az) * x + std::cos(dl) * std::sin(az) * y - std::sin(dl) * z;
    Vec3 Y = perpendicular(y, X);
    Y = Eigen::AngleAxisd(deg(kRoll), X) * Y;
    const Vec3 normal = X.cross(Y).normalized();
    double u0, theta0, r0;
    trunk.locate(head, u0, theta0, r0);
    // The rib runs the Holcombe length, but stops short of the sternum's edge (ribs 1-7) or of
    // the anterior costal margin (8-10) by its cartilage length, for the VIVA+ skeleton's
    // sternum-to-spine depth leaves less room than the Holcombe lengths need (E).
    std::vector<SurfacePoint> path = rib_path(trunk, head, normal, u0, std::min(theta0, deg(170.0)), 1e9);
    const std::vector<SurfacePoint> full_path = path;
    double length = row.length;
    if (k <= 10) {
      const double edge = k <= 7 ? sternum_theta(kNotch[k - 1]) : deg(18.0);
      const std::vector<Vec3> full = to_xyz(trunk, path, kHalfDepth);
      double arc = 0.0;
      for (std::size_t i = 1; i < path.size(); ++i) {
        arc += (full[i] - full[i - 1]).norm();
        if (path[i].theta <= edge) break;
      }
      length = std::min(length, std::max(0.35 * row.length, arc - kCartilage[k - 1]));
    }
    {
      const std::vector<Vec3> full = to_xyz(trunk, path, kHalfDepth);
      std::vector<SurfacePoint> cut{path[0]};
      double arc = 0.0;
      for (std::size_t i = 1; i < path.size(); ++i) {
        const double step = (full[i] - full[i - 1]).norm();
        if (arc + step >= length) {
          const double t = (length - arc) / step;
          cut.push_back({lerp(path[i - 1].u, path[i].u, t), lerp(path[i - 1].theta, path[i].theta, t)});
          break;
        }
        arc += step;
        cut.push_back(path[i]);
      }
      path = cut;
    }
    if (path.size() < 3) throw std::runtime_error(fmt::format("rib {} could not be placed on the cavity wall", k));
    // Ribs 7 and 8 converge behind the axilla (descents 38 and 35 deg, E) until their
    // sections touch (0.06 mm apart: 0.69 mm into the 0.75 mm shells' contact thickness).
    // As the cartilages 6-7 below, each station of the bony rib is moved down C until its
    // centre line is 2 x half-height + 1.5 mm from the rib and cartilages above: any point
    // of a section is within the half-height of its centre, so the shells clear by 1.5 mm.
    {
      const double reach = 2.0 * kHalfHeight + 1.5;
      auto gap_to = [](const Vec3& q, const std::vector<Vec3>& line) {
        double g = 1e30;
        for (std::size_t j = 0; j + 1 < line.size(); ++j) {
          const Vec3 d = line[j + 1] - line[j];
          const double t = std::clamp((q - line[j]).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
          g = std::min(g, (q - (line[j] + t * d)).norm());
        }
        for (const Vec3& c : line) g = std::min(g, (q - c).norm());
        return g;
      };
      // The shifts are spread along the rib as the upper envelope of parabolas of radius
      // 150 mm about each station's own shift: bent sharply in its height direction, the
      // rib's shells lose time step (ratio of their long edges, see make_sections).
      const double mm = 1.0 / trunk.spine_length();
      for (int round = 0; round < 3; ++round) {
        const std::vector<Vec3> xyz = to_xyz(trunk, path, kHalfDepth);
        std::vector<double> arc(path.size(), 0.0), shift(path.size(), 0.0);
        for (std::size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + (xyz[i] - xyz[i - 1]).norm();
        bool any = false;
        for (std::size_t i = 1; i < path.size(); ++i)
          for (int it = 0; it < 60; ++it) {
            const Vec3 q = trunk.on_cavity(path[i].u - shift[i] * mm, path[i].theta, kHalfDepth);
            if (gap_to(q, prev_rib) >= reach) break;
            shift[i] += 0.5;  // mm down the torso
            any = true;
          }
        if (!any) break;
        for (std::size_t i = 1; i < path.size(); ++i) {
          double d = 0.0;
          for (std::size_t j = 1; j < path.size(); ++j)
            d = std::max(d, shift[j] - (arc[i] - arc[j]) * (arc[i] - arc[j]) / (2.0 * 150.0));
          path[i].u -= d * mm;
        }
      }
    }

    // Cartilage: to the sternum (1-7), under the cartilage above (8-10), a short tip (11-12).
    std::vector<SurfacePoint> cart;
    const SurfacePoint end = path.back();
    const SurfacePoint before = path[path.size() - 2];
    const std::vector<Vec3> pxyz = to_xyz(trunk, path, kHalfDepth);
    prev_rib = pxyz;
    const double step3d = (pxyz.back() - pxyz[pxyz.size() - 2]).norm();
    const SurfacePoint dir{(end.u - before.u) / step3d, (end.theta - before.theta) / step3d};
    if (k <= 7) {
      const double t = kNotch[k - 1];
      const SurfacePoint target{sternum_level(t), sternum_theta(t)};
      const double chord = (trunk.on_cavity(end.u, end.theta, 0) - trunk.on_cavity(target.u, target.theta, 0)).norm();
      cart = hermite(end, {dir.u * chord, dir.theta * chord}, target, {0.0, -(end.theta - target.theta)}, 40);
      // Cartilages 6 and 7 run side by side towards the xiphoid, closer (12 mm) than their
      // sections' height: the lower one is moved down C, point by point, until its section
      // clears the one above (edges 1.5 mm apart: shell thickness and a margin).
      const double reach = 2.0 * kHalfHeight + 1.5;
      for (std::size_t i = 1; i + 1 < cart.size(); ++i)
        for (int it = 0; it < 60; ++it) {
          const Vec3 q = trunk.on_cavity(cart[i].u, cart[i].theta, kHalfDepth);
          double gap = 1e30;
          for (const Vec3& c : prev_cart) gap = std::min(gap, (q - c).norm());
          if (gap >= reach) break;
          cart[i].u -= 0.5 / trunk.spine_length();  // 0.5 mm down the torso
        }
    } else if (k <= 10) {
      // The cartilage continues the rib's own curve towards the costal margin; its tip is tied to
      // the cartilage above where it reaches it (E: the model does not fuse them).
      const std::vector<Vec3> full = to_xyz(trunk, full_path, kHalfDepth);
      double arc = 0.0;
      bool started = false, met = false;
      std::vector<double> cart_gap, cart_arc;  // per point of cart
      for (std::size_t i = 1; i < full_path.size(); ++i) {
        const double step = (full[i] - full[i - 1]).norm();
        arc += step;
        if (arc < length - 1e-9) continue;
        if (!started) {
          cart.push_back(end);
          cart_gap.push_back(1e30);
          cart_arc.push_back(length);
          started = true;
        }
        // It ends where it reaches a cartilage above (section edges in touch, plus the shell
        // thickness and 0.5 mm): running on along C it would cross it.
        const Vec3 q = trunk.on_cavity(full_path[i].u, full_path[i].theta, kHalfDepth);
        double gap = 1e30;
        for (const Vec3& c : prev_cart) gap = std::min(gap, (q - c).norm());
        // (At least two elements of cartilage are kept: a shorter end element would set the
        // time step.)
        if (arc >= length + 2.0 * spacing && gap < 2.0 * kHalfHeight + 1.5) {
          met = true;
          break;
        }
        cart.push_back(full_path[i]);
        cart_gap.push_back(gap);
        cart_arc.push_back(arc);
        if (arc >= length + kCartilage[k - 1]) break;
      }
      // Running parallel below the cartilage above without reaching it (10 under 9), it ends
      // where it comes closest, which its tip is then bent up to meet (below): run on to its
      // full length it ended 30 mm beyond cartilage 9, on nothing.
      if (!met && cart.size() > 2) {
        std::size_t closest = 0;
        for (std::size_t j = 0; j < cart.size(); ++j)
          if (cart_arc[j] >= length + 2.0 * spacing && (closest == 0 || cart_gap[j] < cart_gap[closest])) closest = j;
        if (closest > 0) cart.resize(closest + 1);
      }
      if (cart.size() < 2) cart = {end, {end.u + dir.u * 15.0, end.theta + dir.theta * 15.0}};
    } else {
      cart = {end, {end.u + dir.u * 15.0, end.theta + dir.theta * 15.0}};
    }

    // Stations: rib then cartilage, each resampled at about the mesh spacing.
    const std::vector<Vec3> cxyz = to_xyz(trunk, cart, kHalfDepth);
    if (k >= 5) prev_cart.insert(prev_cart.end(), cxyz.begin(), cxyz.end());
    double rib_len = 0.0, cart_len = 0.0;
    for (std::size_t i = 1; i < pxyz.size(); ++i) rib_len += (pxyz[i] - pxyz[i - 1]).norm();
    for (std::size_t i = 1; i < cxyz.size(); ++i) cart_len += (cxyz[i] - cxyz[i - 1]).norm();
    const int n_rib = std::max(2, static_cast<int>(std::lround(rib_len / spacing)));
    const int n_cart = std::max(1, static_cast<int>(std::lround(cart_len / spacing)));
    std::vector<SurfacePoint> stations = resample(path, pxyz, n_rib);
    const std::vector<SurfacePoint> cs = resample(cart, cxyz, n_cart);
    stations.insert(stations.end(), cs.begin() + 1, cs.end());

    for (int side = 0; side < 2; ++side) {
      const std::string sn_ = side_name(side);
      std::vector<SurfacePoint> st = stations;
      if (side == 0)
        for (SurfacePoint& p : st) p = mirror(p);
      Built b;
      b.stations = st;
      b.cartilage_first = n_rib;
      b.sections = make_sections(mesh, trunk, st, n_around, kHalfDepth, kHalfHeight, kHalfDepth,
                                 side == 0 ? mirror_y(normal) : normal, n_rib);
      // Costosternal joint: the cartilage's end section lies on the sternum's lateral face
      // (it arrives at the face's edge on C, but square to its own axis, up to 4 mm off the
      // face), where it is tied; the faces it lies on are the tie's main segments there.
      if (k <= 7) {
        std::vector<int> hit;
        seat_nodes(mesh, b.sections.ring.back(), sternum_lateral, 8.0, &hit);
        for (int f : hit) cage.joint_master.push_back(sternum_lateral[f]);
      }
      // Interchondral joint (8-10): the cartilage ends beside the cartilage above, its end
      // section 1.5-6 mm below that one's lower border (the sections clear by 1.5 mm where
      // they first come close). The tip is bent up to it: the end section is moved until its
      // nearest node lies on the cartilage above, where that node is tied. The faces holding
      // the above's own tied tip node are left out (a node carries ties or is tied, not both).
      if (k >= 8 && k <= 10 && !built[side].empty()) {
        const Built& above = built[side].back();
        const auto& R = above.sections.ring;
        std::vector<std::array<int, 4>> partner;
        for (std::size_t i = static_cast<std::size_t>(above.cartilage_first); i + 1 < R.size(); ++i)
          for (int m = 0; m < n_around; ++m) {
            const std::array<int, 4> q{R[i][m], R[i][(m + 1) % n_around], R[i + 1][(m + 1) % n_around], R[i + 1][m]};
            if (std::find(q.begin(), q.end(), above.tip) == q.end()) partner.push_back(q);
          }
        const std::vector<int>& end_ring = b.sections.ring.back();
        FaceHit best;
        int best_node = -1;
        for (int n : end_ring) {
          const FaceHit hit = closest_face(mesh, partner, mesh.nodes[n], 12.0);
          if (hit.face >= 0 && (best_node < 0 || hit.distance < best.distance)) {
            best = hit;
            best_node = n;
          }
        }
        if (best_node >= 0) {
          const Vec3 shift = best.point - mesh.nodes[best_node];
          for (int n : end_ring) mesh.nodes[n] += shift;
          mesh.nodes[best_node] = best.point;
          // The move has a radial part (the cartilage above lies deeper): the outer node, tied
          // to the flesh, goes back out onto C.
          const int outer = b.sections.outer.back();
          if (outer != best_node) {
            double u, theta, r;
            trunk.locate(mesh.nodes[outer], u, theta, r);
            mesh.nodes[outer] = trunk.on_cavity(u, theta, 0.0);
          }
          b.tip = best_node;
          cage.cartilage_end_nodes.push_back(best_node);
          cage.joint_master.push_back(partner[best.face]);
        }
      }
      const std::string head_body = fmt::format("rib_head_{}_{}", k, sn_);
      model.body(head_body, "thorax", fmt::format("{} rib {} head", sn_, k));
      const int head_part = model.part(head_body, fmt::format("{} rib {} head (rigid)", sn_, k), "thorax", sn_,
                                       "rib_head_rigid", "shell_rigid", Family::Shell, head_body);
      const int cortical = model.part(fmt::format("rib_{}_{}", k, sn_), fmt::format("{} rib {}, cortical shell", sn_, k),
                                      "thorax", sn_, "rib_cortical", "shell_rib", Family::Shell);
      const int trabecular =
          model.part(fmt::format("rib_{}_{}_core", k, sn_), fmt::format("{} rib {}, trabecular core", sn_, k),
                     "thorax", sn_, "rib_trabecular", "solid_hex", Family::Solid);
      const int cart_shell = model.part(fmt::format("cartilage_{}_{}", k, sn_),
                                        fmt::format("{} costal cartilage {}, perichondrium shell", sn_, k), "thorax",
                                        sn_, "cartilage", "shell_cartilage", Family::Shell);
      const int cart_core = model.part(fmt::format("cartilage_{}_{}_core", k, sn_),
                                       fmt::format("{} costal cartilage {}", sn_, k), "thorax", sn_, "cartilage",
                                       "solid_hex", Family::Solid);
      emit_tube(mesh, b.sections, 0, 1, head_part, trabecular);
      emit_tube(mesh, b.sections, 1, n_rib, cortical, trabecular);
      const int n_st = static_cast<int>(st.size());
      // Cartilages 1-10 end on the sternum or on the cartilage above, where their end is tied
      // (costosternal and interchondral joints): that last element is a part of its own, the
      // junction, which lies on its partner by design and is therefore left out of the rib
      // cage's self contact (as one leaves tied or merged elements out of a contact).
      const int junction =
          k <= 10 && n_st - 1 - n_rib >= 2
              ? model.part(fmt::format("junction_{}_{}", k, sn_),
                           fmt::format("{} costal cartilage {}, end on its {} (tied)", sn_, k,
                                       k <= 7 ? "sternal notch" : "cartilage above"),
                           "thorax", sn_, "cartilage", "shell_cartilage", Family::Shell)
              : cart_shell;
      const int split = junction == cart_shell ? n_st - 1 : n_st - 2;
      emit_tube(mesh, b.sections, n_rib, split, cart_shell, cart_core);
      emit_tube(mesh, b.sections, split, n_st - 1, junction, cart_core);
      // The open ends of the tube are closed by shells: the head (rigid) and the tip.
      const auto& first = b.sections.ring[0];
      const auto& last = b.sections.ring[n_st - 1];
      if (n_around == 4) {
        mesh.add_quad(head_part, {first[0], first[3], first[2], first[1]});
        mesh.add_quad(junction, {last[0], last[1], last[2], last[3]});
      }
      RibCage::RibInfo info;
      info.number = k;
      info.side = side;
      info.head_body = head_body;
      info.head_joint = side == 0 ? mirror_y(head) : head;
      info.length = rib_len;
      for (int i = 0; i < n_st; ++i) {
        info.outer_nodes.push_back(b.sections.ring[i][0]);
        // Stations 0 and 1 belong to the rigid rib head, which a constraint tie cannot move.
        // The whole section moves with its tied node (seat_cage), keeping its shape; but the
        // end section of a cartilage 8-10, its tip on the cartilage above, keeps its place.
        if (i > 1) {
          cage.tie_nodes.push_back(b.sections.outer[i]);
          const bool tip_end = k >= 8 && k <= 10 && i == n_st - 1;
          cage.tie_groups.push_back(tip_end ? std::vector<int>{b.sections.outer[i]} : b.sections.ring[i]);
        }
        info.half_breadth = std::max(info.half_breadth, std::abs(mesh.nodes[b.sections.ring[i][0]].y()));
      }
      info.end = mesh.nodes[b.sections.ring[n_rib][0]];
      if (k <= 7)
        for (int m = 0; m < n_around; ++m) cage.cartilage_end_nodes.push_back(last[m]);
      cage.ribs.push_back(info);
      built[side].push_back(std::move(b));
    }
  }

  const std::size_t end_node = mesh.nodes.size();  // nodes [first_node, end_node): sternum, ribs, cartilage

  // ---------------------------------------------------------------- clavicles
  // Outside C, in the thoracic flesh (which holds it; bones.cpp): from just in front of the
  // manubrium's upper lateral corner to 80 % of the way to the VIVA+ lateral landmark, so
  // that it stays clear of the shoulder cap (E).
  const double rc = cage.clavicle_radius;
  for (int side = 0; side < 2; ++side) {
    const std::string sn_ = side_name(side);
    const int sign = kSideSign[side];
    const Vec3 medial_landmark = landmark("clavicle_medial", sign);
    const Vec3 lateral = lerp(medial_landmark, landmark("clavicle_lateral", sign), 0.8);
    const double u_m = u_top, th_m = sign * sternum_theta(0.0);
    double u_l, th_l, r_l;
    trunk.locate(lateral, u_l, th_l, r_l);
    const int n = std::max(6, static_cast<int>(std::lround((lateral - medial_landmark).norm() / std::min(spacing, 12.0))));
    std::vector<Vec3> centre;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      const double u = lerp(u_m, u_l, t), th2 = lerp(th_m, th_l, t);
      const double clear = trunk.cavity_radius(u, th2) + rc + 1.5;
      const double r_end = lerp(clear, std::max(r_l, clear), t);
      const Frame f = trunk.frame(u);
      centre.push_back(f.origin + std::max(r_end, clear) * f.direction(th2));
    }
    cage.clavicle_path[side] = centre;
    const std::string body = fmt::format("clavicle_{}", sn_);
    model.body(body, "thorax", fmt::format("{} clavicle", sn_));
    const int part = model.part(body, fmt::format("{} clavicle (rigid)", sn_), "thorax", sn_, "bone_rigid",
                                "shell_rigid", Family::Shell, body);
    std::vector<std::vector<int>> rings;
    for (int i = 0; i <= n; ++i) {
      const Vec3 tangent = (centre[std::min(i + 1, n)] - centre[std::max(i - 1, 0)]).normalized();
      const Vec3 a = perpendicular(Vec3::UnitZ(), tangent), b = tangent.cross(a);
      std::vector<int> ring;
      for (int m = 0; m < 8; ++m) {
        const double phi = 2.0 * kPi * m / 8;
        ring.push_back(mesh.add_node(centre[i] + rc * (std::cos(phi) * a + std::sin(phi) * b)));
      }
      rings.push_back(ring);
    }
    for (int i = 0; i < n; ++i)
      for (int m = 0; m < 8; ++m)
        mesh.add_quad(part, {rings[i][m], rings[i][(m + 1) % 8], rings[i + 1][(m + 1) % 8], rings[i + 1][m]});
    for (int end = 0; end < 2; ++end) {
      const auto& ring = end == 0 ? rings.front() : rings.back();
      const int c = mesh.add_node(end == 0 ? centre.front() : centre.back());
      for (int m = 0; m < 8; ++m) {
        const int a = ring[m], b = ring[(m + 1) % 8];
        if (end == 0) mesh.add_triangle(part, a, c, b);
        else mesh.add_triangle(part, a, b, c);
      }
    }
    cage.clavicle_lateral[side] = centre.back();
    // Sternum nodes near the medial end are held by the clavicle (sterno-clavicular joint).
    for (int i = 0; i <= n_long; ++i)
      for (int j = 0; j <= n_across; ++j)
        for (int d = 0; d < 2; ++d)
          if ((mesh.nodes[sn[i][j][d]] - centre.front()).norm() < 16.0)
            cage.sternum_attachment[side].push_back(sn[i][j][d]);
  }

  // ---------------------------------------------------------------- viscera gap coverage
  // Mark the (level, angle) grid within 10 mm of every rib-layer station, then blur it.
  const double L = trunk.spine_length();
  std::vector<double> mask(static_cast<std::size_t>(kGapLevels) * kGapAngles, 0.0);
  auto mark = [&](double u, double theta, double half_height) {
    const double r = std::max(trunk.cavity_radius(u, theta), 30.0);
    const double reach = half_height + 10.0;
    const int du = static_cast<int>(std::ceil(reach / L * (kGapLevels - 1))) + 1;
    const int dt = static_cast<int>(std::ceil(reach / r / (2.0 * kPi) * kGapAngles)) + 1;
    const int iu0 = static_cast<int>(std::lround(u * (kGapLevels - 1)));
    const int it0 = static_cast<int>(std::lround((std::remainder(theta, 2.0 * kPi) + kPi) / (2.0 * kPi) * kGapAngles));
    for (int a = -du; a <= du; ++a)
      for (int b = -dt; b <= dt; ++b) {
        const int iu = iu0 + a;
        if (iu < 0 || iu >= kGapLevels) continue;
        const double su = a * L / (kGapLevels - 1), st = b * 2.0 * kPi / kGapAngles * r;
        if (su * su + st * st > reach * reach) continue;
        mask[iu * kGapAngles + ((it0 + b) % kGapAngles + kGapAngles) % kGapAngles] = 1.0;
      }
  };
  for (const auto& side : built)
    for (const Built& b : side)
      for (std::size_t i = 0; i + 1 < b.stations.size(); ++i)
        for (int q = 0; q < 4; ++q) {
          const double t = q / 4.0;
          mark(lerp(b.stations[i].u, b.stations[i + 1].u, t), lerp(b.stations[i].theta, b.stations[i + 1].theta, t),
               kHalfHeight);
        }
  for (int i = 0; i <= 4 * n_long; ++i) {
    const double t = double(i) / (4 * n_long);
    const double tw = sternum_theta(t);
    for (int j = 0; j <= 8; ++j) mark(sternum_level(t), -tw + 2.0 * tw * j / 8, 0.0);
  }
  // Blur: a few passes of a 3 x 3 box filter (about 15 mm of transition).
  for (int pass = 0; pass < 6; ++pass) {
    std::vector<double> next = mask;
    for (int iu = 0; iu < kGapLevels; ++iu)
      for (int it = 0; it < kGapAngles; ++it) {
        double sum = 0.0;
        int count = 0;
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b) {
            const int u2 = iu + a;
            if (u2 < 0 || u2 >= kGapLevels) continue;
            sum += mask[u2 * kGapAngles + (it + b + kGapAngles) % kGapAngles];
            ++count;
          }
        next[iu * kGapAngles + it] = std::max(mask[iu * kGapAngles + it], sum / count);
      }
    mask = next;
  }
  // Limit the gap's slope along the cavity wall to 0.5 (raising it only), so that the viscera
  // surface has no steps where the rib cage ends.
  std::vector<double> gap(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) gap[i] = 0.5 + (kRibLayer - 0.5) * std::min(1.0, mask[i]);
  // Where a rib-cage node lies deeper than that (rolled rib sections, the sternum's posterior
  // face, cartilage crossing inward), the gap within 15 mm of it is its depth below C plus
  // 2 mm, so that no node of the cage starts inside the viscera.
  for (std::size_t i = first_node; i < end_node; ++i) {
    double u, theta, radius;
    trunk.locate(mesh.nodes[i], u, theta, radius);
    const double need = trunk.cavity_radius(u, theta) - radius + 2.0;
    if (need <= 0.5) continue;
    const double r = std::max(trunk.cavity_radius(u, theta), 30.0);
    const int du = static_cast<int>(std::ceil(15.0 / L * (kGapLevels - 1))) + 1;
    const int dt = static_cast<int>(std::ceil(15.0 / r / (2.0 * kPi) * kGapAngles)) + 1;
    const int iu0 = static_cast<int>(std::lround(std::clamp(u, 0.0, 1.0) * (kGapLevels - 1)));
    const int it0 = static_cast<int>(std::lround((std::remainder(theta, 2.0 * kPi) + kPi) / (2.0 * kPi) * kGapAngles));
    for (int a = -du; a <= du; ++a)
      for (int b = -dt; b <= dt; ++b) {
        const int iu = iu0 + a;
        if (iu < 0 || iu >= kGapLevels) continue;
        double& g = gap[iu * kGapAngles + ((it0 + b) % kGapAngles + kGapAngles) % kGapAngles];
        g = std::max(g, need);
      }
  }
  const double du_mm = L / (kGapLevels - 1);
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (int iu = 0; iu < kGapLevels; ++iu) {
      const double u = double(iu) / (kGapLevels - 1);
      const double dt_mm = std::max(trunk.cavity_radius(u, kPi / 2), 30.0) * 2.0 * kPi / kGapAngles;
      for (int it = 0; it < kGapAngles; ++it) {
        double& g = gap[iu * kGapAngles + it];
        const double neighbours[4][2] = {{double(iu - 1), du_mm}, {double(iu + 1), du_mm}, {-1, dt_mm}, {-2, dt_mm}};
        for (const auto& nb : neighbours) {
          int a = iu, b = it;
          if (nb[0] >= 0) a = static_cast<int>(nb[0]);
          else b = nb[0] == -1 ? (it + 1) % kGapAngles : (it + kGapAngles - 1) % kGapAngles;
          if (a < 0 || a >= kGapLevels) continue;
          const double limit = gap[a * kGapAngles + b] - 0.5 * nb[1];
          if (g < limit - 1e-12) {
            g = limit;
            changed = true;
          }
        }
      }
    }
    if (!changed) break;
  }
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (gap[i] - 0.5) / (kRibLayer - 0.5);
  cage.coverage = mask;
  return cage;
}

double viscera_gap(const RibCage& cage, double u, double theta) {
  const double fu = std::clamp(u, 0.0, 1.0) * (kGapLevels - 1);
  const double ft = (std::remainder(theta, 2.0 * kPi) + kPi) / (2.0 * kPi) * kGapAngles;
  const int iu = std::min(static_cast<int>(fu), kGapLevels - 2);
  const int it = static_cast<int>(std::floor(ft)) % kGapAngles;
  const double wu = fu - iu, wt = ft - std::floor(ft);
  auto at = [&](int a, int b) { return cage.coverage[a * kGapAngles + (b % kGapAngles)]; };
  const double c = (1 - wu) * ((1 - wt) * at(iu, it) + wt * at(iu, it + 1)) + wu * ((1 - wt) * at(iu + 1, it) + wt * at(iu + 1, it + 1));
  return 0.5 + (kRibLayer - 0.5) * std::max(c, 0.0);  // above 1 where the cage lies deeper
}

}  // namespace hbm::body
