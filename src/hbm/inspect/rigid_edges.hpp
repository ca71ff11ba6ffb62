#pragma once
// Edge lengths of the rigid shell parts (`hbm inspect`): how fine each rigid bone's surface
// is for contact. Per part with rigid material and shells: the number of shells and the
// median and largest length of its distinct edges.

#include <string>
#include <vector>

#include "hbm/inspect/mesh_view.hpp"

namespace hbm::inspect {

struct RigidEdgeEntry {
  std::int64_t part = 0;
  std::string heading;
  long shells = 0;
  double median = 0.0, max = 0.0;  // mm
};

// In part order.
std::vector<RigidEdgeEntry> rigid_shell_edges(const MeshView& v);

}  // namespace hbm::inspect
