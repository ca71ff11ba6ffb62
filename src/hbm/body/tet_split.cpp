#include "hbm/body/tet_split.hpp"

#include <algorithm>

namespace hbm::body {

double kuhn_min_altitude(const Mesh& mesh, const std::array<int, 8>& kuhn) {
  double l = 1e30;
  for (const auto& t : kuhn_tets(kuhn)) {
    const Vec3 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]], &d = mesh.nodes[t[3]];
    const double v6 = std::abs((b - a).dot((c - a).cross(d - a)));
    const double area2 = std::max({(b - a).cross(c - a).norm(), (b - a).cross(d - a).norm(),
                                   (c - a).cross(d - a).norm(), (c - b).cross(d - b).norm()});
    l = std::min(l, area2 > 0 ? v6 / area2 : 0.0);  // 3V/A = (6V)/(2A)
  }
  return l;
}

namespace {

std::array<int, 8> reflected(const std::array<int, 8>& kuhn, int mask) {
  std::array<int, 8> r;
  for (int c = 0; c < 8; ++c) r[c] = kuhn[c ^ mask];
  return r;
}

// Soft minimum: sum of (1/l)^8 grows steeply as the shortest altitude shrinks, so moves
// that thin out the worst cells count even before the very worst one improves.
double penalty(double l) {
  const double r = 1.0 / std::max(l, 1e-6);
  const double r2 = r * r, r4 = r2 * r2;
  return r4 * r4;
}

}  // namespace

std::vector<std::array<int, 8>> conforming_kuhn(const Mesh& mesh, const TubeMesh& tube, const std::vector<int>& cells) {
  const TubeSpec& spec = tube.spec();
  const int nc = spec.n_core(), nr = spec.n_radial(), n = spec.n_theta, layers = tube.n_levels() - 1;
  // Flip variables: core a, core b, layer k, ring i, and (hollow tubes) ray j.
  const int va = 0, vb = va + nc, vk = vb + nc, vi = vk + layers, vj = vi + nr, n_vars = vj + (spec.hollow ? n : 0);
  struct Score {
    double min = 1e30;
  };
  struct Item {
    std::array<int, 3> var;   // flip variable of the local u, v, w axes
    std::array<double, 8> l;  // smallest altitude for each reflection mask
  };
  std::vector<Item> items;
  items.reserve(cells.size());
  for (int index : cells) {
    const TubeCell& cell = tube.cells[index];
    Item it;
    if (cell.zone == CellZone::Core) {
      it.var = {va + cell.j, vb + cell.r, vk + cell.layer};
    } else {
      int v = vj + cell.j;
      if (!spec.hollow) {  // the core cell this ray's column faces (rectangle_index sides)
        const int jj = ((cell.j + nc / 2) % n + n) % n, side = jj / nc, t = jj % nc;
        v = side == 0 ? vb + t : side == 1 ? va + nc - t - 1 : side == 2 ? vb + nc - t - 1 : va + t;
      }
      it.var = {vi + cell.r, v, vk + cell.layer};
    }
    for (int m = 0; m < 4; ++m) {  // masks m and 7 - m give the same split
      const int mask = m == 3 ? 4 : m;
      it.l[mask] = it.l[7 - mask] = kuhn_min_altitude(mesh, reflected(cell.kuhn, mask));
    }
    items.push_back(it);
  }
  std::vector<char> flip(n_vars, 0);
  auto mask_of = [&](const Item& it) { return flip[it.var[0]] | flip[it.var[1]] << 1 | flip[it.var[2]] << 2; };
  std::vector<std::vector<int>> users(n_vars);
  for (std::size_t c = 0; c < items.size(); ++c)
    for (int v : items[c].var) users[v].push_back(static_cast<int>(c));
  // Change of the total penalty when the variables `vs` flip (each item counted once).
  std::vector<int> stamp(items.size(), -1), touched;
  int epoch = 0;
  auto delta = [&](std::initializer_list<int> vs) {
    ++epoch;
    double before = 0.0;
    touched.clear();
    for (int v : vs)
      for (int c : users[v])
        if (stamp[c] != epoch) {
          stamp[c] = epoch;
          touched.push_back(c);
          before += penalty(items[c].l[mask_of(items[c])]);
        }
    for (int v : vs) flip[v] ^= 1;
    double after = 0.0;
    for (int c : touched) after += penalty(items[c].l[mask_of(items[c])]);
    for (int v : vs) flip[v] ^= 1;
    return after - before;
  };
  // Deterministic local search: single flips, then pairs, while the penalty drops.
  const double tiny = 1e-12 * penalty(1.0);
  for (int pass = 0; pass < 50; ++pass) {
    bool improved = false;
    for (int v = 0; v < n_vars; ++v)
      if (!users[v].empty() && delta({v}) < -tiny) {
        flip[v] ^= 1;
        improved = true;
      }
    for (int v = 0; v < n_vars; ++v)
      for (int w = v + 1; w < n_vars; ++w)
        if (!users[v].empty() && !users[w].empty() && delta({v, w}) < -tiny) {
          flip[v] ^= 1;
          flip[w] ^= 1;
          improved = true;
        }
    if (!improved) break;
  }
  Score best;
  for (const Item& it : items) best.min = std::min(best.min, it.l[mask_of(it)]);
  std::vector<std::array<int, 8>> out;
  out.reserve(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) out.push_back(reflected(tube.cells[cells[c]].kuhn, mask_of(items[c])));
  return out;
}

}  // namespace hbm::body
