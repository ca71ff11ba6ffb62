#include "hbm/model/state.hpp"

#include <algorithm>
#include <cmath>

namespace hbm::model {

double Energies::ratio() const {
  const double reference = initial_total + external_work;
  return std::fabs(reference) > 0.0 ? total() / reference : 1.0;
}

State make_state(const Model& m) {
  State s;
  const std::size_t n3 = 3 * static_cast<std::size_t>(m.n_nodes);
  s.x = m.node_x0;
  s.v = m.node_v0;
  s.a.assign(n3, 0.0);
  s.force.assign(n3, 0.0);
  s.external_force.assign(n3, 0.0);
  s.mass = m.node_mass;
  constexpr std::size_t W = kBlockWidth;
  s.solid.resize(m.solid_blocks.size());
  for (std::size_t b = 0; b < m.solid_blocks.size(); ++b) {
    const SolidBlock& block = m.solid_blocks[b];
    SolidBlockState& st = s.solid[b];
    const std::size_t points = static_cast<std::size_t>(block.n_points);
    st.stress.assign(points * 6 * W, 0.0);
    st.history.assign(points * static_cast<std::size_t>(m.materials[block.material].n_history) * W, 0.0);
    st.hourglass.assign(12 * W, 0.0);
    st.volume.assign(block.volume0.begin(), block.volume0.end());
    st.dt.assign(W, 0.0);
    st.added_mass.assign(W, 0.0);
    st.alive.assign(W, 1.0);
    st.internal_energy.assign(W, 0.0);
    st.hourglass_energy.assign(W, 0.0);
    if (block.formulation == SolidFormulation::HexOnePoint && m.materials[block.material].uses_deformation_gradient) {
      st.deformation.assign(9 * W, 0.0);  // F = I
      for (std::size_t c : {0, 4, 8}) std::fill_n(st.deformation.begin() + c * W, W, 1.0);
    }
  }
  s.bodies.resize(m.bodies.size());
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const RigidBody& body = m.bodies[b];
    BodyState& bs = s.bodies[b];
    bs.x = body.com0;
    bs.v = body.v0;
    bs.R = body.axes0;
    bs.omega = body.omega0;
    bs.L = body.axes0 * body.principal.asDiagonal() * body.axes0.transpose() * body.omega0;
    // Body nodes start with the rigid velocity field.
    for (int i = 0; i < body.node_count; ++i) {
      const NodeIndex n = m.body_node[body.node_begin + i];
      const Vec3 r(m.node_x0[3 * n] - body.com0.x(), m.node_x0[3 * n + 1] - body.com0.y(),
                   m.node_x0[3 * n + 2] - body.com0.z());
      const Vec3 v = body.v0 + body.omega0.cross(r);
      for (int k = 0; k < 3; ++k) s.v[3 * n + k] = v[k];
    }
  }
  s.walls.resize(m.walls.size());
  for (std::size_t w = 0; w < m.walls.size(); ++w) s.walls[w].velocity = m.walls[w].moving ? m.walls[w].v0 : 0.0;
  s.motion_velocity.assign(m.motions.size(), 0.0);
  s.contact = contact::make_contact_state(m.contact);
  s.joints.resize(m.joints.size());
  s.joint_stiffnesses.resize(m.joint_stiffnesses.size());
  if (!m.node_inertia.empty()) {
    s.omega.assign(n3, 0.0);
    s.moment.assign(n3, 0.0);
    s.inertia = m.node_inertia;
  }
  s.structural = make_structural_state(m);
  s.part_internal.assign(m.parts.size(), 0.0);
  s.part_hourglass.assign(m.parts.size(), 0.0);
  return s;
}

}  // namespace hbm::model
