#include "hbm/inspect/rigid_edges.hpp"

#include <algorithm>
#include <utility>

namespace hbm::inspect {

std::vector<RigidEdgeEntry> rigid_shell_edges(const MeshView& v) {
  // Distinct edges per part (a shared edge counts once), as sorted node pairs.
  std::vector<std::vector<std::pair<int, int>>> edges(v.parts.size());
  std::vector<long> shells(v.parts.size(), 0);
  for (const auto& e : v.shells) {
    const int mi = v.parts[e.part].material;
    if (mi < 0 || !v.materials[mi].rigid) continue;
    ++shells[e.part];
    const int k = e.n[3] == e.n[2] ? 3 : 4;
    for (int i = 0; i < k; ++i) {
      const int a = e.n[i], b = e.n[(i + 1) % k];
      edges[e.part].emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::vector<RigidEdgeEntry> out;
  for (std::size_t p = 0; p < v.parts.size(); ++p) {
    if (shells[p] == 0) continue;
    auto& list = edges[p];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    std::vector<double> length;
    length.reserve(list.size());
    for (const auto& [a, b] : list) length.push_back((v.x[a] - v.x[b]).norm());
    RigidEdgeEntry r;
    r.part = v.parts[p].id;
    r.heading = v.parts[p].heading;
    r.shells = shells[p];
    r.max = *std::max_element(length.begin(), length.end());
    const auto mid = length.begin() + static_cast<std::ptrdiff_t>(length.size() / 2);
    std::nth_element(length.begin(), mid, length.end());
    r.median = *mid;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace hbm::inspect
