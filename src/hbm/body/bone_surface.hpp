#pragma once
// Rigid bone surfaces fine enough for contact (issue 7: about 5 mm at the default 9 mm
// mesh). Most rigid bones (skull, pelvis, sacrum, limb bones, C1-C7, rib heads) are shells
// on faces of the flesh meshes and would keep the flesh's element size; this post-pass
// subdivides their shells n x n without touching the flesh.
//
// A quadrilateral becomes n x n quadrilaterals at the bilinear points of its parameter
// grid, a triangle n x n triangles at its barycentric grid. A bilinear patch restricted to
// a sub-rectangle is the bilinear patch of its corners, so the refined surface is the same
// surface (exactly the same plane for flat faces): no new penetration. Nodes on an edge are
// shared by the shells of the same group (the rigid body) on that edge, so each body stays
// conforming; new nodes belong to that body's shells only (rigid-body nodes), never to
// two bodies. Existing nodes, elements and their ids stay; the first sub-shell takes the
// parent's place and the others, and the new nodes, are appended (ids after the old ones).
//
// Run after the mass balance: the rigid bodies' mass and inertia (*PART_INERTIA) are those
// of the unrefined surface.

#include <vector>

#include "hbm/body/body_model.hpp"

namespace hbm::body {

// Subdivides every shell of part p into divisions[p] x divisions[p] (1: unchanged). Edge
// nodes are shared within group[p] (parts of one group on a common edge must have the same
// division, else the edge gets separate nodes per division). Returns the nodes added.
int subdivide_shells(Mesh& mesh, const std::vector<int>& divisions, const std::vector<int>& group);

struct BoneSurfaceStats {
  double target = 0.0;                  // mm, max(5, 0.55 h)
  int rigid_shells_before = 0, rigid_shells_after = 0, nodes_added = 0;
  std::vector<int> body_divisions;      // per rigid body
};

// Division of each rigid body: the smallest n with its shell parts' median edge / n at most
// the target and longest edge / n at most 1.4 x target.
std::vector<int> bone_divisions(const BodyModel& model, double target);

// The post-pass on the generated model.
BoneSurfaceStats refine_bone_surfaces(BodyModel& model);

// Median and longest distinct edge of each part's shells (zeros for a part without).
struct EdgeStats {
  double median = 0.0, max = 0.0;
  int shells = 0;
};
std::vector<EdgeStats> shell_edge_stats(const Mesh& mesh);

}  // namespace hbm::body
