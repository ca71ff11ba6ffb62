#include "hbm/inspect/inspect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>

#include "hbm/core/hex_geometry.hpp"
#include "hbm/core/stable_step.hpp"
#include "hbm/inspect/mesh_view.hpp"
#include "hbm/inspect/quality.hpp"
#include "hbm/inspect/solver_penetration.hpp"
#include "hbm/inspect/surface.hpp"
#include "hbm/inspect/wave_speed.hpp"
#include "hbm/model/compile.hpp"

namespace hbm::inspect {

namespace {

std::array<Vec3, 8> corners(const MeshView& v, const MeshView::Element& e) {
  std::array<Vec3, 8> x;
  for (int k = 0; k < 8; ++k) x[k] = v.x[e.n[k] >= 0 ? e.n[k] : e.n[0]];
  return x;
}

double solid_volume(const MeshView& v, const MeshView::Element& e) {
  if (e.kind == 4) return tet_volume(v.x[e.n[0]], v.x[e.n[1]], v.x[e.n[2]], v.x[e.n[3]]);
  double x[3][8], b[3][8];
  for (int I = 0; I < 8; ++I)
    for (int k = 0; k < 3; ++k) x[k][I] = v.x[e.n[I]][k];
  return hex_gradients(x, b);
}

double shell_area(const MeshView& v, const MeshView::Element& e) {
  const Vec3 &a = v.x[e.n[0]], &b = v.x[e.n[1]], &c = v.x[e.n[2]], &d = v.x[e.n[3]];
  if (e.n[3] == e.n[2]) return 0.5 * (b - a).cross(c - a).norm();
  return 0.5 * (c - a).cross(d - b).norm();
}

// Contact type without the _ID / _TITLE / _MPP suffixes.
std::string contact_type(std::string name) {
  for (const char* suffix : {"_MPP", "_TITLE", "_ID"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      name.erase(name.size() - s.size());
  }
  return name;
}

// ---------------------------------------------------------------- spatial grid
class Grid {
 public:
  explicit Grid(double h) : h_(h) {}
  void insert(const Vec3& lo, const Vec3& hi, int item) {
    const auto a = cell(lo), b = cell(hi);
    for (std::int64_t i = a[0]; i <= b[0]; ++i)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t k = a[2]; k <= b[2]; ++k) cells_[key(i, j, k)].push_back(item);
    n_items_ = std::max(n_items_, item + 1);
  }
  // Calls f(item) once for every item whose box may overlap [lo, hi].
  template <typename F>
  void query(const Vec3& lo, const Vec3& hi, F&& f) {
    if (stamp_.size() < static_cast<std::size_t>(n_items_)) stamp_.assign(n_items_, 0);
    ++tick_;
    const auto a = cell(lo), b = cell(hi);
    for (std::int64_t i = a[0]; i <= b[0]; ++i)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t k = a[2]; k <= b[2]; ++k) {
          auto it = cells_.find(key(i, j, k));
          if (it == cells_.end()) continue;
          for (int item : it->second) {
            if (stamp_[item] == tick_) continue;
            stamp_[item] = tick_;
            f(item);
          }
        }
  }

 private:
  std::array<std::int64_t, 3> cell(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / h_)), static_cast<std::int64_t>(std::floor(p.y() / h_)),
            static_cast<std::int64_t>(std::floor(p.z() / h_))};
  }
  static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    return ((i + (1 << 20)) << 42) | ((j + (1 << 20)) << 21) | (k + (1 << 20));
  }
  double h_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<unsigned> stamp_;
  unsigned tick_ = 0;
  int n_items_ = 0;
};

// p inside the closed tetrahedron abcd (relative tolerance on the barycentric volumes). A
// node on an element face is inside: on an inner face of the other volume it is in it,
// and on its exterior surface the depth below is zero.
bool inside_tet(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double v = (b - a).dot((c - a).cross(d - a));
  if (std::abs(v) < 1e-14) return false;
  const double eps = 1e-9 * std::abs(v);
  const double s = v > 0 ? 1.0 : -1.0;
  const double v0 = s * (b - p).dot((c - p).cross(d - p));
  const double v1 = s * (p - a).dot((c - a).cross(d - a));
  const double v2 = s * (b - a).dot((p - a).cross(d - a));
  const double v3 = s * (b - a).dot((c - a).cross(p - a));
  return v0 > -eps && v1 > -eps && v2 > -eps && v3 > -eps;
}

