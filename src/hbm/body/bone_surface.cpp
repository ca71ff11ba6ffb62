#include "hbm/body/bone_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace hbm::body {

namespace {

// Nodes on the edges: for (group, a < b) the n - 1 inner nodes from a to b.
using EdgeMap = std::map<std::tuple<int, int, int, int>, int>;  // (group, n, lo, hi) -> first node

class EdgeNodes {
 public:
  EdgeNodes(Mesh& mesh, EdgeMap& edges, int n, int group) : mesh_(mesh), edges_(edges), n_(n), group_(group) {}
  // Node k (0..n) along the edge from a to b.
  int at(int a, int b, int k) {
    if (k == 0) return a;
    if (k == n_) return b;
    const bool flip = a > b;
    const int lo = flip ? b : a, hi = flip ? a : b;
    auto [it, fresh] = edges_.try_emplace({group_, n_, lo, hi}, 0);
    if (fresh) {
      it->second = static_cast<int>(mesh_.nodes.size());
      const Vec3 p = mesh_.nodes[lo], q = mesh_.nodes[hi];
      for (int i = 1; i < n_; ++i) mesh_.add_node(p + (q - p) * (static_cast<double>(i) / n_));
    }
    return it->second + (flip ? n_ - k : k) - 1;
  }

 private:
  Mesh& mesh_;
  EdgeMap& edges_;
  int n_, group_;
};

}  // namespace

int subdivide_shells(Mesh& mesh, const std::vector<int>& divisions, const std::vector<int>& group) {
  const int nodes_before = static_cast<int>(mesh.nodes.size());
  EdgeMap edges;
  const std::size_t n_shells = mesh.shells.size();
  std::vector<Shell> appended;
  for (std::size_t s = 0; s < n_shells; ++s) {
    const Shell parent = mesh.shells[s];
    const int n = divisions[parent.part];
    if (n <= 1) continue;
    EdgeNodes edge(mesh, edges, n, group[parent.part]);
    std::vector<Shell> children;
    const auto& c = parent.n;
    if (c[3] == c[2]) {
      // Barycentric grid g(i, j), i + j <= n: corner 0 + i/n (1 - 0) + j/n (2 - 0).
      std::vector<int> g((n + 1) * (n + 1), -1);
      auto id = [n](int i, int j) { return i * (n + 1) + j; };
      for (int k = 0; k <= n; ++k) {
        g[id(k, 0)] = edge.at(c[0], c[1], k);
        g[id(0, k)] = edge.at(c[0], c[2], k);
        g[id(n - k, k)] = edge.at(c[1], c[2], k);
      }
      const Vec3 x0 = mesh.nodes[c[0]], x1 = mesh.nodes[c[1]], x2 = mesh.nodes[c[2]];
      for (int i = 1; i < n; ++i)
        for (int j = 1; i + j < n; ++j)
          g[id(i, j)] = mesh.add_node(x0 + (x1 - x0) * (double(i) / n) + (x2 - x0) * (double(j) / n));
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
          children.push_back({parent.part, {g[id(i, j)], g[id(i + 1, j)], g[id(i, j + 1)], g[id(i, j + 1)]}});
          if (i + j + 2 <= n)
            children.push_back(
                {parent.part, {g[id(i + 1, j)], g[id(i + 1, j + 1)], g[id(i, j + 1)], g[id(i, j + 1)]}});
        }
    } else {
      // Bilinear grid g(i, j): corners 0 (0,0), 1 (n,0), 2 (n,n), 3 (0,n).
      std::vector<int> g((n + 1) * (n + 1), -1);
      auto id = [n](int i, int j) { return i * (n + 1) + j; };
      for (int k = 0; k <= n; ++k) {
        g[id(k, 0)] = edge.at(c[0], c[1], k);
        g[id(n, k)] = edge.at(c[1], c[2], k);
        g[id(k, n)] = edge.at(c[3], c[2], k);
        g[id(0, k)] = edge.at(c[0], c[3], k);
      }
      const Vec3 x0 = mesh.nodes[c[0]], x1 = mesh.nodes[c[1]], x2 = mesh.nodes[c[2]], x3 = mesh.nodes[c[3]];
      for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j) {
          const double u = double(i) / n, v = double(j) / n;
          g[id(i, j)] = mesh.add_node((1 - u) * (1 - v) * x0 + u * (1 - v) * x1 + u * v * x2 + (1 - u) * v * x3);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          children.push_back({parent.part, {g[id(i, j)], g[id(i + 1, j)], g[id(i + 1, j + 1)], g[id(i, j + 1)]}});
    }
    mesh.shells[s] = children.front();
    appended.insert(appended.end(), children.begin() + 1, children.end());
  }
  mesh.shells.insert(mesh.shells.end(), appended.begin(), appended.end());
  return static_cast<int>(mesh.nodes.size()) - nodes_before;
}

std::vector<EdgeStats> shell_edge_stats(const Mesh& mesh) {
  std::vector<std::vector<std::pair<int, int>>> edges(mesh.parts.size());
  std::vector<EdgeStats> out(mesh.parts.size());
  for (const Shell& s : mesh.shells) {
    ++out[s.part].shells;
    const int k = s.n[3] == s.n[2] ? 3 : 4;
    for (int i = 0; i < k; ++i) {
      const int a = s.n[i], b = s.n[(i + 1) % k];
      edges[s.part].emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
    auto& list = edges[p];
    if (list.empty()) continue;
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    std::vector<double> length;
    for (const auto& [a, b] : list) length.push_back((mesh.nodes[a] - mesh.nodes[b]).norm());
    out[p].max = *std::max_element(length.begin(), length.end());
    const auto mid = length.begin() + static_cast<std::ptrdiff_t>(length.size() / 2);
    std::nth_element(length.begin(), mid, length.end());
    out[p].median = *mid;
  }
  return out;
}

std::vector<int> bone_divisions(const BodyModel& model, double target) {
  const std::vector<EdgeStats> stats = shell_edge_stats(model.mesh);
  std::vector<int> n(model.bodies.size(), 1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    for (int p : model.bodies[b].parts) {
      if (model.mesh.parts[p].family != Family::Shell || stats[p].shells == 0) continue;
      // 1e-9: an edge exactly at the bound needs no split.
      const int by_median = static_cast<int>(std::ceil(stats[p].median / target - 1e-9));
      const int by_max = static_cast<int>(std::ceil(stats[p].max / (1.4 * target) - 1e-9));
      n[b] = std::max({n[b], by_median, by_max});
    }
  return n;
}

BoneSurfaceStats refine_bone_surfaces(BodyModel& model) {
  Mesh& mesh = model.mesh;
  BoneSurfaceStats st;
  // The target of the embedded ellipsoid bones (bones.cpp): 5 mm, coarser on coarse meshes.
  st.target = std::max(5.0, 0.55 * model.h);
  st.body_divisions = bone_divisions(model, st.target);
  std::vector<int> divisions(mesh.parts.size(), 1), group(mesh.parts.size(), -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    for (int p : model.bodies[b].parts)
      if (mesh.parts[p].rigid && mesh.parts[p].family == Family::Shell) {
        divisions[p] = st.body_divisions[b];
        group[p] = static_cast<int>(b);
      }
  auto rigid_shells = [&] {
    int n = 0;
    for (const Shell& s : mesh.shells) n += mesh.parts[s.part].rigid;
    return n;
  };
  st.rigid_shells_before = rigid_shells();
  st.nodes_added = subdivide_shells(mesh, divisions, group);
  st.rigid_shells_after = rigid_shells();
  return st;
}

}  // namespace hbm::body
