#include "hbm/output/section_forces.hpp"

#include <array>
#include <unordered_map>
#include <utility>

#include "hbm/elements/solid_kernel.hpp"
#include "hbm/elements/structural_kernel.hpp"

namespace hbm::output {

namespace {

constexpr std::size_t W = materials::kBlockWidth;

// Copies lane l into every lane of a lane array ([lane], [k][lane], [k][j][lane] or a
// component-major vector [...][lane]), so that a block with n = 1 holds element l alone
// (unused lanes repeat lane 0, as compile fills them).
template <class T>
void broadcast(std::array<T, W>& a, int l) {
  const T value = a[l];
  a.fill(value);
}
template <class T, std::size_t K>
void broadcast(std::array<std::array<T, W>, K>& a, int l) {
  for (auto& row : a) broadcast(row, l);
}
template <class T, std::size_t K, std::size_t J>
void broadcast(std::array<std::array<std::array<T, W>, J>, K>& a, int l) {
  for (auto& row : a) broadcast(row, l);
}
template <class T>
void broadcast(std::vector<T>& v, int l) {
  for (std::size_t k = 0; k + W <= v.size(); k += W) {
    const T value = v[k + l];
    for (std::size_t j = 0; j < W; ++j) v[k + j] = value;
  }
}
template <class T, class... Rest>
void broadcast_all(int l, T& first, Rest&... rest) {
  broadcast(first, l);
  (broadcast(rest, l), ...);
}

// Every lane array of each block kind and its state (model/model.hpp, structural.hpp,
// state.hpp, structural_state.hpp): a field added there must be added here.
model::SolidBlock one(model::SolidBlock b, int l) {
  broadcast_all(l, b.conn, b.volume0, b.root_volume0, b.gradient0);
  b.n = 1;
  return b;
}
model::SolidBlockState one(model::SolidBlockState s, int l) {
  broadcast_all(l, s.stress, s.history, s.hourglass, s.volume, s.dt, s.added_mass, s.alive, s.internal_energy,
                s.hourglass_energy, s.deformation);
  return s;
}
model::ShellBlock one(model::ShellBlock b, int l) {
  broadcast_all(l, b.conn, b.thickness, b.area0);
  b.n = 1;
  return b;
}
model::ShellBlockState one(model::ShellBlockState s, int l) {
  broadcast_all(l, s.stress, s.history, s.hourglass, s.dt, s.added_mass, s.internal_energy, s.hourglass_energy);
  return s;
}
model::BeamBlock one(model::BeamBlock b, int l) {
  broadcast_all(l, b.conn, b.length0, b.axes0, b.offset0, b.end_offset0);
  b.n = 1;
  return b;
}
model::BeamBlockState one(model::BeamBlockState s, int l) {
  broadcast_all(l, s.frame, s.rotation, s.displacement, s.resultant, s.stress, s.strain, s.history, s.dt,
                s.added_mass, s.internal_energy, s.failed, s.end_offset);
  return s;
}
model::DiscreteBlock one(model::DiscreteBlock b, int l) {
  broadcast_all(l, b.conn, b.scale, b.offset, b.length0, b.axis0, b.fixed_axis);
  b.n = 1;
  return b;
}
model::DiscreteBlockState one(model::DiscreteBlockState s, int l) {
  broadcast_all(l, s.length, s.deflection, s.rate, s.force, s.history, s.dt, s.added_mass, s.internal_energy,
                s.failed);
  return s;
}

Vec3 at(const std::vector<double>& a, NodeIndex n) { return Vec3(a[3 * n], a[3 * n + 1], a[3 * n + 2]); }

// Moves the distinct ones of the first `count` nodes to the front (in their order) and
// returns how many there are: duplicated nodes must be taken once.
int unique_nodes(std::array<NodeIndex, 8>& nodes, int count) {
  int u = 0;
  for (int I = 0; I < count; ++I) {
    bool seen = false;
    for (int J = 0; J < u; ++J) seen = seen || nodes[J] == nodes[I];
    if (!seen) nodes[u++] = nodes[I];
  }
  return u;
}

}  // namespace

SectionForces::SectionForces(const model::Model& m)
    : force_(3 * static_cast<std::size_t>(m.n_nodes), 0.0),
      moment_(3 * static_cast<std::size_t>(m.n_nodes), 0.0),
      on_(static_cast<std::size_t>(m.n_nodes), 0) {
  result_.resize(m.structural_output.cross_sections.size());
  // Block and lane of the sections' solids (solid_element_id is in block order; sections
  // name solids by their "as read" index).
  std::unordered_map<std::int64_t, std::pair<int, int>> lane_of;
  for (std::size_t b = 0; b < m.solid_blocks.size(); ++b)
    for (int l = 0; l < m.solid_blocks[b].n; ++l)
      lane_of.emplace(m.solid_element_id[m.solid_blocks[b].element_begin + l], std::pair<int, int>(int(b), l));
  for (const model::CrossSection& cs : m.structural_output.cross_sections) {
    std::vector<std::pair<int, int>> lanes;
    for (std::int32_t e : cs.solids)
      if (auto it = lane_of.find(m.solid_id[e]); it != lane_of.end()) lanes.push_back(it->second);
    solid_lanes_.push_back(std::move(lanes));
  }
}

const std::vector<SectionForce>& SectionForces::compute(const model::Model& m, const model::State& s) {
  const elements::SolidStepInput solid_in{s.x.data(), s.v.data(), s.dt_previous, s.time};
  const elements::StructuralInput in = elements::structural_input(s);
  for (std::size_t k = 0; k < result_.size(); ++k) {
    const model::CrossSection& cs = m.structural_output.cross_sections[k];
    std::vector<char>& on = on_;
    for (NodeIndex n : cs.nodes) on[n] = 1;
    SectionForce r;
    for (NodeIndex n : cs.nodes) r.centre += at(s.x, n) / static_cast<double>(cs.nodes.size());
    if (cs.plane && !cs.nodes.empty()) r.centre -= (r.centre - cs.point).dot(cs.normal) * cs.normal;
    // Takes what the element just added at its nodes on the section, and clears the scratch.
    auto take = [&](const NodeIndex* nodes, int count) {
      for (int I = 0; I < count; ++I) {
        const NodeIndex n = nodes[I];
        if (on[n]) {
          const Vec3 f = at(force_, n), mo = at(moment_, n);
          r.force += f;
          r.moment += (at(s.x, n) - r.centre).cross(f) + mo;
        }
        for (int c = 0; c < 3; ++c) force_[3 * n + c] = moment_[3 * n + c] = 0.0;
      }
    };
    // Runs the kernel on lane l of a block alone (a one-lane copy of the block and of its
    // state) and takes what it adds at the element's first `corners` nodes, each once
    // (degenerate hexahedra and triangles repeat nodes).
    auto take_lane = [&](const auto& block, const auto& state, int l, int corners, auto&& kernel) {
      const auto copy = one(block, l);
      auto copy_state = one(state, l);
      kernel(copy, copy_state);
      std::array<NodeIndex, 8> nodes{};
      for (int I = 0; I < corners; ++I) nodes[I] = block.conn[I][l];
      take(nodes.data(), unique_nodes(nodes, corners));
    };
    for (const auto& [b, l] : solid_lanes_[k])
      take_lane(m.solid_blocks[b], s.solid[b], l, 8, [&](const auto& block, auto& state) {
        elements::solid_block_forces(m, block, state, solid_in, force_.data());
      });
    // Shells, beams and discrete elements in blocks (rigid ones, block -1, carry no force).
    auto take_structural = [&](const std::vector<std::int32_t>& section_elements, const auto& elements,
                               const auto& states, int corners, auto&& kernel) {
      for (std::int32_t e : section_elements) {
        const int b = elements.block_of[e], l = elements.lane_of[e];
        if (b >= 0) take_lane(elements.blocks[b], states[b], l, corners, kernel);
      }
    };
    double* moment = moment_.data();
    take_structural(cs.shells, m.shells, s.structural.shells, 4, [&](const auto& block, auto& state) {
      elements::shell_block_forces(m, block, state, in, force_.data(), moment);
    });
    take_structural(cs.beams, m.beams, s.structural.beams, 2, [&](const auto& block, auto& state) {
      elements::beam_block_forces(m, block, state, in, force_.data(), moment);
    });
    take_structural(cs.discretes, m.discretes, s.structural.discretes, 2, [&](const auto& block, auto& state) {
      elements::discrete_block_forces(m, block, state, in, force_.data(), moment);
    });
    // Belt elements: tension T pulls each end towards the other.
    for (std::int32_t e : cs.belts) {
      const model::BeltElement& belt = m.belts.elements[e];
      const double tension = s.structural.belts.force[e];
      const Vec3 d = at(s.x, belt.n2) - at(s.x, belt.n1);
      if (d.norm() == 0.0) continue;
      const Vec3 u = d / d.norm();
      for (int c = 0; c < 3; ++c) {
        force_[3 * belt.n1 + c] += tension * u[c];
        force_[3 * belt.n2 + c] -= tension * u[c];
      }
      std::array<NodeIndex, 8> nodes{belt.n1, belt.n2};
      take(nodes.data(), unique_nodes(nodes, 2));
    }
    for (NodeIndex n : cs.nodes) on[n] = 0;
    result_[k] = r;
  }
  return result_;
}

}  // namespace hbm::output
