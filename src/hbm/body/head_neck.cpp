// Head and neck. Head dimensions (C from ANSUR II, matched subset, anthropometry-m50.md 5):
// length 198.7, breadth 153.7, circumference 571.6, bizygomatic breadth 141.0, menton-sellion
// 122.1 mm; vertex 104.5 mm above the VIVA+ head centre of gravity (skeleton.cpp). Flesh
// thickness (E): scalp 6 mm, face 12 mm, head base 5 mm. Neck (E): circumference at the base
// 422.7 and at mid height 385.0 mm [ANSUR]; cervical column section 20 x 28 mm.
#include "hbm/body/head_neck.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <tuple>

#include "hbm/body/neck_base.hpp"
#include "hbm/body/segment.hpp"

namespace hbm::body {

namespace {

constexpr double kHeadBase = 630.0;   // flat head base behind the jaw (z, mm): 6.5 mm above C1's top
constexpr double kJawBack = -140.0;   // the face/jaw primitive lies in front of this x (at least)
// The neck's section (E, ANSUR circumferences): base and mid height.
constexpr Egg kNeckBase{92, 45, 66, 66, 2.2, 2.2}, kNeckMid{86, 40, 59, 59, 2.2, 2.2};
constexpr double kNeckBoneRx = 10.0, kNeckFloor = 4.0;
constexpr double kCoreSlope = 0.7;  // largest change of the neck core extents per mm along the column

bool in_ellipsoid(const Vec3& p, const Vec3& c, const Vec3& a) {
  const Vec3 q = (p - c).cwiseQuotient(a);
  return q.squaredNorm() <= 1.0;
}

}  // namespace

HeadNeck build_head_neck(BodyModel& model, const Skeleton& s, const TrunkGeometry& trunk) {
  Mesh& mesh = model.mesh;
  const double h = model.h;
  HeadNeck out;
  out.head_base_z = kHeadBase;

  // ---------------------------------------------------------------- head primitives
  const Vec3 cranium_c(-140.0, 0.0, s.vertex.z() - 109.2), cranium_a(100.0, 78.5, 109.2);
  const Vec3 face_c(-85.0, 0.0, 612.0), face_a(58.0, 76.0, 80.0);
  // Below the head base the jaw must stay in front of the neck's core block (C1-C3 bodies,
  // one core cell and the neck's 4 mm flesh floor in front of them) plus 1 mm: otherwise the
  // head flesh lies inside the neck. The core cell grows with the mesh size (coarse builds).
  const int neck_nt = circumferential_division(perimeter(kNeckBase), h);
  const double neck_core_cell = 0.6 * perimeter(kNeckBase) / kPi / (neck_nt / 4);
  double spine_front = -1e30;
  for (int c = 0; c < 3; ++c) spine_front = std::max(spine_front, s.cervical[c].centre.x());
  const double jaw_back = std::max(kJawBack, spine_front + kNeckBoneRx + neck_core_cell + kNeckFloor + 1.0);
  auto primitive = [&](const Vec3& p) {
    if (p.z() >= kHeadBase && in_ellipsoid(p, cranium_c, cranium_a)) return true;
    return p.x() >= jaw_back && in_ellipsoid(p, face_c, face_a);
  };
  const Vec3 centre(-108.0, 0.0, 650.0);
  out.head = HeadEnvelope(centre, primitive, 220.0);

  // ---------------------------------------------------------------- cubed sphere
  const int n = std::max(4, static_cast<int>(std::lround(570.0 / (4.0 * h))));
  std::map<std::tuple<int, int, int>, int> lattice;  // integer cube-surface point -> direction index
  std::vector<Vec3> dirs;
  std::vector<std::array<int, 4>> quads;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      std::vector<std::vector<int>> grid(n + 1, std::vector<int>(n + 1));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          int key[3];
          key[axis] = sign * n;
          key[(axis + 1) % 3] = 2 * i - n;
          key[(axis + 2) % 3] = 2 * j - n;
          const auto k = std::make_tuple(key[0], key[1], key[2]);
          auto it = lattice.find(k);
          if (it == lattice.end()) {
            Vec3 c;
            c[axis] = sign;
            c[(axis + 1) % 3] = std::tan(kPi / 4.0 * (2.0 * i / n - 1.0));
            c[(axis + 2) % 3] = std::tan(kPi / 4.0 * (2.0 * j / n - 1.0));
            it = lattice.emplace(k, static_cast<int>(dirs.size())).first;
            dirs.push_back(c.normalized());
          }
          grid[i][j] = it->second;
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) quads.push_back({grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
    }
  // Skin radius from the envelope, then made Lipschitz over the sphere (rounds the crease
  // where the flat base meets the cranium).
  const int nd = static_cast<int>(dirs.size());
  std::vector<double> radius(nd);
  for (int i = 0; i < nd; ++i) radius[i] = out.head.radius(dirs[i]);
  std::vector<std::vector<int>> neighbours(nd);
  for (const auto& q : quads)
    for (int e = 0; e < 4; ++e) {
      neighbours[q[e]].push_back(q[(e + 1) % 4]);
      neighbours[q[(e + 1) % 4]].push_back(q[e]);
    }
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool changed = false;
    for (int i = 0; i < nd; ++i)
      for (int j : neighbours[i]) {
        const double angle = std::acos(std::clamp(dirs[i].dot(dirs[j]), -1.0, 1.0));
        const double limit = radius[j] + 0.9 * angle * radius[j];
        if (radius[i] > limit + 1e-9) {
          radius[i] = limit;
          changed = true;
        }
      }
    if (!changed) break;
  }
  std::vector<Vec3> skin(nd), normal(nd, Vec3::Zero());
  for (int i = 0; i < nd; ++i) skin[i] = centre + radius[i] * dirs[i];
  for (const auto& q : quads) {
    Vec3 nq = (skin[q[2]] - skin[q[0]]).cross(skin[q[3]] - skin[q[1]]);
    if (nq.dot(skin[q[0]] - centre) < 0) nq = -nq;
    for (int c : q) normal[c] += nq;
  }
  // Flesh thickness: scalp, face, base (E).
  auto thickness = [&](const Vec3& d) {
    const double face = smoothstep((d.x() - 0.15) / 0.45) * smoothstep((0.35 - d.z()) / 0.5);
    const double base = smoothstep((-d.z() - 0.45) / 0.3) * (1.0 - face);
    return 6.0 + 6.0 * face - 1.0 * base;
  };
  double mean_t = 0.0;
  for (int i = 0; i < nd; ++i) mean_t += thickness(dirs[i]) / nd;
  const int n_layers = std::max(1, static_cast<int>(std::lround(mean_t / h)));
  // The skull is the skin moved inward along its normals; where that folds a cell (concave
  // spots under the jaw) the thickness is reduced there until every cell is well shaped.
  std::vector<double> t(nd);
  for (int i = 0; i < nd; ++i) t[i] = thickness(dirs[i]);
  std::vector<Vec3> inner(nd);
  for (int pass = 0; pass < 20; ++pass) {
    for (int i = 0; i < nd; ++i) inner[i] = skin[i] - t[i] * normal[i].normalized();
    bool changed = false;
    for (const auto& q : quads) {
      std::array<Vec3, 8> x{inner[q[0]], inner[q[1]], inner[q[2]], inner[q[3]], skin[q[0]], skin[q[1]], skin[q[2]], skin[q[3]]};
      double vol = hex_volume(x);
      if (vol < 0) {  // the corner order may be reversed on some cube faces
        for (int c = 0; c < 4; ++c) std::swap(x[c], x[c + 4]);
        vol = -vol;
      }
      double worst = 1.0;
      for (int c = 0; c < 4; ++c) {
        const Vec3 e1 = x[(c + 1) % 4] - x[c], e2 = x[(c + 3) % 4] - x[c], e3 = x[c + 4] - x[c];
        worst = std::min(worst, e1.cross(e2).dot(e3) / (e1.norm() * e2.norm() * e3.norm()) * (vol > 0 ? 1 : -1));
      }
      if (std::abs(worst) < 0.2 || vol <= 0) {
        for (int c : q) t[c] = std::max(2.0, 0.8 * t[c]);
        changed = true;
      }
    }
    if (!changed) break;
  }
  std::vector<std::vector<int>> layer(n_layers + 1, std::vector<int>(nd));
  for (int i = 0; i < nd; ++i)
    for (int l = 0; l <= n_layers; ++l) layer[l][i] = mesh.add_node(lerp(inner[i], skin[i], double(l) / n_layers));
  model.body("skull", "head", "skull (rigid)");
  const int skull = model.part("skull", "skull (rigid shell)", "head", "", "bone_rigid", "shell_rigid", Family::Shell,
                               "skull");
  const int flesh =
      model.part("head_flesh", "scalp and face flesh", "head", "", "head_flesh", "solid_hex", Family::Solid);
  const int skin_part = model.part("head_skin", "head skin (membrane)", "head", "", "skin", "shell_skin", Family::Shell);
  for (const auto& q : quads) {
    for (int l = 0; l < n_layers; ++l)
      mesh.add_hex(flesh, {layer[l][q[0]], layer[l][q[1]], layer[l][q[2]], layer[l][q[3]], layer[l + 1][q[0]],
                           layer[l + 1][q[1]], layer[l + 1][q[2]], layer[l + 1][q[3]]});
    // Shells with outward normals.
    std::array<int, 4> a{layer[0][q[0]], layer[0][q[1]], layer[0][q[2]], layer[0][q[3]]};
    std::array<int, 4> b{layer[n_layers][q[0]], layer[n_layers][q[1]], layer[n_layers][q[2]], layer[n_layers][q[3]]};
    const Vec3 na = (mesh.nodes[a[2]] - mesh.nodes[a[0]]).cross(mesh.nodes[a[3]] - mesh.nodes[a[1]]);
    if (na.dot(mesh.nodes[a[0]] - centre) < 0) {
      std::swap(a[1], a[3]);
      std::swap(b[1], b[3]);
    }
    mesh.add_quad(skull, a);
    mesh.add_quad(skin_part, b);
  }
  // Vertex: the skin node highest along the head's vertical axis.
  const Vec3 head_up = (s.vertex - s.head_cog).normalized();
  double best = -1e30;
  for (int i = 0; i < nd; ++i) {
    const double z = (mesh.nodes[layer[n_layers][i]] - s.head_cog).dot(head_up);
    if (z > best) {
      best = z;
      out.vertex_node = layer[n_layers][i];
    }
  }