// Inside a solid element (hexahedra as six tetrahedra around the 1-7 diagonal).
bool inside_solid(const MeshView& v, const MeshView::Element& e, const Vec3& p) {
  const auto& n = e.n;
  if (e.kind == 4) return inside_tet(p, v.x[n[0]], v.x[n[1]], v.x[n[2]], v.x[n[3]]);
  static constexpr int kTets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                      {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  for (const auto& t : kTets)
    if (inside_tet(p, v.x[n[t[0]]], v.x[n[t[1]]], v.x[n[t[2]]], v.x[n[t[3]]])) return true;
  return false;
}

// One side of a contact: its faces, solids (volumes), nodes with their half thickness.
struct Side {
  std::vector<Face> faces;
  std::vector<double> face_half;       // half contact thickness of each face
  std::vector<int> solids;             // indices into view.solids
  std::map<int, double> node_half;     // surface nodes -> half thickness (0 on solids)
  std::vector<int> node_only;          // node-set sides
};

Side make_side(const MeshView& v, std::int64_t sid, int type, double thickness_override) {
  Side s;
  std::vector<char> mask(v.parts.size(), 0);
  bool parts = false;
  if (type == 2 || type == 3 || type == 5) {
    parts = true;
    if (type == 5) std::fill(mask.begin(), mask.end(), 1);
    else if (type == 3) {
      auto it = v.part_index.find(sid);
      if (it != v.part_index.end()) mask[it->second] = 1;
    } else {
      auto it = v.part_sets.find(sid);
      if (it != v.part_sets.end())
        for (int p : it->second)
          if (p >= 0) mask[p] = 1;
    }
  }
  if (parts) {
    s.faces = exterior_faces(v, mask);
    for (std::size_t e = 0; e < v.solids.size(); ++e)
      if (mask[v.solids[e].part]) s.solids.push_back(static_cast<int>(e));
  } else if (type == 0) {
    auto it = v.segment_sets.find(sid);
    if (it != v.segment_sets.end())
      for (const auto& q : it->second)
        if (q[0] >= 0 && q[1] >= 0 && q[2] >= 0 && q[3] >= 0) s.faces.push_back({q, -1, -1, false});
  } else if (type == 4) {
    auto it = v.node_sets.find(sid);
    if (it != v.node_sets.end())
      for (int n : it->second)
        if (n >= 0) s.node_only.push_back(n);
  }
  for (const Face& f : s.faces) {
    double half = 0.0;
    if (f.shell) half = 0.5 * (thickness_override > 0 ? thickness_override : v.parts[f.part].thickness);
    s.face_half.push_back(half);
    const int m = f.triangle() ? 3 : 4;
    for (int k = 0; k < m; ++k) {
      auto [it, fresh] = s.node_half.emplace(f.n[k], half);
      if (!fresh) it->second = std::max(it->second, half);
    }
  }
  return s;
}

struct Penetration {
  double max = 0.0;
  int count = 0;
  int checked = 0;
  std::int64_t worst_node = 0;
};

// Nodes of `from` against the surface and volumes of `to`. `self`: single surface (the
// faces around a node's neighbours are its own and are not contact candidates).
void penetrations(const MeshView& v, const Side& from, const Side& to, bool self, const std::set<int>& skip,
                  Penetration& out) {
  if (to.faces.empty() && to.solids.empty()) return;
  // Grids with a cell of about twice the median face size.
  std::vector<double> sizes;
  for (std::size_t f = 0; f < to.faces.size(); f += 7) sizes.push_back((v.x[to.faces[f].n[2]] - v.x[to.faces[f].n[0]]).norm());
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  const double h = std::max(2.0, sizes.empty() ? 10.0 : 2.0 * sizes[sizes.size() / 2]);
  Grid faces(h), solids(h);
  double max_half = 0.0;
  for (std::size_t f = 0; f < to.faces.size(); ++f) {
    Vec3 lo = v.x[to.faces[f].n[0]], hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(v.x[to.faces[f].n[k]]);
      hi = hi.cwiseMax(v.x[to.faces[f].n[k]]);
    }
    faces.insert(lo, hi, static_cast<int>(f));
    max_half = std::max(max_half, to.face_half[f]);
  }
  for (std::size_t i = 0; i < to.solids.size(); ++i) {
    const MeshView::Element& e = v.solids[to.solids[i]];
    Vec3 lo = v.x[e.n[0]], hi = lo;
    for (int k = 1; k < 8; ++k) {
      lo = lo.cwiseMin(v.x[e.n[k]]);
      hi = hi.cwiseMax(v.x[e.n[k]]);
    }
    solids.insert(lo, hi, static_cast<int>(i));
  }
  // Node -> faces of the node's own surface (for the single-surface neighbourhood).
  std::unordered_map<int, std::vector<int>> node_faces;
  if (self)
    for (std::size_t f = 0; f < to.faces.size(); ++f)
      for (int k = 0; k < 4; ++k) node_faces[to.faces[f].n[k]].push_back(static_cast<int>(f));

  auto has_node = [](const std::array<int, 4>& q, int n) { return q[0] == n || q[1] == n || q[2] == n || q[3] == n; };
  for (const auto& [node, half] : from.node_half) {
    if (skip.count(node)) continue;
    ++out.checked;
    const Vec3& p = v.x[node];
    // Faces excluded: those with the node; single surface: those touching its neighbours too.
    std::set<int> near_nodes{node};
    if (self) {
      auto it = node_faces.find(node);
      if (it != node_faces.end())
        for (int f : it->second)
          for (int k = 0; k < 4; ++k) near_nodes.insert(to.faces[f].n[k]);
    }
    auto excluded = [&](const Face& f) {
      for (int k = 0; k < 4; ++k)
        if (near_nodes.count(f.n[k])) return true;
      return false;
    };
    bool inside = false;
    solids.query(p, p, [&](int i) {
      if (inside) return;
      const MeshView::Element& e = v.solids[to.solids[i]];
      for (int k = 0; k < 8; ++k)
        if (e.n[k] == node) return;
      if (inside_solid(v, e, p)) inside = true;
    });
    double pen = 0.0;
    if (inside) {
      // Depth: distance to the volume's exterior surface (searched out to 40 mm).
      double depth = 1e300;
      for (double r : {2.0, 8.0, 40.0}) {
        const Vec3 d(r, r, r);
        faces.query(p - d, p + d, [&](int f) {
          if (has_node(to.faces[f].n, node) || to.face_half[f] > 0) return;
          depth = std::min(depth, face_distance(v, to.faces[f], p));
        });
        if (depth <= r) break;
      }
      pen = std::min(depth, 40.0) + half;
    }
    const double reach = half + max_half;
    if (reach > 0) {
      const Vec3 d(reach, reach, reach);
      faces.query(p - d, p + d, [&](int f) {
        const Face& face = to.faces[f];
        if (excluded(face)) return;
        const double gap = half + to.face_half[f];
        if (!(gap > 0)) return;
        bool projects = false;
        const double dist = face_distance(v, face, p, &projects);
        if (projects && dist < gap) pen = std::max(pen, gap - dist);
      });
    }
    if (pen > kReported) {  // below it a node only touches (solver_penetration.hpp)
      ++out.count;
      if (pen > out.max) {
        out.max = pen;
        out.worst_node = v.node_id[node];
      }
    }
  }
}

