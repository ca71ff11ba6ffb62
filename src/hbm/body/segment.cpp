#include "hbm/body/segment.hpp"

#include <cmath>

#include "hbm/body/tet_split.hpp"

namespace hbm::body {

int circumferential_division(double perimeter, double h) {
  const int n = static_cast<int>(std::lround(perimeter / h / 8.0)) * 8;
  return std::max(16, n);
}

void emit_cells(Mesh& mesh, const TubeMesh& tube, int flesh_part, const std::vector<CapSpec>& caps, int& n_hex,
                int& n_tet) {
  std::vector<const CapSpec*> cap_of(tube.cells.size(), nullptr);
  std::vector<int> cap_cells;
  for (std::size_t index = 0; index < tube.cells.size(); ++index) {
    Vec3 c = Vec3::Zero();
    for (int n : tube.cells[index].hex) c += mesh.nodes[n];
    c /= 8.0;
    const int layer = tube.cells[index].layer, last = tube.n_levels() - 2;
    for (const CapSpec& cs : caps)
      if ((c - cs.centre).norm() < cs.radius || (cs.whole_layer == CapLayer::First && layer == 0) ||
          (cs.whole_layer == CapLayer::Last && layer == last)) {
        cap_of[index] = &cs;
        cap_cells.push_back(static_cast<int>(index));
        break;
      }
  }
  // The caps' split is chosen to avoid slivers (tet_split.hpp); caps of one tube never
  // touch each other, so one conforming choice serves them all.
  const std::vector<std::array<int, 8>> kuhn = conforming_kuhn(mesh, tube, cap_cells);
  std::size_t next = 0;
  for (std::size_t index = 0; index < tube.cells.size(); ++index) {
    if (cap_of[index]) {
      for (const auto& t : kuhn_tets(kuhn[next++])) mesh.add_tet(cap_of[index]->part, t);
      n_tet += 6;
    } else {
      mesh.add_hex(flesh_part, tube.cells[index].hex);
      ++n_hex;
    }
  }
}

void fit_core(TubeLevel& level, const TubeSpec& spec, const std::function<double(const Vec3&)>& outline,
              double fraction, double bone_rx, double bone_ry, double cell, double min_ring, double max_aspect) {
  const Frame& f = level.frame;
  const int n = spec.n_theta, nc = spec.n_core();
  const double rf = outline(f.e1), rb = outline(-f.e1), rl = outline(f.e2), rr = outline(-f.e2);
  // A bone needs one core cell around it; a boneless core (the viscera) may shrink to a
  // sliver where the outline is shallow (the upper thorax between sternum and spine), which
  // is what keeps every rectangle node min_ring inside the outline there.
  const double min_x = bone_rx > 0 ? bone_rx + cell : 0.05 * cell;
  const double min_y = bone_ry > 0 ? bone_ry + cell : 0.05 * cell;
  level.front = std::max(fraction * rf, min_x);
  level.back = std::max(fraction * rb, min_x);
  level.left = std::max(fraction * rl, min_y);
  level.right = std::max(fraction * rr, min_y);
  auto cap_aspect = [&]() {
    if (max_aspect <= 0) return;
    const double lateral = std::max(max_aspect * 0.5 * (level.front + level.back), min_y);
    level.left = std::min(level.left, lateral);
    level.right = std::min(level.right, lateral);
  };
  cap_aspect();
  level.outer.assign(n, 0.0);
  for (int it = 0; it < 16; ++it) {
    double ratio[4] = {1.0, 1.0, 1.0, 1.0};  // front, back, left, right
    bool violated = false;
    for (int j = 0; j < n; ++j) {
      const Vec3 node = rectangle_node(spec, level, j);
      const double d = (node - f.origin).norm();
      const double r = outline((node - f.origin) / d);
      level.outer[j] = r;
      if (d <= r - min_ring) continue;
      violated = true;
      const double q = std::max(0.3, 0.97 * (r - min_ring) / d);
      const auto [a, b] = rectangle_index(j, n);
      if (a == nc) ratio[0] = std::min(ratio[0], q);
      if (a == 0) ratio[1] = std::min(ratio[1], q);
      if (b == nc) ratio[2] = std::min(ratio[2], q);
      if (b == 0) ratio[3] = std::min(ratio[3], q);
    }
    if (!violated) break;
    level.front = std::max(level.front * ratio[0], min_x);
    level.back = std::max(level.back * ratio[1], min_x);
    level.left = std::max(level.left * ratio[2], min_y);
    level.right = std::max(level.right * ratio[3], min_y);
    cap_aspect();
  }
}

BoneBlock bone_block(int n_theta, double front, double back, double left, double right, double rx, double ry) {
  const int nc = n_theta / 4;
  BoneBlock b;
  b.radius_x = rx;
  b.radius_y = ry;
  auto range = [&](double lo, double hi, double r, int& i0, int& i1) {
    const double span = lo + hi;
    int cells = std::clamp(static_cast<int>(std::lround(nc * 2.0 * r / span)), 2, nc - 2);
    int start = static_cast<int>(std::lround(nc * (lo - r) / span));
    start = std::clamp(start, 1, nc - 1 - cells);
    i0 = start;
    i1 = start + cells;
  };
  range(back, front, rx, b.a0, b.a1);
  range(right, left, ry, b.b0, b.b1);
  return b;
}

SegmentResult build_segment(BodyModel& model, const SegmentSpec& spec) {
  Mesh& mesh = model.mesh;
  const double h = model.h;
  const LimbEnvelope& env = spec.envelope;
  SegmentResult result;

  // Levels: uniform in t, normals turning from the start plane to the end plane.
  const double length = spec.t_end - spec.t_start;
  const int n_layers = std::max(2, static_cast<int>(std::lround(length / h)));
  double max_perimeter = 0.0;
  Egg mean_egg{0, 0, 0, 0, 2};
  for (const Station& s : env.stations) {
    max_perimeter = std::max(max_perimeter, perimeter(s.egg));
    mean_egg.front += s.egg.front / env.stations.size();
    mean_egg.back += s.egg.back / env.stations.size();
    mean_egg.left += s.egg.left / env.stations.size();
    mean_egg.right += s.egg.right / env.stations.size();
  }
  TubeSpec ts;
  ts.n_theta = circumferential_division(max_perimeter, h);
  const int n = ts.n_theta;
  const double core_cell = spec.core_fraction * max_perimeter / kPi / (n / 4);
  if (!spec.bones.empty()) {
    const double f = spec.core_fraction;
    ts.bone = bone_block(n, std::max(f * mean_egg.front, spec.bone_rx + core_cell),
                         std::max(f * mean_egg.back, spec.bone_rx + core_cell),
                         std::max(f * mean_egg.left, spec.bone_ry + core_cell),
                         std::max(f * mean_egg.right, spec.bone_ry + core_cell), spec.bone_rx, spec.bone_ry);
  }

  auto own = [&](const Vec3& p) { return env.inside(p, 1e-6); };
  auto cast = [&](const Frame& f, const Vec3& d, double from) {
    return cast_ray(f.origin, d, from, 400.0, own, spec.exclusion, spec.clearance);
  };
  for (int k = 0; k <= n_layers; ++k) {
    const double u = double(k) / n_layers;
    const double t = spec.t_start + u * length;
    result.t.push_back(t);
    TubeLevel level;
    level.frame = make_frame(env.p0 + t * env.axis, blend_directions(spec.start.normal, spec.end.normal, u), env.e1);
    const Frame frame = level.frame;
    fit_core(level, ts, [&](const Vec3& d) { return cast(frame, d, 1.0); }, spec.core_fraction, spec.bone_rx,
             spec.bone_ry, core_cell, spec.min_ring);
    ts.levels.push_back(level);
  }
  // Outline along each ray made Lipschitz, never closer than min_ring to the core.
  std::vector<std::vector<double>> outer(n_layers + 1, std::vector<double>(n)), floor = outer;
  for (int k = 0; k <= n_layers; ++k)
    for (int j = 0; j < n; ++j) {
      const TubeLevel& level = ts.levels[k];
      floor[k][j] = (rectangle_node(ts, level, j) - level.frame.origin).norm() + spec.min_ring;
      outer[k][j] = level.outer[j];
    }
  std::vector<double> ds(n_layers, length / n_layers);
  lipschitz_lower(outer, 1.2, ds, 1.0);
  double mean_ring = 0.0;
  for (int k = 0; k <= n_layers; ++k)
    for (int j = 0; j < n; ++j) {
      outer[k][j] = std::max(outer[k][j], floor[k][j]);
      const double ring = outer[k][j] - (floor[k][j] - spec.min_ring);
      result.min_ring_thickness = std::min(result.min_ring_thickness, ring);
      ts.levels[k].outer[j] = outer[k][j];
      mean_ring += ring;
    }
  mean_ring /= double(n_layers + 1) * n;
  const int n_rings = std::max(2, static_cast<int>(std::lround(mean_ring / (1.05 * h))));
  ts.radial = graded_radial(n_rings, spec.radial_ratio);

  // The bone block is left out over the bone's extent.
  double bone_lo = 1e30, bone_hi = -1e30;
  for (const BoneSpan& b : spec.bones) {
    bone_lo = std::min(bone_lo, b.t0);
    bone_hi = std::max(bone_hi, b.t1);
  }
  for (int k = 0; k < n_layers; ++k) {
    const double mid = 0.5 * (result.t[k] + result.t[k + 1]);
    ts.layer_bone.push_back(!spec.bones.empty() && mid >= bone_lo && mid <= bone_hi);
  }
  result.tube = build_tube(mesh, ts);
  const TubeMesh& tube = result.tube;
  emit_cells(mesh, tube, spec.flesh_part, spec.caps, result.n_hex, result.n_tet);

  // Bone shells: the block's walls in every layer of a span and its faces where the bone
  // ends. The first layer of a span that follows another span is left open (the load-cell
  // cut), so that no node belongs to two rigid bodies.
  auto span_of = [&](int k) -> const BoneSpan* {
    if (k < 0 || k >= n_layers || !ts.layer_bone[k]) return nullptr;
    const double mid = 0.5 * (result.t[k] + result.t[k + 1]);
    for (const BoneSpan& b : spec.bones)
      if (mid >= b.t0 && mid <= b.t1) return &b;
    return nullptr;
  };
  std::vector<char> cut(n_layers, 0);
  for (int k = 1; k < n_layers; ++k)
    cut[k] = span_of(k) && span_of(k - 1) && span_of(k - 1)->part != span_of(k)->part;
  auto present = [&](int k) { return span_of(k) && !cut[k]; };
  for (int k = 0; k < n_layers; ++k) {
    if (!present(k)) continue;
    const BoneSpan* span = span_of(k);
    const auto walls = tube.bone_wall(k);
    for (const auto& q : walls) mesh.add_quad(span->part, q);
    result.n_shell += static_cast<int>(walls.size());
    if (!present(k - 1))
      for (const auto& q : tube.bone_face(k, false)) {
        mesh.add_quad(span->part, q);
        ++result.n_shell;
      }
    if (!present(k + 1))
      for (const auto& q : tube.bone_face(k + 1, true)) {
        mesh.add_quad(span->part, q);
        ++result.n_shell;
      }
  }
  return result;
}

}  // namespace hbm::body
