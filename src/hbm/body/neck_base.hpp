#pragma once
// The neck's base ring against the thoracic inlet.
//
// The neck tube starts on the torso's top plane, where the thoracic flesh is a ring around
// the open cavity (the viscera fill it up to the plane). The neck's skin rises from that
// plane leaning inward, so its first-layer faces overhang the plane: a node of the torso's
// top face under the neck's bottom face lies behind those skin faces, by its distance
// from the neck's edge times the cosine of the lean. On the flat top face the contact
// search dismisses that (the neck's bottom face faces the node far better), but a node on
// the cavity rim (the edge of the top face and the cavity wall) has a normal tilted into
// the cavity and counts as penetrated. So along every neck ray the base edge is kept
// either outside the rim (by `margin`, more than the contact's search depth below the
// first-layer skin faces) or inside it, never just over it.

#include "hbm/body/trunk_geometry.hpp"
#include "hbm/body/tube.hpp"

namespace hbm::body {

// How far the neck's base edge reaches past the rim where it covers it (E): at the default
// mesh a rim node 3.5 mm under the edge was 2.2 mm behind the skin faces (lean about 50
// degrees), within their search depth (half the 4.7 mm first layer); at 5 mm it is beyond.
// 4 to 6 mm all leave the 9 mm model's contacts clean.
constexpr double kInletRimMargin = 5.0;

// Distance from `origin` along unit `direction` (in the torso's top plane) to the outer
// crossing of the cavity wall C at the top level; negative when the ray misses C.
double inlet_rim_distance(const TrunkGeometry& trunk, const Vec3& origin, const Vec3& direction);

// Moves the outline of `level` (the neck's base level, on the torso's top plane) out to
// rim + margin on every ray whose outline lies over the rim by less than `margin`; rays
// inside the rim (over the viscera) keep theirs. Returns the largest move (mm).
double clear_inlet_rim(const TubeSpec& spec, TubeLevel& level, const TrunkGeometry& trunk, double margin);

}  // namespace hbm::body
