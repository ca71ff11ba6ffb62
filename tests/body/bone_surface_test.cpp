// Rigid bone surface refinement (src/hbm/body/bone_surface.*): the n x n subdivision on
// hand-made meshes (conformity, exact area and enclosed volume of flat faces, new nodes on
// the old faces, groups never share nodes) and on the generated model (every rigid bone
// part's median edge at most 5.5 mm and no edge above 1.4 x 5 mm at the default 9 mm mesh;
// masses, inertia, old nodes and deformable elements unchanged by the pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hbm/body/bone_surface.hpp"
#include "hbm/body/generate.hpp"
#include "hbm/inspect/rigid_edges.hpp"

namespace hbm::body {
namespace {

double shell_area(const Mesh& m, const Shell& s) {
  const Vec3 &a = m.nodes[s.n[0]], &b = m.nodes[s.n[1]], &c = m.nodes[s.n[2]], &d = m.nodes[s.n[3]];
  return s.n[3] == s.n[2] ? 0.5 * (b - a).cross(c - a).norm() : 0.5 * (c - a).cross(d - b).norm();
}

// Signed enclosed volume by the divergence theorem (quads as two triangles).
double enclosed_volume(const Mesh& m) {
  double v = 0.0;
  for (const Shell& s : m.shells) {
    const Vec3 &a = m.nodes[s.n[0]], &b = m.nodes[s.n[1]], &c = m.nodes[s.n[2]], &d = m.nodes[s.n[3]];
    v += a.dot(b.cross(c)) / 6.0;
    if (s.n[3] != s.n[2]) v += a.dot(c.cross(d)) / 6.0;
  }
  return v;
}

// Undirected edge -> number of shells using it.
std::map<std::pair<int, int>, int> edge_use(const Mesh& m) {
  std::map<std::pair<int, int>, int> use;
  for (const Shell& s : m.shells) {
    const int k = s.n[3] == s.n[2] ? 3 : 4;
    for (int i = 0; i < k; ++i) {
      const int a = s.n[i], b = s.n[(i + 1) % k];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  }
  return use;
}

// Directed edges: in a consistently oriented closed surface each appears once.
std::set<std::pair<int, int>> directed(const Mesh& m) {
  std::set<std::pair<int, int>> d;
  for (const Shell& s : m.shells) {
    const int k = s.n[3] == s.n[2] ? 3 : 4;
    for (int i = 0; i < k; ++i) EXPECT_TRUE(d.insert({s.n[i], s.n[(i + 1) % k]}).second);
  }
  return d;
}

// A 20 x 10 x 6 mm box: four quad faces, the two end faces as 2 triangles each, outward.
Mesh box() {
  Mesh m;
  m.parts.resize(1);
  const double X = 20, Y = 10, Z = 6;
  for (int i = 0; i < 8; ++i) m.add_node(Vec3(i & 1 ? X : 0, i & 2 ? Y : 0, i & 4 ? Z : 0));
  m.add_quad(0, {0, 2, 3, 1});  // z = 0
  m.add_quad(0, {4, 5, 7, 6});  // z = Z
  m.add_quad(0, {0, 1, 5, 4});  // y = 0
  m.add_quad(0, {2, 6, 7, 3});  // y = Y
  m.add_triangle(0, 0, 4, 6);   // x = 0
  m.add_triangle(0, 0, 6, 2);
  m.add_triangle(0, 1, 3, 7);   // x = X
  m.add_triangle(0, 1, 7, 5);
  return m;
}

TEST(BoneSurface, ClosedBoxStaysClosedWithItsAreaAndVolume) {
  for (int n : {2, 3}) {
    Mesh m = box();
    const double area = 2 * (20 * 10 + 20 * 6 + 10 * 6), volume = 20 * 10 * 6;
    const int added = subdivide_shells(m, {n}, {0});
    // Nodes: edges (12 box edges + 2 end diagonals = 14) gain n - 1 each; quad faces
    // (n - 1)^2 inside each, triangles (n - 1)(n - 2) / 2 each.
    EXPECT_EQ(added, 14 * (n - 1) + 4 * (n - 1) * (n - 1) + 4 * (n - 1) * (n - 2) / 2) << n;
    EXPECT_EQ(m.shells.size(), 8u * n * n);
    // Conforming and closed: every edge in exactly two shells, each direction once.
    for (const auto& [e, count] : edge_use(m)) EXPECT_EQ(count, 2) << n << ": edge " << e.first << "-" << e.second;
    directed(m);
    // Euler characteristic of a sphere.
    const long V = static_cast<long>(m.nodes.size()), E = static_cast<long>(edge_use(m).size()),
               F = static_cast<long>(m.shells.size());
    EXPECT_EQ(V - E + F, 2);
    double a = 0.0;
    for (const Shell& s : m.shells) a += shell_area(m, s);
    EXPECT_NEAR(a, area, 1e-9 * area);
    EXPECT_NEAR(enclosed_volume(m), volume, 1e-9 * volume);
    // New nodes lie on the box's faces.
    for (std::size_t i = 8; i < m.nodes.size(); ++i) {
      const Vec3& p = m.nodes[i];
      const double d = std::min({std::abs(p.x()), std::abs(p.x() - 20), std::abs(p.y()), std::abs(p.y() - 10),
                                 std::abs(p.z()), std::abs(p.z() - 6)});
      EXPECT_LT(d, 1e-12) << i;
      EXPECT_TRUE(p.x() > -1e-12 && p.x() < 20 + 1e-12 && p.y() > -1e-12 && p.y() < 10 + 1e-12 && p.z() > -1e-12 &&
                  p.z() < 6 + 1e-12);
    }
    // Sub-edges are the parent's edges / n: the box's longest (20 mm) becomes 20 / n.
    double longest = 0.0;
    for (const auto& [e, count] : edge_use(m))
      longest = std::max(longest, (m.nodes[e.first] - m.nodes[e.second]).norm());
    EXPECT_NEAR(longest, 20.0 / n, 1e-12);
  }
}

// A warped quad (saddle): the refined shells are the same bilinear surface, so the parent's
// bilinear map at each sub-quad's parameter centre equals the sub-quad's own bilinear centre.
TEST(BoneSurface, WarpedQuadKeepsItsBilinearSurface) {
  Mesh m;
  m.parts.resize(1);
  const Vec3 x[4] = {{0, 0, 0}, {10, 0, 2}, {12, 9, -1}, {-1, 8, 3}};
  for (const Vec3& p : x) m.add_node(p);
  m.add_quad(0, {0, 1, 2, 3});
  auto bilinear = [&](double u, double v) {
    return Vec3((1 - u) * (1 - v) * x[0] + u * (1 - v) * x[1] + u * v * x[2] + (1 - u) * v * x[3]);
  };
  const int n = 3;
  subdivide_shells(m, {n}, {0});
  ASSERT_EQ(m.shells.size(), 9u);
  // Each sub-quad's corners are bilinear points; find its (u, v) from its first corner.
  for (const Shell& s : m.shells) {
    const Vec3 c = 0.25 * (m.nodes[s.n[0]] + m.nodes[s.n[1]] + m.nodes[s.n[2]] + m.nodes[s.n[3]]);
    bool found = false;
    for (int i = 0; i < n && !found; ++i)
      for (int j = 0; j < n && !found; ++j)
        if ((m.nodes[s.n[0]] - bilinear(double(i) / n, double(j) / n)).norm() < 1e-12) {
          found = true;
          EXPECT_LT((c - bilinear((i + 0.5) / n, (j + 0.5) / n)).norm(), 1e-12);
          EXPECT_LT((m.nodes[s.n[2]] - bilinear((i + 1.0) / n, (j + 1.0) / n)).norm(), 1e-12);
        }
    EXPECT_TRUE(found);
  }
  // The open patch: boundary edges once (4 n of them), inner edges twice.
  int boundary = 0;
  for (const auto& [e, count] : edge_use(m)) {
    EXPECT_TRUE(count == 1 || count == 2);
    boundary += count == 1;
  }
  EXPECT_EQ(boundary, 4 * n);
}

// Two groups (two rigid bodies) side by side on a common edge: each gets its own edge
// nodes, so no new node is in the shells of both; one part left at 1 is untouched.
TEST(BoneSurface, GroupsNeverShareNewNodes) {
  Mesh m;
  m.parts.resize(3);
  for (int i = 0; i < 6; ++i) m.add_node(Vec3(10.0 * (i % 3), 10.0 * (i / 3), 0));
  m.add_quad(0, {0, 1, 4, 3});
  m.add_quad(1, {1, 2, 5, 4});
  m.add_triangle(2, 0, 1, 3);
  const Shell untouched = m.shells[2];
  subdivide_shells(m, {2, 2, 1}, {0, 1, 2});
  EXPECT_EQ(m.shells[2].n, untouched.n);
  std::map<int, std::set<int>> parts_of;
  for (const Shell& s : m.shells)
    for (int k : s.n) parts_of[k].insert(s.part);
  for (const auto& [node, parts] : parts_of)
    if (node >= 6) {
      EXPECT_EQ(parts.size(), 1u) << node;
    }
  // Edge 1-4 got two midpoints at the same place, one per group.
  int at_mid = 0;
  for (std::size_t i = 6; i < m.nodes.size(); ++i) at_mid += (m.nodes[i] - Vec3(10, 5, 0)).norm() < 1e-12;
  EXPECT_EQ(at_mid, 2);
}

// `hbm inspect`'s per-part edges: two 10 x 20 mm quads of a rigid part sharing a 20 mm edge
// have 7 distinct edges (four of 10, three of 20): median 10, longest 20 (counting the
// shared edge twice would give a median of 20); a deformable part is not listed.
TEST(BoneSurface, InspectListsRigidPartEdges) {
  inspect::MeshView v;
  for (double x : {0.0, 10.0, 20.0})
    for (double y : {0.0, 20.0}) v.x.push_back(Vec3(x, y, 0));
  // Node k = 2 i + j at (10 i, 20 j).
  v.materials.resize(2);
  v.materials[0].rigid = true;
  v.parts.resize(2);
  v.parts[0].id = 7;
  v.parts[0].heading = "bone";
  v.parts[0].material = 0;
  v.parts[1].material = 1;
  auto quad = [](int part, int a, int b, int c, int d) {
    return inspect::MeshView::Element{0, part, {a, b, c, d, -1, -1, -1, -1}, 4};
  };
  v.shells = {quad(0, 0, 2, 3, 1), quad(0, 2, 4, 5, 3), quad(1, 0, 4, 5, 1)};
  const std::vector<inspect::RigidEdgeEntry> r = inspect::rigid_shell_edges(v);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].part, 7);
  EXPECT_EQ(r[0].heading, "bone");
  EXPECT_EQ(r[0].shells, 2);
  EXPECT_DOUBLE_EQ(r[0].median, 10.0);
  EXPECT_DOUBLE_EQ(r[0].max, 20.0);
}

// The generated model at the default 9 mm mesh.
TEST(BoneSurface, EveryRigidBoneIsAboutFiveMillimetresAtTheDefaultMesh) {
  GenerateOptions options;  // 9 mm
  const BodyModel model = generate_m50(options);
  const std::vector<EdgeStats> stats = shell_edge_stats(model.mesh);
  int checked = 0;
  for (std::size_t p = 0; p < model.mesh.parts.size(); ++p) {
    const BodyPart& part = model.mesh.parts[p];
    if (!part.rigid || stats[p].shells == 0) continue;
    ++checked;
    EXPECT_LE(stats[p].median, 5.5) << part.name;   // issue 7: about 5 mm
    EXPECT_LE(stats[p].max, 1.4 * 5.0) << part.name;  // no edge much above 7 mm
  }
  // Skull, pelvis, sacrum, 16 limb bones, 2 clavicles, 2 scapulae, C1-L5, 24 rib heads.
  EXPECT_EQ(checked, 71);
  // No node is in the shells of two rigid bodies.
  std::vector<int> body_of_part(model.mesh.parts.size(), -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    for (int p : model.bodies[b].parts) body_of_part[p] = static_cast<int>(b);
  std::vector<int> body_of_node(model.mesh.nodes.size(), -1);
  int shared = 0;
  for (const Shell& s : model.mesh.shells) {
    const int b = body_of_part[s.part];
    if (b < 0 || !model.mesh.parts[s.part].rigid) continue;
    for (int k : s.n) {
      if (body_of_node[k] >= 0 && body_of_node[k] != b) ++shared;
      body_of_node[k] = b;
    }
  }
  EXPECT_EQ(shared, 0);
}

// The pass changes nothing but the rigid shells: same masses and inertia, same old nodes
// (and ids), same solids and deformable shells, landmarks; a coarse build for speed, whose
// bone target is 0.55 h.
TEST(BoneSurface, PassKeepsMassesNodesAndDeformableElements) {
  GenerateOptions options;
  options.mesh_size = 25.0;
  const BodyModel refined = generate_m50(options);
  options.refine_bones = false;
  const BodyModel plain = generate_m50(options);
  ASSERT_EQ(refined.bodies.size(), plain.bodies.size());
  for (std::size_t b = 0; b < plain.bodies.size(); ++b) {
    EXPECT_EQ(refined.bodies[b].mass, plain.bodies[b].mass) << plain.bodies[b].name;
    EXPECT_EQ(refined.bodies[b].com, plain.bodies[b].com) << plain.bodies[b].name;
    EXPECT_EQ(refined.bodies[b].inertia, plain.bodies[b].inertia) << plain.bodies[b].name;
  }
  ASSERT_GT(refined.mesh.nodes.size(), plain.mesh.nodes.size());
  for (std::size_t i = 0; i < plain.mesh.nodes.size(); ++i) ASSERT_EQ(refined.mesh.nodes[i], plain.mesh.nodes[i]);
  EXPECT_EQ(refined.landmarks, plain.landmarks);
  ASSERT_EQ(refined.mesh.solids.size(), plain.mesh.solids.size());
  for (std::size_t i = 0; i < plain.mesh.solids.size(); ++i) ASSERT_EQ(refined.mesh.solids[i].n, plain.mesh.solids[i].n);
  ASSERT_GT(refined.mesh.shells.size(), plain.mesh.shells.size());
  double rigid_area_plain = 0.0, rigid_area_refined = 0.0;
  for (std::size_t i = 0; i < plain.mesh.shells.size(); ++i) {
    const Shell& s = plain.mesh.shells[i];
    if (!plain.mesh.parts[s.part].rigid) {
      EXPECT_EQ(refined.mesh.shells[i].n, s.n) << i;
    } else {
      rigid_area_plain += shell_area(plain.mesh, s);
    }
    EXPECT_EQ(refined.mesh.shells[i].part, s.part) << i;
  }
  for (std::size_t i = plain.mesh.shells.size(); i < refined.mesh.shells.size(); ++i)
    EXPECT_TRUE(refined.mesh.parts[refined.mesh.shells[i].part].rigid) << i;
  for (const Shell& s : refined.mesh.shells)
    if (refined.mesh.parts[s.part].rigid) rigid_area_refined += shell_area(refined.mesh, s);
  // The same surface: the parent quad's area formula is that of its projection, the
  // sub-quads follow the warp, so the refined area can only be a little larger (second
  // order in the warp of the flesh faces: 0.023 % at 25 mm, bounded at 0.1 %).
  EXPECT_GE(rigid_area_refined, rigid_area_plain * (1 - 1e-12));
  EXPECT_LE(rigid_area_refined, rigid_area_plain * 1.001);
  // The coarse bones reach the coarse target too: median at most 0.55 h (+10 %).
  const std::vector<EdgeStats> stats = shell_edge_stats(refined.mesh);
  for (std::size_t p = 0; p < refined.mesh.parts.size(); ++p)
    if (refined.mesh.parts[p].rigid && stats[p].shells > 0) {
      EXPECT_LE(stats[p].median, 1.1 * 0.55 * 25.0) << refined.mesh.parts[p].name;
      EXPECT_LE(stats[p].max, 1.4 * 0.55 * 25.0) << refined.mesh.parts[p].name;
    }
}

}  // namespace
}  // namespace hbm::body