// Tied contact: the largest distance from a slave node to the master surface.
void tied_gaps(const MeshView& v, const Side& slave, const Side& master, ContactEntry& entry) {
  std::vector<int> nodes = slave.node_only;
  for (const auto& [n, h] : slave.node_half) nodes.push_back(n);
  Grid grid(10.0);
  for (std::size_t f = 0; f < master.faces.size(); ++f) {
    Vec3 lo = v.x[master.faces[f].n[0]], hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(v.x[master.faces[f].n[k]]);
      hi = hi.cwiseMax(v.x[master.faces[f].n[k]]);
    }
    grid.insert(lo, hi, static_cast<int>(f));
  }
  entry.slave_nodes = static_cast<int>(nodes.size());
  for (int n : nodes) {
    const Vec3& p = v.x[n];
    double best = 1e300;
    for (double r : {2.0, 10.0, 40.0}) {
      const Vec3 d(r, r, r);
      grid.query(p - d, p + d, [&](int f) { best = std::min(best, face_distance(v, master.faces[f], p)); });
      if (best <= r) break;
    }
    best = std::min(best, 40.0);
    entry.penetration_max = std::max(entry.penetration_max, best);
    if (best > 1.0) ++entry.penetrating_nodes;
  }
}

std::vector<long> histogram(const std::vector<double>& values) {
  std::vector<long> h(11, 0);
  for (double q : values) {
    if (q <= 0) ++h[0];
    else ++h[1 + std::min(9, static_cast<int>(q * 10.0))];
  }
  return h;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(fraction * values.size()));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

}  // namespace

