#pragma once
// Seating the rib cage on what it is tied to (the tied contact ribcage_tied_to_flesh): a
// plain (non-offset) tie joins a node to a segment only when it lies within the tie distance
// of it (the solver's and LS-DYNA's: a small fraction of the segment size), which LS-DYNA
// then closes by moving the node onto the segment. The generator brings every tied node
// within half that distance of its segment, the cartilage ends onto theirs, with the
// solver's own projection (contact/projection.hpp).

#include <array>
#include <vector>

#include "hbm/body/mesh.hpp"
#include "hbm/body/ribcage.hpp"

namespace hbm::body {

// The solver's tie distance of a plain (non-offset) tie with SST = MST = 0: this fraction of
// the square root of the main segment's area (compile_contacts.cpp).
inline constexpr double kTieFraction = 0.05;

// The closest point of p on `faces` (quadrilaterals or triangles with n[3] == n[2]): the
// face whose projection is inside it with the smallest |gap|, else the nearest clamped point.
struct FaceHit {
  int face = -1;  // index into faces; -1 when none lies within `reach`
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // the face's unit normal there
  double distance = 0.0;
};
FaceHit closest_face(const Mesh& mesh, const std::vector<std::array<int, 4>>& faces, const Vec3& p, double reach);

// Moves each node onto its closest face within `reach` (mm); returns the largest move.
// Nodes with no face within `reach` are left where they are.
double seat_nodes(Mesh& mesh, const std::vector<int>& nodes, const std::vector<std::array<int, 4>>& faces,
                  double reach, std::vector<int>* hit_faces = nullptr);

// Brings the outer edge of the ribs and cartilages and the sternum's anterior nodes to the
// flesh's inner surface `wall`: they were built on the smooth cavity wall C, which the flesh
// approximates by flat faces (a chord's sagitta: 0.2 mm at 9 mm faces, 1 mm at 25 mm). A
// node farther from its face than half the tie distance moves, with its section (tie_groups),
// to half the tie distance: the tie (as LS-DYNA's, which projects the nodes it ties onto the
// surface) takes the rest; seating each section fully on the faces, which kink from face to
// face, bent the ribs and cost 1 % (9 mm) to 3 % (25 mm) of their shells' time step. Then the
// cartilage ends back on the faces they are tied to (joint_master). Returns the largest move.
double seat_cage(Mesh& mesh, const RibCage& cage, const std::vector<std::array<int, 4>>& wall);

}  // namespace hbm::body
