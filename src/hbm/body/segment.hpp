#pragma once
// A body segment meshed as one tube around a straight bone (limbs, hands, feet): levels
// along the axis between two end planes, the outline cast against the segment's envelope
// and the envelopes it must not enter, the bone as a block of the core (rigid shells on
// its walls and end faces) over the bone's extent, and tetrahedral joint caps: the cells
// whose centroid is within the cap radius of a joint centre, split into tetrahedra.

#include <functional>
#include <string>
#include <vector>

#include "hbm/body/body_model.hpp"
#include "hbm/body/envelope.hpp"
#include "hbm/body/tube.hpp"

namespace hbm::body {

struct BoneSpan {
  double t0 = 0.0, t1 = 0.0;  // axial range (mm along the envelope axis)
  int part = -1;              // rigid shell part of the bone walls and end faces
};

// Which end layer of the tube a cap fills over its whole section.
enum class CapLayer { None, First, Last };

struct CapSpec {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
  int part = -1;  // tetrahedral cap part
  // Where two tubes meet at a joint plane with a cap on each side, both caps fill the whole
  // section of the layer on the plane. Otherwise the two caps' footprints on the plane
  // differ (the tubes are not conforming), and a cap node on the rim of its footprint lies
  // behind the other tube's cap/flesh interface face rising from the plane: an initial
  // penetration of about the footprint mismatch in caps_to_flesh and body_flesh. With
  // whole-section layers only caps meet on the plane (no contact between caps) and the
  // cap/flesh interfaces start one layer away from it.
  CapLayer whole_layer = CapLayer::None;
};

struct SegmentSpec {
  std::string name;
  LimbEnvelope envelope;
  Plane start, end;              // end planes, normals along +axis
  double t_start = 0.0, t_end = 0.0;
  double bone_rx = 10.0, bone_ry = 10.0;  // bone half-axes along the envelope's e1, e2
  std::vector<BoneSpan> bones;   // in increasing t; a layer between two spans carries no shells
  std::vector<CapSpec> caps;
  int flesh_part = -1;
  const Exclusion* exclusion = nullptr;
  double clearance = 0.5;
  double core_fraction = 0.6;    // core rectangle / outline
  double min_ring = 3.0;         // smallest ring thickness outside the core (mm)
  double radial_ratio = 1.1;     // ring growth outward
};

struct SegmentResult {
  TubeMesh tube;
  std::vector<double> t;         // axial position of each level
  int n_hex = 0, n_tet = 0, n_shell = 0;
  double min_ring_thickness = 1e30;  // thinnest flesh outside the core after exclusion
};

SegmentResult build_segment(BodyModel& model, const SegmentSpec& spec);

// Emits the elements of tube cells: cells inside a cap become six tetrahedra of the cap's
// part, the others hexahedra of `flesh_part`.
void emit_cells(Mesh& mesh, const TubeMesh& tube, int flesh_part, const std::vector<CapSpec>& caps, int& n_hex,
                int& n_tet);

// n_theta for an outline perimeter at mesh size h (multiple of 8, at least 16).
int circumferential_division(double perimeter, double h);

// Sizes the core rectangle of a level: `fraction` of the outline radius along each axis
// direction, at least the bone half-axes plus one cell, then shrunk side by side until every
// rectangle node is `min_ring` inside the outline along its ray. `outline(d)` is the outline
// radius along unit direction d. Fills level.outer with the outline along the final rays.
// With max_aspect > 0 the lateral extents stay within max_aspect times the mean
// antero-posterior one: the rays through a flat rectangle's long sides run almost along
// them near its corners, and the first ring cells there become thin rhombi.
void fit_core(TubeLevel& level, const TubeSpec& spec, const std::function<double(const Vec3&)>& outline,
              double fraction, double bone_rx, double bone_ry, double cell, double min_ring, double max_aspect = 0.0);

// The bone block of a tube from the nominal rectangle extents: the core indices whose share
// of the rectangle best matches the bone's share along each axis (at least two cells and
// one cell from each edge).
BoneBlock bone_block(int n_theta, double front, double back, double left, double right, double rx, double ry);

}  // namespace hbm::body