InspectReport inspect_deck(const keyword::Deck& deck, const std::string& manifest_json, const InspectOptions& options) {
  InspectReport r;
  const MeshView v = make_view(deck, manifest_json);

  // Compile (not to run): diagnostics, and the wave speed of every simulated law.
  Diagnostics diagnostics;
  std::map<std::int64_t, std::pair<double, double>> compiled_speed;  // MID -> wave speed, step factor
  std::optional<model::Model> compiled = model::compile(deck, diagnostics, {.runnable = false});
  r.compile_errors = diagnostics.n_errors();
  r.compile_warnings = diagnostics.n_warnings();
  if (compiled)
    for (const model::Material& mat : compiled->materials)
      if (mat.wave_speed > 0.0) compiled_speed[mat.id.value] = {mat.wave_speed, mat.step_factor};

  // ---------------------------------------------------------------- counts
  auto part_rigid = [&](int p) {
    const int mi = v.parts[p].material;
    return mi >= 0 && v.materials[mi].rigid;
  };
  long rigid = 0, deformable = 0;
  for (const auto& e : v.solids) {
    (part_rigid(e.part) ? rigid : deformable) += 1;
    ++r.elements[e.kind == 4 ? "tetrahedra" : e.kind == 8 ? "hexahedra" : e.kind == 6 ? "pentahedra" : "solids_other"];
  }
  for (const auto& e : v.shells) {
    (part_rigid(e.part) ? rigid : deformable) += 1;
    ++r.elements[e.n[3] == e.n[2] ? "shells_triangular" : "shells_quadrilateral"];
  }
  r.elements["solids"] = static_cast<long>(v.solids.size());
  r.elements["shells"] = static_cast<long>(v.shells.size());
  r.elements["beams"] = static_cast<long>(v.beams.size());
  r.elements["discrete"] = static_cast<long>(v.discretes.size());
  r.elements["mass"] = static_cast<long>(v.point_masses.size());
  r.elements["rigid"] = rigid;
  r.elements["deformable"] = deformable;
  r.elements["total"] = static_cast<long>(v.solids.size() + v.shells.size() + v.beams.size() + v.discretes.size());
  r.contacts["total"] = static_cast<int>(v.contacts.size());
  for (const auto& c : v.contacts) ++r.contacts[contact_type(c.keyword)];
  int n_joints = 0;
  for (const auto& [type, n] : v.joints_by_type) {
    r.joints[contact_type(type)] += n;
    n_joints += n;
  }
  r.joints["total"] = n_joints;
  r.joints["stiffness"] = v.n_joint_stiffness;

  r.rigid_edges = rigid_shell_edges(v);

  // ---------------------------------------------------------------- masses
  std::vector<double> part_mass(v.parts.size(), 0.0);
  std::vector<Vec3> part_moment(v.parts.size(), Vec3::Zero());
  std::vector<char> given(v.parts.size(), 0);  // rigid bodies with *PART_INERTIA (by lead part)
  auto lead = [&](int p) {
    auto it = v.rigid_lead.find(p);
    return it == v.rigid_lead.end() ? p : it->second;
  };
  for (std::size_t p = 0; p < v.parts.size(); ++p)
    if (v.parts[p].has_inertia && part_rigid(static_cast<int>(p))) {
      given[lead(static_cast<int>(p))] = 1;
      part_mass[p] += v.parts[p].inertia_mass;
      part_moment[p] += v.parts[p].inertia_mass * v.parts[p].inertia_com;
    }
  auto density = [&](int p) { return v.parts[p].material >= 0 ? v.materials[v.parts[p].material].density : 0.0; };
  for (const auto& e : v.solids) {
    if (part_rigid(e.part) && given[lead(e.part)]) continue;
    const double m = std::abs(solid_volume(v, e)) * density(e.part);
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 8; ++k) c += v.x[e.n[k]];
    part_mass[e.part] += m;
    part_moment[e.part] += m * c / 8.0;
  }
  for (const auto& e : v.shells) {
    if (part_rigid(e.part) && given[lead(e.part)]) continue;
    const double m = shell_area(v, e) * v.parts[e.part].thickness * density(e.part);
    const Vec3 c = 0.25 * (v.x[e.n[0]] + v.x[e.n[1]] + v.x[e.n[2]] + v.x[e.n[3]]);
    part_mass[e.part] += m;
    part_moment[e.part] += m * c;
  }
  Vec3 moment = Vec3::Zero();
  for (std::size_t p = 0; p < v.parts.size(); ++p) {
    r.mass_total += part_mass[p];
    moment += part_moment[p];
  }
  // Mass elements: the region of the rigid part whose extra node carries them.
  std::map<std::pair<std::string, std::string>, double> point_region;
  for (const auto& [n, m] : v.point_masses) {
    r.mass_total += m;
    moment += m * v.x[n];
    auto it = v.extra_node_part.find(n);
    if (it != v.extra_node_part.end()) point_region[{v.parts[it->second].region, v.parts[it->second].side}] += m;
    else point_region[{"", ""}] += m;
  }
  if (r.mass_total > 0) r.cog = moment / r.mass_total;

  // Regions (from the manifest): limbs by side, the mean of the sides against the target.
  if (!manifest_json.empty()) {
    try {
      const nlohmann::json man = nlohmann::json::parse(manifest_json);
      std::vector<std::string> order;
      std::map<std::string, RegionEntry> regions;
      std::map<std::string, bool> sided;
      for (const auto& g : man.at("regions")) {
        const std::string name = g.at("name");
        if (!regions.count(name)) {
          order.push_back(name);
          regions[name] = RegionEntry{name, 0.0, g.value("target", 0.0), g.value("sd", 0.0)};
        }
        if (!g.value("side", std::string()).empty()) sided[name] = true;
      }
      auto add = [&](const std::string& region, const std::string& side, double m) {
        auto it = regions.find(region);
        if (it == regions.end()) return;
        if (!sided[region]) it->second.mass += m;
        else if (side == "left") it->second.left += m;
        else if (side == "right") it->second.right += m;
        else {
          it->second.left += 0.5 * m;
          it->second.right += 0.5 * m;
        }
      };
      for (std::size_t p = 0; p < v.parts.size(); ++p) add(v.parts[p].region, v.parts[p].side, part_mass[p]);
      for (const auto& [key, m] : point_region) add(key.first, key.second, m);
      for (const std::string& name : order) {
        RegionEntry e = regions[name];
        if (sided[name]) e.mass = 0.5 * (e.left + e.right);
        r.regions.push_back(e);
      }
    } catch (const std::exception& e) {
      r.notes.push_back(fmt::format("manifest regions not read: {}", e.what()));
    }
  }

  // ---------------------------------------------------------------- time step
  std::vector<TimestepEntry> steps;
  std::map<int, std::pair<double, double>> speed_of_material;  // index -> solid (c, factor)
  auto solid_speed = [&](int mi) -> std::pair<double, double> {
    auto it = speed_of_material.find(mi);
    if (it != speed_of_material.end()) return it->second;
    std::pair<double, double> s{0.0, 1.0};
    auto c = compiled_speed.find(v.materials[mi].id);
    if (c != compiled_speed.end()) s = c->second;
    else s.first = estimated_wave_speed(v, v.materials[mi], false);
    speed_of_material[mi] = s;
    return s;
  };
  double hbm_min = 1e300;
  bool estimated = false;
  for (const auto& e : v.solids) {
    if (part_rigid(e.part) || v.parts[e.part].material < 0) continue;
    const auto [c, factor] = solid_speed(v.parts[e.part].material);
    if (!(c > 0)) continue;
    if (!compiled_speed.count(v.materials[v.parts[e.part].material].id)) estimated = true;
    const std::array<Vec3, 8> x = corners(v, e);
    const double l = e.kind == 4 ? tet_characteristic_length(x[0], x[1], x[2], x[3]) : hex_characteristic_length(x);
    steps.push_back({e.id, v.parts[e.part].id, e.kind == 4 ? "tetrahedron" : "hexahedron", l / c, l, c});
    hbm_min = std::min(hbm_min, factor * l / c);
  }
  std::map<int, double> shell_speed;
  for (const auto& e : v.shells) {
    if (part_rigid(e.part) || v.parts[e.part].material < 0) continue;
    const int mi = v.parts[e.part].material;
    if (!shell_speed.count(mi)) shell_speed[mi] = estimated_wave_speed(v, v.materials[mi], true);
    const double c = shell_speed[mi];
    if (!(c > 0)) continue;
    const double l = shell_characteristic_length(v.x[e.n[0]], v.x[e.n[1]], v.x[e.n[2]], v.x[e.n[3]], e.n[3] == e.n[2]);
    steps.push_back({e.id, v.parts[e.part].id, "shell", l / c, l, c});
    hbm_min = std::min(hbm_min, l / c);
  }
  const std::size_t n_top = std::min<std::size_t>(steps.size(), static_cast<std::size_t>(std::max(options.n_controlling, 1)));
  std::partial_sort(steps.begin(), steps.begin() + n_top, steps.end(), [](const TimestepEntry& a, const TimestepEntry& b) {
    return a.dt < b.dt || (a.dt == b.dt && a.element < b.element);
  });
  r.controlling.assign(steps.begin(), steps.begin() + n_top);
  r.timestep_min = steps.empty() ? 0.0 : r.controlling.front().dt;
  r.timestep_hbm_min = steps.empty() ? 0.0 : hbm_min;
  for (const TimestepEntry& s : steps)
    if (s.kind != "shell") r.timestep_solid_min = r.timestep_solid_min > 0 ? std::min(r.timestep_solid_min, s.dt) : s.dt;
  for (const TimestepEntry& s : steps)
    if (s.kind == "shell") r.timestep_shell_min = r.timestep_shell_min > 0 ? std::min(r.timestep_shell_min, s.dt) : s.dt;
  if (estimated)
    r.notes.push_back(
        "wave speeds of laws the solver does not simulate yet are estimated from the card values "
        "(src/hbm/inspect/wave_speed.hpp)");

  // ---------------------------------------------------------------- quality
  std::vector<double> sj, aspect, warp, tetq;
  for (const auto& e : v.solids) {
    const std::array<Vec3, 8> x = corners(v, e);
    if (e.kind == 8) {
      const double q = hex_scaled_jacobian(x);
      sj.push_back(q);
      aspect.push_back(hex_aspect_ratio(x));
      warp.push_back(hex_warpage_degrees(x));
      if (q <= 0) ++r.inverted;
    } else if (e.kind == 4) {
      const double q = tet_quality(x[0], x[1], x[2], x[3]);
      tetq.push_back(tet_volume(x[0], x[1], x[2], x[3]) > 0 ? q : -q);
      if (!(tet_volume(x[0], x[1], x[2], x[3]) > 0)) ++r.inverted;
    } else if (!(solid_volume(v, e) > 0)) {
      ++r.inverted;
    }
  }
  if (!sj.empty()) {
    r.hex_sj_min = *std::min_element(sj.begin(), sj.end());
    r.hex_sj_p05 = percentile(sj, 0.05);
    r.aspect_max = *std::max_element(aspect.begin(), aspect.end());
    r.aspect_p95 = percentile(aspect, 0.95);
    r.warpage_max = *std::max_element(warp.begin(), warp.end());
    r.warpage_p95 = percentile(warp, 0.95);
  }
  r.hex_sj_histogram = histogram(sj);
  if (!tetq.empty()) r.tet_quality_min = *std::min_element(tetq.begin(), tetq.end());
  r.tet_quality_histogram = histogram(tetq);

  // ---------------------------------------------------------------- contacts
  // The solver's view (solver_penetration.hpp), by interface id: _ID, else the position
  // among the penalty and tied contacts (model/compile_contacts.cpp).
  std::map<std::int64_t, SolverPenetration> solver_view;
  if (compiled && options.penetration)
    for (const SolverPenetration& p : solver_initial_penetrations(std::move(*compiled))) solver_view[p.contact_id] = p;
  std::int64_t position = 0;
  for (const MeshView::Contact& c : v.contacts) {
    ContactEntry entry;
    entry.id = c.id;
    entry.name = c.heading;
    entry.type = contact_type(c.keyword);
    const bool interior = entry.type == "CONTACT_INTERIOR";
    const bool tied = entry.type.find("TIED") != std::string::npos;
    const bool single = entry.type.find("SINGLE_SURFACE") != std::string::npos;
    if (!interior) ++position;
    if (interior || !options.penetration) {
      entry.checked = false;
      r.contact_checks.push_back(entry);
      continue;
    }
    const Side slave = make_side(v, c.ssid, c.sstyp, c.sst);
    entry.free_edges = free_edges(slave.faces);
    if (tied) {
      const Side master = make_side(v, c.msid, c.mstyp, c.mst);
      entry.free_edges += free_edges(master.faces);
      tied_gaps(v, slave, master, entry);
      r.tied_gap_max = std::max(r.tied_gap_max, entry.penetration_max);
      r.contact_checks.push_back(entry);
      continue;
    }
    Penetration pen;
    if (single) {
      penetrations(v, slave, slave, true, {}, pen);
    } else {
      const Side master = make_side(v, c.msid, c.mstyp, c.mst);
      entry.free_edges += free_edges(master.faces);
      std::set<int> shared;
      for (const auto& [n, h] : slave.node_half)
        if (master.node_half.count(n)) shared.insert(n);
      penetrations(v, slave, master, false, shared, pen);
      penetrations(v, master, slave, false, shared, pen);  // automatic: both ways
    }
    entry.penetration_max = pen.max;
    entry.penetrating_nodes = pen.count;
    entry.slave_nodes = pen.checked;
    entry.worst_node = pen.worst_node;
    if (auto it = solver_view.find(c.id != 0 ? c.id : position); it != solver_view.end()) {
      entry.solver_checked = true;
      entry.solver_penetration_max = it->second.max;
      entry.solver_penetrating_nodes = it->second.count;
      entry.solver_worst_node = it->second.worst_node;
    }
    r.initial_penetration_max = std::max({r.initial_penetration_max, pen.max, entry.solver_penetration_max});
    r.contact_checks.push_back(entry);
  }
  return r;
}

