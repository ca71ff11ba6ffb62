// Stage 8: energy balance and the checks that stop a run.
//   kinetic  = sum 1/2 m v^2 over free nodes (half-step velocities) + rigid bodies
//              1/2 M v^2 + 1/2 omega . L
//   internal = stress work of the elements; hourglass = work of hourglass forces
//   ratio    = (kinetic + internal + hourglass + damping + sliding) / (initial + external work)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hbm/core/parallel.hpp"
#include "hbm/solver/solver.hpp"

namespace hbm::solver {

void update_energies(const model::Model& m, model::State& s, Workspace& w) {
  double kinetic = deterministic_sum(m.n_nodes, w.sum_scratch, [&](int i) {
    if (m.node_body[i] != kNone) return 0.0;
    const double* v = &s.v[3 * static_cast<std::size_t>(i)];
    return 0.5 * s.mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  });
  // Rotational kinetic energy of the free nodes with rotational inertia (shells, beams).
  for (const NodeIndex i : m.rotational_nodes) {
    const double* w = &s.omega[3 * static_cast<std::size_t>(i)];
    kinetic += 0.5 * s.inertia[i] * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const model::BodyState& bs = s.bodies[b];
    kinetic += 0.5 * m.bodies[b].mass * bs.v.squaredNorm() + 0.5 * bs.omega.dot(bs.L);
  }
  s.energy.kinetic = kinetic;
}

// An energy blow-up is made by elements: a passive element's internal energy (stored plus
// dissipated work) cannot fall below zero, so the solid element with the most negative one
// is where to look (the Kroell hub run on the M50 flesh: -43 J in one flesh part before the
// total blew up, while the created kinetic energy hid it from the ratio). Names it in the
// stop, with its part, when there is one.
void name_energy_source(const model::Model& m, model::State& s) {
  double least = 0.0;
  std::int64_t element = 0, part = 0;
  for (std::size_t b = 0; b < m.solid_blocks.size(); ++b) {
    const model::SolidBlock& block = m.solid_blocks[b];
    const std::vector<double>& e = s.solid[b].internal_energy;
    for (int l = 0; l < block.n; ++l)
      if (e[static_cast<std::size_t>(l)] < least) {
        least = e[static_cast<std::size_t>(l)];
        element = m.solid_element_id[static_cast<std::size_t>(block.element_begin + l)];
        part = m.parts[block.part].id.value;
      }
  }
  if (element == 0) return;
  s.stop.reason += fmt::format(" (most negative element energy: solid element {}, part {}, {:.4g})", element, part,
                               least);
  s.stop.element_id = element;
  s.stop.part_id = part;
}

bool check_limits(const model::Model& m, model::State& s) {
  const model::Controls& ctl = m.controls;
  const double total = s.energy.total();
  if (!std::isfinite(total) || !std::isfinite(s.energy.external_work)) {
    // Name the first node whose velocity is not finite.
    std::int64_t node = 0;
    for (int i = 0; i < m.n_nodes && node == 0; ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(s.v[3 * i + k])) node = m.node_id[i];
    s.stop = {true, node ? fmt::format("velocity of node {} is not finite", node) : "energy is not finite", 0, 0,
              node, s.time, s.cycle};
    return false;
  }
  const double ratio = s.energy.ratio();
  const double reference = std::fabs(s.energy.initial_total + s.energy.external_work);
  const model::Energies& e = s.energy;
  s.energy.peak = std::max({e.peak, std::fabs(e.kinetic) + std::fabs(e.internal) + std::fabs(e.hourglass) +
                                        std::fabs(e.damping) + std::fabs(e.sliding),
                            std::fabs(e.initial_total), reference});
  // The ratio means something only once energy has entered the model, and only while
  // the balance error is a real part of the energy the run has held: when the reference
  // passes near zero (the work done cancels the initial energy) or a model holds almost
  // nothing, the ratio is rounding over rounding.
  const bool meaningful = reference > 1e-12 * (std::fabs(total) + 1e-300) &&
                          std::fabs(total - reference) > 1e-3 * s.energy.peak;
  if (meaningful && s.cycle > 10) {
    // ENDENG is a percentage change of the energy ratio.
    if (ctl.end_energy > 0.0 && 100.0 * std::fabs(ratio - 1.0) > ctl.end_energy) {
      s.stop = {true, fmt::format("energy ratio {:.4f} changed by more than ENDENG={}%", ratio, ctl.end_energy), 0, 0,
                0, s.time, s.cycle};
      name_energy_source(m, s);
      return false;
    }
    if (ctl.end_energy <= 0.0 && (ratio > ctl.energy_ratio_limit || ratio < 1.0 / ctl.energy_ratio_limit)) {
      s.stop = {true, fmt::format("energy ratio {:.4g} is outside [{}, {}]: the run is unstable", ratio,
                                  1.0 / ctl.energy_ratio_limit, ctl.energy_ratio_limit),
                0, 0, 0, s.time, s.cycle};
      name_energy_source(m, s);
      return false;
    }
  }
  if (ctl.dt_min_factor > 0.0 && s.dt < ctl.dt_min_factor * s.dt_initial) {
    s.stop = {true, fmt::format("time step {:.4g} fell below DTMIN x initial step", s.dt), 0, 0, 0, s.time, s.cycle};
    return false;
  }
  if (ctl.end_mass > 0.0) {
    const double physical = m.total_mass();
    if (physical > 0.0 && 100.0 * s.added_mass / physical > ctl.end_mass) {
      s.stop = {true, fmt::format("added mass {:.4g}% exceeds ENDMAS={}", 100.0 * s.added_mass / physical, ctl.end_mass),
                0, 0, 0, s.time, s.cycle};
      return false;
    }
  }
  return true;
}

}  // namespace hbm::solver