  // ---------------------------------------------------------------- neck
  {
    std::vector<Vec3> spine{s.c7t1};
    for (int i = 6; i >= 1; --i) spine.push_back(s.cervical[i].centre);
    spine.push_back(s.cervical[0].centre);
    const Vec3 up_dir = (s.cervical[0].centre - s.cervical[1].centre).normalized();
    const double top_z = kHeadBase - 0.5;
    spine.push_back(s.cervical[0].centre + (top_z - s.cervical[0].centre.z()) / up_dir.z() * up_dir);
    std::vector<double> arc(spine.size(), 0.0);
    for (std::size_t i = 1; i < spine.size(); ++i) arc[i] = arc[i - 1] + (spine[i] - spine[i - 1]).norm();
    auto at = [&](double v) {
      const double a = v * arc.back();
      for (std::size_t i = 1; i < arc.size(); ++i)
        if (a <= arc[i]) return lerp(spine[i - 1], spine[i], (a - arc[i - 1]) / (arc[i] - arc[i - 1]));
      return spine.back();
    };
    const int K = std::max(4, static_cast<int>(std::lround(arc.back() / h)));
    const Vec3 n_bottom = trunk.top_plane().normal;
    // The neck must stay out of the head: not only at its levels but over the whole span
    // between two levels, because the ruled faces between level rings cut under the jaw
    // (a nearly horizontal surface) when only the level planes are tested. The head is
    // therefore swept along the column by one level spacing each way.
    const double level_ds = arc.back() / K;
    Exclusion exclusion;
    {
      Vec3 lo, hi;
      out.head.bounds(lo, hi);
      const Vec3 grow = Vec3::Constant(level_ds);
      const HeadEnvelope head = out.head;
      exclusion.add(
          [head, level_ds, up_dir](const Vec3& p, double c) {
            for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0})
              if (head.inside(p + t * level_ds * up_dir, c)) return true;
            return false;
          },
          lo - grow, hi + grow);
    }
    TubeSpec ts;
    const Egg base = kNeckBase, mid = kNeckMid;
    ts.n_theta = neck_nt;
    const int nt = ts.n_theta;
    const double core_cell = neck_core_cell;
    ts.bone = bone_block(nt, 0.6 * 88, 0.6 * 42, 0.6 * 62, 0.6 * 62, kNeckBoneRx, 14.0);
    std::vector<std::vector<double>> outer(K + 1, std::vector<double>(nt)), floor = outer;
    // The core rectangle's extents may change by at most kCoreSlope per unit length between
    // levels: under the occiput the outline (and with it the fitted core) narrows by 15 mm
    // within one level, and the two thin flesh rings over that sloping core side were sheared
    // into 1 mm thin cells, the neck's (and the model's) incompressible time step. Capping
    // the core from the narrow level outwards moves only inner nodes: the outline stays.
    using Extents = std::array<double, 4>;  // front, back, left, right
    auto fit_pass = [&](const std::vector<Extents>* caps) {
      ts.levels.clear();
      for (int k = 0; k <= K; ++k) {
        const double v = double(k) / K;
        TubeLevel level;
        const Vec3 nrm = blend_directions(n_bottom, Vec3::UnitZ(), v);
        level.frame = make_frame(at(v), nrm, Vec3::UnitX());
        const Frame f = level.frame;
        const Egg egg = v < 0.5 ? lerp(base, mid, v / 0.5) : mid;
        auto own = [&](const Vec3& p) {
          const Vec3 q = p - f.origin;
          const double x = q.dot(f.e1), y = q.dot(f.e2);
          return std::hypot(x, y) <= egg.radius(std::atan2(y, x));
        };
        // Clearance: 0.5 mm plus the sag of an h-long chord on the head's ~80 mm radius (the
        // neck's faces are chords between nodes that sit on the clearance surface).
        auto outline = [&](const Vec3& d) {
          return cast_ray(f.origin, d, 1.0, 300.0, own, &exclusion, 0.5 + h * h / (8.0 * 80.0));
        };
        fit_core(level, ts, outline, 0.6, kNeckBoneRx, 14.0, core_cell, kNeckFloor);
        if (caps) {
          const Extents& c = (*caps)[k];
          level.front = std::min(level.front, c[0]);
          level.back = std::min(level.back, c[1]);
          level.left = std::min(level.left, c[2]);
          level.right = std::min(level.right, c[3]);
          for (int j = 0; j < nt; ++j) level.outer[j] = outline(ray_direction(ts, level, j));
        }
        for (int j = 0; j < nt; ++j) {
          floor[k][j] = (rectangle_node(ts, level, j) - f.origin).norm() + kNeckFloor;
          outer[k][j] = level.outer[j];
        }
        ts.levels.push_back(level);
      }
    };
    auto fit_levels = [&]() {
      fit_pass(nullptr);
      std::vector<Extents> caps(K + 1);
      for (int k = 0; k <= K; ++k) {
        caps[k].fill(1e30);
        for (int q = 0; q <= K; ++q) {
          const TubeLevel& l = ts.levels[q];
          const double slack = kCoreSlope * std::abs(k - q) * level_ds;
          const Extents e{l.front, l.back, l.left, l.right};
          for (int i = 0; i < 4; ++i) caps[k][i] = std::min(caps[k][i], e[i] + slack);
        }
      }
      fit_pass(&caps);
    };
    fit_levels();
    // The bone block's place along e1 for the whole column: the split of the free core cells
    // behind and in front of the bone that keeps the thinnest of them thickest over all
    // levels. (The base's proportions put most cells in front, but under the jaw the front
    // shrinks to a bone radius plus one core cell, and seven cells there were 0.7 mm thin:
    // the neck's time step.) The levels are then fitted again around the moved block.
    {
      BoneBlock& b = ts.bone;
      const int cells = b.a1 - b.a0, free = ts.n_core() - cells;
      int best_back = b.a0;
      double best = -1.0;
      for (int nb = 1; nb < free; ++nb) {
        double thinnest = 1e30;
        for (const TubeLevel& level : ts.levels)
          thinnest = std::min({thinnest, (level.back - kNeckBoneRx) / nb, (level.front - kNeckBoneRx) / (free - nb)});
        if (thinnest > best + 1e-9) {
          best = thinnest;
          best_back = nb;
        }
      }
      b.a0 = best_back;
      b.a1 = best_back + cells;
      fit_levels();
    }
    std::vector<double> ds(K, arc.back() / K);
    lipschitz_lower(outer, 0.7, ds, 0.7);
    double mean_ring = 0.0;
    for (int k = 0; k <= K; ++k)
      for (int j = 0; j < nt; ++j) {
        outer[k][j] = std::max(outer[k][j], floor[k][j]);
        ts.levels[k].outer[j] = outer[k][j];
        mean_ring += outer[k][j] - floor[k][j] + 4.0;
      }
    // The base edge off the thoracic inlet's rim (neck_base.hpp).
    clear_inlet_rim(ts, ts.levels[0], trunk, kInletRimMargin);
    mean_ring /= double(K + 1) * nt;
    ts.radial = graded_radial(std::max(2, static_cast<int>(std::lround(mean_ring / (1.05 * h)))), 1.1);
    // Cervical bodies C7..C1 by height along the column (their endplates), then the core.
    std::vector<int> span(K, -1);
    for (int k = 0; k < K; ++k) {
      const double z = 0.5 * (ts.levels[k].frame.origin.z() + ts.levels[k + 1].frame.origin.z());
      for (int c = 0; c < 7; ++c) {
        const SpinePoint& v = s.cervical[c];
        if (z >= v.bottom.z() && z < v.top.z()) span[k] = c;
      }
    }
    for (int k = 0; k < K; ++k) ts.layer_bone.push_back(span[k] >= 0);
    out.neck = build_tube(mesh, ts);
    const int neck_flesh = model.part("neck_flesh", "neck flesh", "neck", "", "flesh_neck", "solid_hex", Family::Solid);
    for (const TubeCell& cell : out.neck.cells) mesh.add_hex(neck_flesh, cell.hex);
    std::vector<int> parts(7, -1);
    for (int c = 0; c < 7; ++c) {
      const std::string name = fmt::format("C{}", c + 1);
      model.body(name, "neck", fmt::format("{} vertebra (rigid)", name));
      parts[c] = model.part(name, fmt::format("{} vertebra (rigid shell)", name), "neck", "", "vertebra_rigid",
                            "shell_rigid", Family::Shell, name);
    }
    // Shells on every layer of a body's run but its first when it follows another body: that
    // layer is the open gap of the intervertebral joint, so that no node is shared by two
    // bodies. A body left without a layer (coarse meshes) gets a small octahedron of its own.
    auto cut = [&](int k) { return span[k] >= 0 && k > 0 && span[k - 1] >= 0 && span[k - 1] != span[k]; };
    auto present = [&](int k) { return k >= 0 && k < K && span[k] >= 0 && !cut(k); };
    std::vector<char> has_shell(7, 0);
    for (int k = 0; k < K; ++k) {
      if (!present(k)) continue;
      const int part = parts[span[k]];
      has_shell[span[k]] = 1;
      for (const auto& q : out.neck.bone_wall(k)) mesh.add_quad(part, q);
      if (!present(k - 1) || span[k - 1] != span[k])
        for (const auto& q : out.neck.bone_face(k, false)) mesh.add_quad(part, q);
      if (!present(k + 1) || span[k + 1] != span[k])
        for (const auto& q : out.neck.bone_face(k + 1, true)) mesh.add_quad(part, q);
    }
    for (int c = 0; c < 7; ++c) {
      if (has_shell[c]) continue;
      const Vec3 o = s.cervical[c].centre;
      int v[6];
      const Vec3 axes[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
      for (int i = 0; i < 6; ++i) v[i] = mesh.add_node(o + 5.0 * axes[i]);
      const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
      for (const auto& f : faces) mesh.add_triangle(parts[c], v[f[0]], v[f[1]], v[f[2]]);
    }
  }
  return out;
}

}  // namespace hbm::body