nlohmann::json to_json(const InspectReport& r) {
  nlohmann::json j;
  j["mass_total"] = r.mass_total;
  j["cog"] = {r.cog.x(), r.cog.y(), r.cog.z()};
  j["elements"] = r.elements;
  j["contacts"] = r.contacts;
  j["joints"] = r.joints;
  j["timestep_min"] = r.timestep_min;
  j["timestep_note"] = "ms, no mass scaling: l / c (LS-DYNA estimate, before TSSFAC); timestep_hbm_min includes "
                       "hbm's near-incompressibility factor (core/stable_step.hpp)";
  j["timestep_hbm_min"] = r.timestep_hbm_min;
  j["timestep_solid_min"] = r.timestep_solid_min;
  j["timestep_shell_min"] = r.timestep_shell_min;
  nlohmann::json ctrl = nlohmann::json::array();
  for (const TimestepEntry& t : r.controlling)
    ctrl.push_back({{"element", t.element}, {"part", t.part}, {"kind", t.kind}, {"dt", t.dt}, {"length", t.length},
                    {"wave_speed", t.wave_speed}});
  j["timestep_controlling"] = ctrl;
  nlohmann::json regions = nlohmann::json::array();
  int within = 0;
  for (const RegionEntry& g : r.regions) {
    const bool ok = std::abs(g.mass - g.target) <= g.sd;
    within += ok;
    nlohmann::json e = {{"name", g.name}, {"mass", g.mass}, {"target", g.target}, {"sd", g.sd}, {"within_sd", ok}};
    if (g.left > 0 || g.right > 0) {
      e["left"] = g.left;
      e["right"] = g.right;
    }
    regions.push_back(e);
  }
  j["regions"] = regions;
  j["regions_within_sd"] = within;
  j["quality"] = {{"hex_scaled_jacobian_min", r.hex_sj_min},
                  {"hex_scaled_jacobian_p05", r.hex_sj_p05},
                  {"hex_scaled_jacobian_histogram", r.hex_sj_histogram},
                  {"histogram_bins", "<=0, (0,0.1], (0.1,0.2], ..., (0.9,1]"},
                  {"hex_aspect_ratio_max", r.aspect_max},
                  {"hex_aspect_ratio_p95", r.aspect_p95},
                  {"hex_warpage_max_deg", r.warpage_max},
                  {"hex_warpage_p95_deg", r.warpage_p95},
                  {"tet_quality_min", r.tet_quality_min},
                  {"tet_quality_histogram", r.tet_quality_histogram},
                  {"inverted", r.inverted}};
  nlohmann::json bones = nlohmann::json::array();
  for (const RigidEdgeEntry& b : r.rigid_edges)
    bones.push_back({{"part", b.part}, {"heading", b.heading}, {"shells", b.shells}, {"edge_median", b.median},
                     {"edge_max", b.max}});
  j["rigid_shell_edges"] = bones;
  j["initial_penetration_max"] = r.initial_penetration_max;
  j["tied_gap_max"] = r.tied_gap_max;
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactEntry& c : r.contact_checks) {
    nlohmann::json e = {{"id", c.id}, {"name", c.name}, {"type", c.type}, {"checked", c.checked}};
    if (c.checked) {
      e["penetration_max"] = c.penetration_max;
      e["penetrating_nodes"] = c.penetrating_nodes;
      e["nodes_checked"] = c.slave_nodes;
      e["free_edges"] = c.free_edges;
      if (c.worst_node) e["worst_node"] = c.worst_node;
      if (c.solver_checked)
        e["solver"] = {{"penetration_max", c.solver_penetration_max},
                       {"penetrating_nodes", c.solver_penetrating_nodes},
                       {"worst_node", c.solver_worst_node}};
      if (c.type.find("TIED") != std::string::npos) e["note"] = "tied: largest slave distance to the master surface; "
                                                               "penetrating_nodes = slaves farther than 1 mm";
    }
    contacts.push_back(e);
  }
  j["contact_checks"] = contacts;
  j["compile"] = {{"errors", r.compile_errors}, {"warnings", r.compile_warnings}};
  j["notes"] = r.notes;
  return j;
}

