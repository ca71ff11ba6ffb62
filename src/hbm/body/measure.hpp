#pragma once
// Anthropometric measurements taken on a generated model, to compare with the targets of
// anthropometry-m50.md. The model is seated, so standing and erect-sitting measures are
// taken along the segment chain as the segments would line up (docs/body_model.md):
//   stature        = ankle height (sole to ankle centre, along the shank) + shank + thigh
//                    + |sacral plate - H-point| + |vertex - sacral plate|;
//   sitting height = H-point above the lowest buttock node + |sacral plate - H-point|
//                    + |vertex - sacral plate|;
//   eye height sitting = sitting height - the ectocanthus' depth below the vertex along the
//                        head's vertical axis (head in the Frankfort plane, see the .cpp);
//   knee height sitting = ankle height + shank + knee top above the knee centre along the shank;
//   popliteal height    = ankle height + shank - thigh underside below the knee centre,
//                         30-50 mm behind it, across the thigh axis;
//   buttock-knee length = rearmost buttock point to the front of the knee along the thigh axis;
//   hip breadth sitting = widest flesh across the hips and thighs.

#include <string>
#include <vector>

#include "hbm/body/body_model.hpp"
#include "hbm/body/skeleton.hpp"

namespace hbm::body {

struct Measure {
  std::string name;
  double value = 0.0, target = 0.0, sd = 0.0;
  std::string method;
};

std::vector<Measure> measure_body(const BodyModel& model, const Skeleton& s);

}  // namespace hbm::body
