#include "hbm/body/rib_ties.hpp"

#include <algorithm>
#include <cmath>

#include "hbm/contact/projection.hpp"

namespace hbm::body {

FaceHit closest_face(const Mesh& mesh, const std::vector<std::array<int, 4>>& faces, const Vec3& p, double reach) {
  FaceHit best, best_outside;
  double best_gap = 1e30, best_out = 1e30;
  const double* x = mesh.nodes.front().data();  // Vec3 is three packed doubles
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::array<int, 4>& q = faces[f];
    // Cheap rejection: a face whose corners are all farther than reach + its size.
    double size = 0.0, near = 1e30;
    for (int c = 0; c < 4; ++c) {
      size = std::max(size, (mesh.nodes[q[c]] - mesh.nodes[q[(c + 1) % 4]]).norm());
      near = std::min(near, (mesh.nodes[q[c]] - p).norm());
    }
    if (near > reach + size) continue;
    contact::Projection pr;
    if (!contact::project_segment(p.data(), x, q[0], q[1], q[2], q[3], pr)) continue;
    const Vec3 point(pr.point[0], pr.point[1], pr.point[2]);
    const double d = (point - p).norm();
    if (d > reach) continue;
    if (pr.inside && std::fabs(pr.gap) < best_gap) {
      best_gap = std::fabs(pr.gap);
      best = {static_cast<int>(f), point, Vec3(pr.normal[0], pr.normal[1], pr.normal[2]), d};
    } else if (!pr.inside && d < best_out) {
      best_out = d;
      best_outside = {static_cast<int>(f), point, Vec3(pr.normal[0], pr.normal[1], pr.normal[2]), d};
    }
  }
  return best.face >= 0 ? best : best_outside;
}

double seat_nodes(Mesh& mesh, const std::vector<int>& nodes, const std::vector<std::array<int, 4>>& faces,
                  double reach, std::vector<int>* hit_faces) {
  double largest = 0.0;
  for (int n : nodes) {
    const FaceHit hit = closest_face(mesh, faces, mesh.nodes[n], reach);
    if (hit.face < 0) continue;
    largest = std::max(largest, hit.distance);
    mesh.nodes[n] = hit.point;
    if (hit_faces) hit_faces->push_back(hit.face);
  }
  return largest;
}

double seat_cage(Mesh& mesh, const RibCage& cage, const std::vector<std::array<int, 4>>& wall) {
  std::vector<int> ends = cage.cartilage_end_nodes;
  std::sort(ends.begin(), ends.end());
  // Each tied node with its section (rib, cartilage) or its sternum column, so that the
  // section keeps its shape.
  double moved = 0.0;
  for (std::size_t t = 0; t < cage.tie_nodes.size(); ++t) {
    const int n = cage.tie_nodes[t];
    if (std::binary_search(ends.begin(), ends.end(), n)) continue;
    const FaceHit hit = closest_face(mesh, wall, mesh.nodes[n], 3.0);
    if (hit.face < 0) continue;
    // Within half the tie distance the node stays; beyond, its section moves to that distance.
    const std::array<int, 4>& q = wall[static_cast<std::size_t>(hit.face)];
    const double area =
        0.5 * (mesh.nodes[q[2]] - mesh.nodes[q[0]]).cross(mesh.nodes[q[3]] - mesh.nodes[q[1]]).norm();
    const double keep = 0.5 * kTieFraction * std::sqrt(area);
    if (hit.distance <= keep) continue;
    const Vec3 shift = (hit.point - mesh.nodes[n]) * (1.0 - keep / hit.distance);
    moved = std::max(moved, shift.norm());
    for (int g : cage.tie_groups[t]) mesh.nodes[g] += shift;
  }
  // The sternum's edge moved with it by a fraction of a millimetre: the ends follow.
  return std::max(moved, seat_nodes(mesh, cage.cartilage_end_nodes, cage.joint_master, 1.0));
}

}  // namespace hbm::body