namespace {
// Rigid shell parts: the coarsest part median and longest edge, then each part, three a line.
std::string rigid_edges_text(const std::vector<RigidEdgeEntry>& parts) {
  if (parts.empty()) return "";
  const auto coarse = std::max_element(parts.begin(), parts.end(),
                                       [](const auto& a, const auto& b) { return a.median < b.median; });
  const auto longest =
      std::max_element(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.max < b.max; });
  std::string s = fmt::format("bones     {} rigid shell parts: largest median edge {:.2f} mm ({}), longest edge {:.2f} mm "
                              "({}); per part median / max mm (shells)\n",
                              parts.size(), coarse->median, coarse->heading, longest->max, longest->heading);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const RigidEdgeEntry& b = parts[i];
    const std::string name = b.heading.substr(0, b.heading.find(" (rigid"));  // drop "(rigid shell)"
    s += fmt::format("{}{:<30.30} {:5.2f} {:5.2f} ({:>5})", i % 3 == 0 ? "  " : "   ", name, b.median, b.max, b.shells);
    if (i % 3 == 2 || i + 1 == parts.size()) s += "\n";
  }
  return s;
}
}  // namespace

std::string to_text(const InspectReport& r) {
  std::string s;
  auto get = [](const auto& m, const char* k) {
    auto it = m.find(k);
    return it == m.end() ? 0L : static_cast<long>(it->second);
  };
  s += fmt::format("elements  total {}  deformable {}  rigid {}\n", get(r.elements, "total"),
                   get(r.elements, "deformable"), get(r.elements, "rigid"));
  s += "  ";
  for (const auto& [k, n] : r.elements)
    if (k != "total" && k != "deformable" && k != "rigid") s += fmt::format("{} {}  ", k, n);
  s += "\ncontacts  ";
  for (const auto& [k, n] : r.contacts) s += fmt::format("{} {}  ", k, n);
  s += "\njoints    ";
  for (const auto& [k, n] : r.joints) s += fmt::format("{} {}  ", k, n);
  s += fmt::format("\nmass      {:.3f} kg  centre of gravity ({:.1f}, {:.1f}, {:.1f}) mm\n", r.mass_total, r.cog.x(),
                   r.cog.y(), r.cog.z());
  if (!r.regions.empty()) {
    s += fmt::format("  {:<14} {:>9} {:>9} {:>7} {:>7}\n", "region", "mass kg", "target", "SD", "dev/SD");
    int within = 0;
    for (const RegionEntry& g : r.regions) {
      const double z = g.sd > 0 ? (g.mass - g.target) / g.sd : 0.0;
      within += std::abs(z) <= 1.0;
      s += fmt::format("  {:<14} {:9.3f} {:9.3f} {:7.3f} {:+7.2f}{}\n", g.name, g.mass, g.target, g.sd, z,
                       g.left > 0 || g.right > 0 ? fmt::format("  (left {:.3f}, right {:.3f})", g.left, g.right) : "");
    }
    s += fmt::format("  {} of {} regions within one SD\n", within, r.regions.size());
  }
  s += fmt::format("time step {:.3f} us (l/c, no mass scaling; solids {:.3f}, shells {:.3f}; hbm with its "
                   "incompressibility factor {:.3f} us)\n",
                   1e3 * r.timestep_min, 1e3 * r.timestep_solid_min, 1e3 * r.timestep_shell_min, 1e3 * r.timestep_hbm_min);
  for (const TimestepEntry& t : r.controlling)
    s += fmt::format("  element {:>9} part {:>4} {:<11} dt {:.3f} us  l {:.3f} mm  c {:.1f} m/s\n", t.element, t.part,
                     t.kind, 1e3 * t.dt, t.length, t.wave_speed);
  s += fmt::format("quality   hexahedra scaled Jacobian min {:.3f}, 5th percentile {:.3f}; aspect max {:.2f} (p95 {:.2f}); "
                   "warpage max {:.1f} deg (p95 {:.1f}); tetrahedra quality min {:.3f}; inverted {}\n",
                   r.hex_sj_min, r.hex_sj_p05, r.aspect_max, r.aspect_p95, r.warpage_max, r.warpage_p95,
                   r.tet_quality_min, r.inverted);
  s += "  scaled Jacobian histogram (<=0, 0-0.1, ..., 0.9-1):";
  for (long n : r.hex_sj_histogram) s += fmt::format(" {}", n);
  s += "\n  tetrahedron quality histogram:";
  for (long n : r.tet_quality_histogram) s += fmt::format(" {}", n);
  s += "\n";
  s += rigid_edges_text(r.rigid_edges);
  s += fmt::format("contacts  initial penetration max {:.4f} mm; tied gap max {:.4f} mm\n", r.initial_penetration_max,
                   r.tied_gap_max);
  for (const ContactEntry& c : r.contact_checks) {
    if (!c.checked) {
      s += fmt::format("  {:>3} {:<24} {:<40} not checked\n", c.id, c.name, c.type);
      continue;
    }
    s += fmt::format("  {:>3} {:<24} {:<40} {} {:.4f} mm ({} of {} nodes)  free edges {}\n", c.id, c.name, c.type,
                     c.type.find("TIED") != std::string::npos ? "gap max" : "penetration max", c.penetration_max,
                     c.penetrating_nodes, c.slave_nodes, c.free_edges);
    if (c.solver_checked)
      s += fmt::format("  {:>3} {:<24} {:<40} solver: {:.4f} mm ({} nodes, worst {})\n", "", "", "",
                       c.solver_penetration_max, c.solver_penetrating_nodes, c.solver_worst_node);
  }
  s += fmt::format("compile   {} errors, {} warnings (not simulated yet: see hbm check)\n", r.compile_errors,
                   r.compile_warnings);
  for (const std::string& n : r.notes) s += "note: " + n + "\n";
  return s;
}

}  // namespace hbm::inspect
