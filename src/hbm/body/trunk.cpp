// Torso and pelvis meshes. Pelvis dimensions (E unless marked): hip breadth sitting 363.7 mm
// [ANSUR] for the lateral flesh, the seat 92.1 mm below the hip joint centres (11.6 mm of
// flesh under the ischial tuberosities, VIVA+ landmarks S, so that the seated height chain
// gives the ANSUR sitting height 915.2 mm), buttock rear 25 mm behind the PSIS; the rigid
// pelvis block from the ischial tuberosities to the sacral plate / ASIS plane, 50 mm deep
// and 55-105 mm half-wide (inter-ischial 110.2, inter-ASIS 231.9 mm, VIVA+ C).
#include "hbm/body/trunk.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hbm/body/anthropometry.hpp"
#include "hbm/body/rib_ties.hpp"
#include "hbm/body/tet_split.hpp"

namespace hbm::body {

namespace {

constexpr double kMinFlesh = kTorsoMinFlesh;  // thinnest torso flesh over the cavity wall (mm)
// Viscera circumferential cell (times h) on the widest section. Every level has the same
// n_core cells across its rectangle, and at the thoracic inlet the cavity is only ~40 mm deep
// antero-posteriorly: 1.1 h gave 16 cells of 1.4 mm there (the lung's rings on the lateral
// sides, l = 0.9 mm, 2.1 us); 1.4 h gives 12.
constexpr double kVisceraCell = 1.4;

double angle_in(const Frame& f, const Vec3& d) { return std::atan2(d.dot(f.e2), d.dot(f.e1)); }

// Polar test in a level plane: inside the egg about the frame origin.
bool inside_egg(const Frame& f, const Egg& egg, const Vec3& p) {
  const Vec3 q = p - f.origin;
  const double x = q.dot(f.e1), y = q.dot(f.e2);
  const double rho = std::hypot(x, y);
  // Well inside or well outside: no angle needed.
  if (rho <= egg.inner_bound() + 1e-9) return true;
  if (rho > egg.outer_bound() + 1e-9) return false;
  return rho <= egg.radius(std::atan2(y, x)) + 1e-9;
}


// Radius along unit direction d of the polygon through the outline points of a tube level
// (the surface its outer ring cells actually have).
double polygon_radius(const TubeSpec& spec, const TubeLevel& level, const Vec3& d) {
  const Frame& f = level.frame;
  const int n = spec.n_theta;
  const double th = std::atan2(d.dot(f.e2), d.dot(f.e1));
  auto point = [&](int j) {
    const Vec3 r = ray_direction(spec, level, j);
    return Vec3(level.outer[j] * r.dot(f.e1), level.outer[j] * r.dot(f.e2), 0.0);
  };
  for (int j = 0; j < n; ++j) {
    const Vec3 a = point(j), b = point((j + 1) % n);
    const double ta = std::atan2(a.y(), a.x()), tb = std::atan2(b.y(), b.x());
    double span = std::remainder(tb - ta, 2.0 * kPi), off = std::remainder(th - ta, 2.0 * kPi);
    if (span < 0) continue;
    if (off < -1e-12 || off > span + 1e-12) continue;
    // Ray (cos th, sin th) meets the segment a-b.
    const Vec3 dir(std::cos(th), std::sin(th), 0.0), e = b - a;
    const double denom = dir.x() * e.y() - dir.y() * e.x();
    if (std::abs(denom) < 1e-12) return a.norm();
    const double t = (a.x() * e.y() - a.y() * e.x()) / denom;
    return t;
  }
  return level.outer[0];
}

}  // namespace

TrunkResult build_trunk(BodyModel& model, const TrunkGeometry& trunk, const RibCage& cage, const Skeleton& s,
                        const LimbSet& limbs) {
  Mesh& mesh = model.mesh;
  const double h = model.h;
  TrunkResult result;
  Exclusion exclusion;
  for (const LimbEnvelope& env : limbs.envelopes) exclusion.add(env);

  // ================================================================ torso
  {
    const int K = std::max(4, static_cast<int>(std::lround(trunk.spine_length() / h)));
    double max_perimeter = 0.0, max_cavity = 0.0;
    for (int k = 0; k <= K; ++k) {
      max_perimeter = std::max(max_perimeter, perimeter(trunk.skin(double(k) / K)));
      max_cavity = std::max(max_cavity, perimeter(trunk.cavity(double(k) / K)));
    }
    for (int k = 0; k <= K; ++k) result.torso_levels.push_back(double(k) / K);
    std::vector<double> ds(K, trunk.spine_length() / K);

    // Flesh: a hollow tube from the cavity wall C to the skin.
    TubeSpec fs;
    fs.hollow = true;
    fs.n_theta = circumferential_division(max_perimeter, h);
    const int n = fs.n_theta;
    std::vector<std::vector<double>> outer(K + 1, std::vector<double>(n)), floor = outer;
    // The clavicles lie in the flesh just under the skin: the skin keeps kClavicleCover above
    // them on the rays that pass within half a cell of a clavicle (the segment contact for
    // belt loading would otherwise start penetrated).
    constexpr double kClavicleCover = 3.0;
    struct Polar {
      double u, theta, r;
    };
    std::vector<Polar> clavicle;
    for (const auto& path : cage.clavicle_path)
      for (std::size_t i = 0; i + 1 < path.size(); ++i)
        for (int q = 0; q < 8; ++q) {
          Polar c;
          trunk.locate(lerp(path[i], path[i + 1], q / 8.0), c.u, c.theta, c.r);
          clavicle.push_back(c);
        }
    for (int k = 0; k <= K; ++k) {
      const double u = result.torso_levels[k];
      TubeLevel level;
      level.frame = trunk.frame(u);
      const Frame f = level.frame;
      const Egg skin = trunk.skin(u);
      auto own = [&](const Vec3& p) { return inside_egg(f, skin, p); };
      level.inner.resize(n);
      level.outer.resize(n);
      for (int j = 0; j < n; ++j) {
        const double th = 2.0 * kPi * j / n;
        level.inner[j] = trunk.cavity_radius(u, th);
        floor[k][j] = level.inner[j] + kMinFlesh;
        for (const Polar& c : clavicle) {
          const double du = (u - c.u) * trunk.spine_length();
          if (std::abs(du) >= 4.0 * h) continue;  // d is at least |du|: most of the clavicle is far
          const double dth = std::remainder(th - c.theta, 2.0 * kPi);
          // A bump with a gentle flank (slope 0.5) so that the cells over it stay well shaped.
          const double d = std::hypot(du, dth * c.r);
          if (d < 4.0 * h)
            floor[k][j] = std::max(floor[k][j], c.r + cage.clavicle_radius + kClavicleCover - 0.5 * std::max(0.0, d - 0.5 * h));
        }
        // The limbs are kept out over the whole cell span, not only on the ray: the faces
        // between two levels and two rays are ruled and cut into an arm that crosses the
        // torso surface obliquely. So a point counts as excluded when the limb envelopes
        // hold it shifted by up to one level spacing along the normal or one ray spacing
        // around the outline.
        const Vec3 d = f.direction(th), tangent = f.direction(th + 0.5 * kPi), normal = f.normal();
        auto clear = [&](const Vec3& p) {
          if (!own(p)) return false;
          const double arc = (p - f.origin).norm() * 2.0 * kPi / n;
          for (double a : {-1.0, -0.5, 0.0, 0.5, 1.0})
            for (double b : {-1.0, 0.0, 1.0})
              if (exclusion.contains(p + a * ds[0] * normal + b * arc * tangent, 0.5)) return false;
          return true;
        };
        outer[k][j] = cast_ray(f.origin, d, floor[k][j], 500.0, clear, nullptr, 0.5);
      }
      fs.levels.push_back(level);
    }
    lipschitz_lower(outer, 1.2, ds, 1.2);
    double mean_out = 0.0;
    for (int k = 0; k <= K; ++k)
      for (int j = 0; j < n; ++j) {
        outer[k][j] = std::max(outer[k][j], floor[k][j]);
        fs.levels[k].outer[j] = outer[k][j];
        mean_out += outer[k][j] - fs.levels[k].inner[j];
        result.min_flesh = std::min(result.min_flesh, outer[k][j] - fs.levels[k].inner[j]);
      }
    mean_out /= double(K + 1) * n;
    fs.radial = graded_radial(std::max(2, static_cast<int>(std::lround(mean_out / (1.05 * h)))), 1.1);
    fs.layer_bone.assign(K, 0);
    result.torso = build_tube(mesh, fs);
    const int thorax = model.part("thorax_flesh", "thoracic flesh", "thorax", "", "flesh_trunk", "solid_hex", Family::Solid);
    const int abdomen =
        model.part("abdomen_flesh", "abdominal flesh", "abdomen", "", "flesh_trunk", "solid_hex", Family::Solid);
    const double ud = trunk.diaphragm_level();
    for (const TubeCell& cell : result.torso.cells) {
      const double u = 0.5 * (result.torso_levels[cell.layer] + result.torso_levels[cell.layer + 1]);
      mesh.add_hex(u < ud ? abdomen : thorax, cell.hex);
      ++result.n_hex;
    }
    for (int k = 0; k < K; ++k)
      for (const auto& q : result.torso.inner_wall(k)) result.cavity_wall.push_back(q);
    seat_cage(mesh, cage, result.cavity_wall);  // the tied rib cage onto the flesh's faces
    for (int k = 0; k <= K; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i <= fs.n_radial(); ++i) result.torso_flesh_nodes.push_back(result.torso.ring(k, j, i));

    // Viscera: a filled tube inside C, `viscera_gap` short of it where the rib cage lies.
    TubeSpec vs;
    vs.n_theta = circumferential_division(max_cavity, kVisceraCell * h);
    const int nv = vs.n_theta;
    const double core_cell = 0.55 * max_cavity / kPi / (nv / 4);
    double mean_in = 0.0;
    // The rings (lung) at least 8 mm deep where the cavity is shallow (upper thorax, by the
    // spine), 2 mm per ring of the default mesh: 4 mm gave 1.3 mm rings there, l = 0.86 mm,
    // 2.0 us at the lung's 425 m/s. The boneless core (heart, 148 m/s) takes up the
    // difference. Coarse meshes have fewer rings and keep 4 mm.
    const double visc_floor = std::clamp(0.9 * h, 4.0, 8.0);
    // The core no wider than 1.5 times its depth: at the inlet a 3:1 rectangle made the
    // first lung rings at its corners thin rhombi (scaled Jacobian 0.21, l 0.87 mm). Only
    // with 8 or more core cells a side: the 4 of a coarse mesh cannot follow the cavity
    // around a narrowed rectangle (viscera 1.6 mm through the wall at 25 mm).
    const double visc_aspect = nv >= 32 ? 1.5 : 0.0;
    for (int k = 0; k <= K; ++k) {
      const double u = result.torso_levels[k];
      TubeLevel level;
      level.frame = trunk.frame(u);
      // The lowest level sits 1 mm above the pelvis top plane, where the rigid pelvis' top
      // face (a shell 1 mm thick in the viscera's contact) lies.
      if (k == 0) level.frame.origin += 1.0 * level.frame.normal();
      const Frame f = level.frame;
      // Beside the gap, the viscera keep clear of the sag of the flesh's chords between its rays
      // on C (chord^2 / 8 R, R the cavity's corner radius): 1.3 mm at 25 mm cells, 0.2 at 9.
      const Egg cav = trunk.cavity(u);
      const double chord = 2.0 * kPi * std::max(cav.left, cav.front) / n;
      const double sag = chord * chord / (8.0 * 0.85 * std::min(cav.front, cav.left));
      auto viscera = [&](const Vec3& d) {
        const double th = angle_in(f, d);
        return trunk.cavity_radius(u, th) - viscera_gap(cage, u, th) - sag;
      };
      fit_core(level, vs, viscera, 0.55, 0.0, 0.0, core_cell, visc_floor, visc_aspect);
      for (int j = 0; j < nv; ++j)
        mean_in += level.outer[j] - (rectangle_node(vs, level, j) - f.origin).norm();
      vs.levels.push_back(level);
    }
    // The outline made Lipschitz (lowered only, so never nearer the wall), as the flesh's: the
    // gap grows steeply beside the deepest rib-cage nodes, and unsmoothed the ring cells there
    // shear to scaled Jacobians below 0.2.
    {
      std::vector<std::vector<double>> rho(K + 1, std::vector<double>(nv));
      for (int k = 0; k <= K; ++k) rho[k] = vs.levels[k].outer;
      lipschitz_lower(rho, 0.8, ds, 0.8);
      for (int k = 0; k <= K; ++k)
        for (int j = 0; j < nv; ++j) {
          const TubeLevel& level = vs.levels[k];
          const double floor_j = (rectangle_node(vs, level, j) - level.frame.origin).norm() + visc_floor;
          const double lowered = std::max(rho[k][j], std::min(floor_j, level.outer[j]));
          mean_in += lowered - level.outer[j];
          vs.levels[k].outer[j] = lowered;
        }
    }
    mean_in /= double(K + 1) * nv;
    vs.radial = graded_radial(std::max(2, static_cast<int>(std::lround(mean_in / (1.3 * h)))), 1.0);
    vs.layer_bone.assign(K, 0);
    const TubeMesh viscera = build_tube(mesh, vs);
    const int lung = model.part("viscera_lung", "thoracic viscera, outer lung-like region", "thorax", "", "lung",
                                "solid_hex", Family::Solid);
    const int heart = model.part("viscera_heart", "thoracic viscera, inner heart-like low-shear region", "thorax", "",
                                 "heart", "solid_hex", Family::Solid);
    const int liver = model.part("viscera_liver", "abdominal viscera below the diaphragm, liver-like", "abdomen", "",
                                 "liver", "solid_hex", Family::Solid);
    for (const TubeCell& cell : viscera.cells) {
      const double u = 0.5 * (result.torso_levels[cell.layer] + result.torso_levels[cell.layer + 1]);
      const int part = u < ud ? liver : (cell.zone == CellZone::Core ? heart : lung);
      mesh.add_hex(part, cell.hex);
      ++result.n_hex;
    }
  }

  // ================================================================ pelvis
  {
    const double chain = (s.l5s1 - s.h_point).norm() + (s.vertex - s.l5s1).norm();
    const double z_seat = s.h_point.z() - (body_targets().sitting_height - chain);
    const Plane top = trunk.bottom_plane();
    const Vec3 bottom_origin(-68.0, 0.0, z_seat);
    // Top origin: on the pelvis top plane above x = -66.
    Vec3 top_origin(-66.0, 0.0, 0.0);
    top_origin.z() = top.point.z() - top.normal.x() * (top_origin.x() - top.point.x()) / top.normal.z();
    const double height = (top_origin - bottom_origin).norm();
    const int K = std::max(4, static_cast<int>(std::lround(height / h)));
    const Frame torso0 = trunk.frame(0.0);
    const Egg torso_skin = trunk.skin(0.0);
    // Rear and lateral skin radii about the pelvis origin by height fraction v (E).
    struct Row {
      double v, back, lateral;
    };
    const Row rows[] = {{0.0, 62, 126}, {0.12, 78, 165}, {0.35, 84, 177}, {0.65, 84, 178}};
    auto pelvis_egg = [&](double v, const Frame& f) {
      Egg e;
      e.front = 300.0;  // the hip planes cut the front
      e.p = 2.4;
      e.p_back = 2.6;
      const double off = (torso0.origin - f.origin).dot(f.e1);  // matches the torso's outline at the top
      const double top_back = torso_skin.back - off, top_lat = torso_skin.left;
      double back = rows[3].back, lat = rows[3].lateral;
      if (v >= rows[3].v) {
        const double t = smoothstep((v - rows[3].v) / (1.0 - rows[3].v));
        back = lerp(rows[3].back, top_back, t);
        lat = lerp(rows[3].lateral, top_lat, t);
      } else {
        for (int i = 1; i < 4; ++i)
          if (v <= rows[i].v) {
            const double t = (v - rows[i - 1].v) / (rows[i].v - rows[i - 1].v);
            back = lerp(rows[i - 1].back, rows[i].back, t);
            lat = lerp(rows[i - 1].lateral, rows[i].lateral, t);
            break;
          }
      }
      e.back = back;
      e.left = e.right = lat;
      return e;
    };
    // Bone block: 45 mm deep, 55 -> 105 mm half-wide from the ischia to the top (E).
    auto bone_ry = [&](double z) {
      return z < 0 ? lerp(55.0, 78.0, clamp01((z + 77.0) / 77.0)) : lerp(78.0, 105.0, clamp01(z / 85.0));
    };
    constexpr double kBoneRx = 45.0, kInnerLayer = 14.0, kLayerGap = 0.3;
    std::vector<Frame> frames;
    std::vector<Egg> eggs;
    for (int k = 0; k <= K; ++k) {
      const double v = double(k) / K;
      frames.push_back(make_frame(lerp(bottom_origin, top_origin, v), blend_directions(Vec3::UnitZ(), top.normal, v),
                                  Vec3::UnitX()));
      Egg egg = pelvis_egg(v, frames.back());
      const double shrink = v < 0.12 ? lerp(0.88, 1.0, v / 0.12) : 1.0;  // bottom rounding (E)
      egg.back *= shrink;
      egg.left *= shrink;
      egg.right *= shrink;
      eggs.push_back(egg);
    }
    auto skin_inside = [&](int k, const Vec3& p) {
      for (int side = 0; side < 2; ++side)
        if (limbs.hip_plane[side].distance(p) > -0.5) return false;
      return inside_egg(frames[k], eggs[k], p);
    };
    // Inner layer outline: the bone ellipse grown by the layer, kept 8 mm inside the skin.
    auto inner_radius = [&](int k, const Vec3& d) {
      const Frame& f = frames[k];
      const double ry = bone_ry(std::max(f.origin.z(), landmark("ischium").z()));
      const double a = kBoneRx + kInnerLayer, b = ry + kInnerLayer;
      const double c = d.dot(f.e1), sn = d.dot(f.e2);
      const double ellipse = 1.0 / std::sqrt(c * c / (a * a) + sn * sn / (b * b));
      const double skin = cast_ray(f.origin, d, 1.0, 500.0, [&](const Vec3& p) { return skin_inside(k, p); }, nullptr, 0.0);
      return std::min(ellipse, skin - 8.0);
    };

    // Inner tetrahedral layer with the bone block.
    TubeSpec is;
    is.n_theta = circumferential_division(2.0 * kPi * (0.5 * (kBoneRx + 95.0) + kInnerLayer), h);
    const int ni = is.n_theta;
    const double core_cell = 2.0 * 90.0 / (ni / 4);
    is.bone = bone_block(ni, kBoneRx + core_cell, kBoneRx + core_cell, 80.0 + core_cell, 80.0 + core_cell, kBoneRx, 78.0);
    const double z_bone = landmark("ischium").z();
    for (int k = 0; k <= K; ++k) {
      TubeLevel level;
      level.frame = frames[k];
      level.bone_rx = kBoneRx;
      level.bone_ry = bone_ry(std::max(frames[k].origin.z(), z_bone));
      fit_core(level, is, [&](const Vec3& d) { return inner_radius(k, d); }, 0.3, level.bone_rx, level.bone_ry,
               0.5 * core_cell, 3.0);
      // The layer is kInnerLayer thick outside the core along each ray, thinner where the
      // hip planes come close to the bone block (front, between the thighs): the layer, the
      // layer gap and the outer flesh's 4 mm floor must all stay behind the hip planes,
      // which the thighs' flesh starts on (at least 3 mm of layer is kept).
      for (int j = 0; j < ni; ++j) {
        const Vec3 r = rectangle_node(is, level, j) - level.frame.origin;
        const double d = r.norm();
        const double skin = cast_ray(level.frame.origin, r / d, d, 500.0, [&](const Vec3& p) { return skin_inside(k, p); },
                                     nullptr, 0.0);
        level.outer[j] = d + std::clamp(skin - d - 4.0 - kLayerGap - 0.5, 3.0, kInnerLayer);
      }
      is.levels.push_back(level);
    }
    is.radial = graded_radial(std::max(1, static_cast<int>(std::lround(kInnerLayer / (1.05 * h)))), 1.0);
    for (int k = 0; k < K; ++k)
      is.layer_bone.push_back(0.5 * (frames[k].origin.z() + frames[k + 1].origin.z()) > z_bone);
    result.pelvis = build_tube(mesh, is);
    const TubeMesh& tube = result.pelvis;
    const int inner = model.part("pelvis_inner_flesh", "pelvis inner flesh layer (tetrahedra)", "pelvis", "",
                                 "pelvis_inner", "solid_tet", Family::Solid);
    model.body("pelvis", "pelvis", "pelvis and sacrum (rigid)");
    const int bone = model.part("pelvis_bone", "pelvis (rigid shell)", "pelvis", "", "bone_rigid", "shell_rigid",
                                Family::Shell, "pelvis");
    const int sacrum = model.part("sacrum", "sacrum (rigid shell)", "pelvis", "", "bone_rigid", "shell_rigid",
                                  Family::Shell, "pelvis");
    std::vector<int> all(tube.cells.size());
    for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<int>(c);
    for (const auto& kuhn : conforming_kuhn(mesh, tube, all)) {  // no slivers (tet_split.hpp)
      for (const auto& t : kuhn_tets(kuhn)) mesh.add_tet(inner, t);
      result.n_tet += 6;
    }
    const BoneBlock& b = is.bone;
    const int walls_b = b.b1 - b.b0;  // bone_wall order: per b (a1 wall, a0 wall), then per a (b1, b0)
    for (int k = 0; k < K; ++k) {
      if (!is.layer_bone[k]) continue;
      const auto walls = tube.bone_wall(k);
      for (std::size_t q = 0; q < walls.size(); ++q) {
        const bool back_wall = q < static_cast<std::size_t>(2 * walls_b) && q % 2 == 1;
        mesh.add_quad(back_wall ? sacrum : bone, walls[q]);
      }
      if (k == 0 || !is.layer_bone[k - 1])
        for (const auto& q : tube.bone_face(k, false)) mesh.add_quad(bone, q);
      if (k == K - 1 || !is.layer_bone[k + 1])
        for (const auto& q : tube.bone_face(k + 1, true)) mesh.add_quad(bone, q);
    }

    // Outer flesh: a hollow tube from just outside the inner layer to the skin.
    TubeSpec os;
    os.hollow = true;
    os.n_theta = circumferential_division(perimeter(Egg{84, 84, 178, 178, 2.4, 2.4}), h);
    const int no = os.n_theta;
    std::vector<std::vector<double>> outer(K + 1, std::vector<double>(no)), floor = outer;
    for (int k = 0; k <= K; ++k) {
      TubeLevel level;
      level.frame = frames[k];
      level.inner.resize(no);
      level.outer.resize(no);
      for (int j = 0; j < no; ++j) {
        const Vec3 d = frames[k].direction(2.0 * kPi * j / no);
        // The inner tube's outline is a polygon through its ray points; a 0.3 mm gap keeps the
        // two meshes from crossing between them.
        level.inner[j] = polygon_radius(is, is.levels[k], d) + kLayerGap;
      }
      // How far each ray may move out: its 4 mm flesh floor stays 0.5 mm inside the skin
      // (beyond it the outer flesh would bulge into the thighs).
      std::vector<double> room(no);
      for (int j = 0; j < no; ++j) {
        const Vec3 d = frames[k].direction(2.0 * kPi * j / no);
        const double skin = cast_ray(frames[k].origin, d, level.inner[j], 500.0,
                                     [&](const Vec3& p) { return skin_inside(k, p); }, nullptr, 0.0);
        room[j] = std::max(level.inner[j], skin - 4.5);
      }
      // The outer flesh's own faces are chords between its rays, which cut inside the inner
      // layer's outline where that has a vertex between two rays at a convex corner (1.35 mm
      // at 9 mm, 5 mm at 25 mm): both rays move out until the chord passes the vertex plus
      // the gap, as far as the skin leaves room.
      for (int m = 0; m < ni; ++m) {
        const TubeLevel& il = is.levels[k];
        const Vec3 r = il.outer[m] * ray_direction(is, il, m);
        const double x = r.dot(frames[k].e1), y = r.dot(frames[k].e2), rho = std::hypot(x, y);
        double phi = std::atan2(y, x);
        if (phi < 0) phi += 2.0 * kPi;
        const int j0 = std::min(no - 1, static_cast<int>(phi / (2.0 * kPi / no))), j1 = (j0 + 1) % no;
        const double t0 = 2.0 * kPi * j0 / no, t1 = 2.0 * kPi * (j0 + 1) / no;
        const Vec3 a(level.inner[j0] * std::cos(t0), level.inner[j0] * std::sin(t0), 0.0);
        const Vec3 b(level.inner[j1] * std::cos(t1), level.inner[j1] * std::sin(t1), 0.0);
        const Vec3 dir(std::cos(phi), std::sin(phi), 0.0), e = b - a;
        const double denom = dir.x() * e.y() - dir.y() * e.x();
        if (std::abs(denom) < 1e-12) continue;
        const double chord = (a.x() * e.y() - a.y() * e.x()) / denom;  // chord radius along phi
        const double need = rho + kLayerGap;
        if (chord < need) {
          level.inner[j0] = std::min(level.inner[j0] * need / chord, room[j0]);
          level.inner[j1] = std::min(level.inner[j1] * need / chord, room[j1]);
        }
      }
      for (int j = 0; j < no; ++j) {
        const Vec3 d = frames[k].direction(2.0 * kPi * j / no);
        floor[k][j] = level.inner[j] + 4.0;
        outer[k][j] = cast_ray(frames[k].origin, d, floor[k][j], 500.0, [&](const Vec3& p) { return skin_inside(k, p); },
                               nullptr, 0.0);
      }
      os.levels.push_back(level);
    }
    std::vector<double> ds(K, height / K);
    lipschitz_lower(outer, 1.2, ds, 1.2);
    double mean_out = 0.0;
    for (int k = 0; k <= K; ++k)
      for (int j = 0; j < no; ++j) {
        outer[k][j] = std::max(outer[k][j], floor[k][j]);
        os.levels[k].outer[j] = outer[k][j];
        mean_out += outer[k][j] - os.levels[k].inner[j];
      }
    mean_out /= double(K + 1) * no;
    os.radial = graded_radial(std::max(2, static_cast<int>(std::lround(mean_out / (1.05 * h)))), 1.1);
    os.layer_bone.assign(K, 0);
    const TubeMesh outer_tube = build_tube(mesh, os);
    const int outer_flesh =
        model.part("pelvis_outer_flesh", "pelvis outer flesh", "pelvis", "", "flesh_trunk", "solid_hex", Family::Solid);
    for (const TubeCell& cell : outer_tube.cells) {
      mesh.add_hex(outer_flesh, cell.hex);
      ++result.n_hex;
    }
  }
  return result;
}

void attach_embedded(BodyModel& model, const std::vector<int>& flesh_parts, const std::vector<EmbeddedBone>& bones) {
  Mesh& mesh = model.mesh;
  std::vector<char> is_flesh(mesh.parts.size(), 0);
  for (int p : flesh_parts) is_flesh[p] = 1;
  // Nodes of the flesh parts.
  std::vector<char> flesh_node(mesh.nodes.size(), 0);
  for (const Solid& e : mesh.solids)
    if (is_flesh[e.part])
      for (int n : e.n) flesh_node[n] = 1;
  std::vector<int> owner(mesh.nodes.size(), -1);
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const EmbeddedBone& bone = bones[b];
    RigidBody& body = model.body(bone.body);
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
      if (!flesh_node[i] || owner[i] >= 0) continue;
      const Vec3& p = mesh.nodes[i];
      if ((p.array() < bone.lo.array()).any() || (p.array() > bone.hi.array()).any()) continue;
      if (!bone.inside(p)) continue;
      owner[i] = static_cast<int>(b);
      body.extra_nodes.push_back(static_cast<int>(i));
    }
  }
  // Flesh elements whose corners all belong to one bone move rigidly: they are dropped.
  std::vector<Solid> kept;
  kept.reserve(mesh.solids.size());
  for (const Solid& e : mesh.solids) {
    bool drop = is_flesh[e.part];
    if (drop) {
      const int o = owner[e.n[0]];
      for (int n : e.n)
        if (owner[n] < 0 || owner[n] != o) drop = false;
    }
    if (!drop) kept.push_back(e);
  }
  mesh.solids = std::move(kept);
}

}  // namespace hbm::body
