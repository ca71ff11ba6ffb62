// The generator's joint seams (src/hbm/body/segment.hpp CapLayer, neck_base.hpp):
//  - a cap with a whole layer owns every cell of that end layer of its tube (six
//    tetrahedra each) besides the cells within its radius, and no other cell;
//  - the thoracic inlet's rim distance along a ray of the torso's top plane from its ray
//    centre is the cavity radius C(1, theta) itself (C is star-shaped about that centre),
//    and clear_inlet_rim moves exactly the rays over the rim by less than the margin.
#include <gtest/gtest.h>

#include <cmath>

#include "hbm/body/neck_base.hpp"
#include "hbm/body/segment.hpp"
#include "hbm/body/skeleton.hpp"

namespace hbm::body {
namespace {

TubeMesh straight_tube(Mesh& mesh, int layers) {
  TubeSpec spec;
  spec.n_theta = 16;
  spec.radial = {0.0, 0.5, 1.0};
  for (int k = 0; k <= layers; ++k) {
    TubeLevel level;
    level.frame = make_frame(Vec3(0.0, 0.0, 8.0 * k), Vec3::UnitZ(), Vec3::UnitX());
    level.front = level.back = level.left = level.right = 8.0;
    level.outer.assign(spec.n_theta, 20.0);
    spec.levels.push_back(level);
  }
  spec.layer_bone.assign(layers, 0);
  return build_tube(mesh, spec);
}

TEST(JointSeams, WholeLayerCapsOwnTheirEndLayerAndTheirBall) {
  Mesh mesh;
  const int flesh = 0, first = 1, last = 2;
  const int layers = 6;
  const TubeMesh tube = straight_tube(mesh, layers);
  // The bottom cap's 1 mm ball holds no centroid (4 mm above it): it is its layer alone.
  const Vec3 bottom(0.0, 0.0, 0.0), top(0.0, 0.0, 8.0 * layers);
  const std::vector<CapSpec> caps = {{bottom, 1.0, first, CapLayer::First}, {top, 13.0, last, CapLayer::Last}};
  int n_hex = 0, n_tet = 0;
  emit_cells(mesh, tube, flesh, caps, n_hex, n_tet);
  const int per_layer = static_cast<int>(tube.cells.size()) / layers;
  // The top cap's ball: cells of the last-but-one layer (centroids 12 mm below the centre)
  // within 5 mm of the axis, some of the core but not the whole section; none lower.
  int ball = 0;
  for (const TubeCell& c : tube.cells) {
    if (c.layer != layers - 2) continue;
    Vec3 centroid = Vec3::Zero();
    for (int n : c.hex) centroid += mesh.nodes[n];
    if ((centroid / 8.0 - top).norm() < 13.0) ++ball;
  }
  EXPECT_GT(ball, 0);
  EXPECT_LT(ball, per_layer);
  EXPECT_EQ(n_tet, 6 * (2 * per_layer + ball));
  EXPECT_EQ(n_hex, static_cast<int>(tube.cells.size()) - 2 * per_layer - ball);
  int tets_first = 0, tets_last = 0;
  for (const Solid& e : mesh.solids) {
    if (e.part == first) ++tets_first;
    if (e.part == last) ++tets_last;
    if (e.part != flesh) {
      EXPECT_TRUE(e.tet());
    }
  }
  EXPECT_EQ(tets_first, 6 * per_layer);
  EXPECT_EQ(tets_last, 6 * (per_layer + ball));
}

TEST(JointSeams, InletRimIsTheCavityWallOfTheTopLevel) {
  const TrunkGeometry trunk(skeleton());
  const Frame top = trunk.frame(1.0);
  for (double deg : {-60.0, -20.0, 0.0, 15.0, 45.0, 90.0, 180.0}) {
    const double th = deg * kPi / 180.0;
    EXPECT_NEAR(inlet_rim_distance(trunk, top.origin, top.direction(th)), trunk.cavity_radius(1.0, th), 1e-3) << deg;
  }
  // A ray that starts outside C and points away from it never meets it.
  const Vec3 behind = top.origin - (trunk.cavity_radius(1.0, kPi) + 30.0) * top.e1;
  EXPECT_LT(inlet_rim_distance(trunk, behind, -top.e1), 0.0);
}

TEST(JointSeams, ClearInletRimMovesOnlyTheEdgesJustOverTheRim) {
  const TrunkGeometry trunk(skeleton());
  TubeSpec spec;
  spec.n_theta = 16;
  TubeLevel level;
  level.frame = trunk.frame(1.0);
  level.front = level.back = level.left = level.right = 5.0;
  std::vector<double> rim(spec.n_theta);
  for (int j = 0; j < spec.n_theta; ++j)
    rim[j] = inlet_rim_distance(trunk, level.frame.origin, ray_direction(spec, level, j));
  // Rays in turn: 1 mm inside the rim, 2 mm over it, 7 mm over it (beyond a 5 mm margin).
  const double offset[3] = {-1.0, 2.0, 7.0};
  level.outer.resize(spec.n_theta);
  for (int j = 0; j < spec.n_theta; ++j) level.outer[j] = rim[j] + offset[j % 3];
  const double moved = clear_inlet_rim(spec, level, trunk, 5.0);
  EXPECT_NEAR(moved, 3.0, 1e-9);
  for (int j = 0; j < spec.n_theta; ++j) {
    ASSERT_GT(rim[j], 0.0) << j;  // every ray from the ray centre crosses C
    EXPECT_NEAR(level.outer[j], rim[j] + (j % 3 == 1 ? 5.0 : offset[j % 3]), 1e-9) << j;
  }
}

}  // namespace
}  // namespace hbm::body
