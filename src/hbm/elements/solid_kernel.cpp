#include "hbm/elements/solid_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "hbm/elements/solid_common.hpp"
#include "hbm/elements/solid_kernels.hpp"

namespace hbm::elements {

SolidStepResult solid_block_forces(const model::Model& model, const model::SolidBlock& block,
                                   model::SolidBlockState& state, const SolidStepInput& input, double* node_force) {
  switch (block.formulation) {
    case model::SolidFormulation::HexOnePoint: return hex8_one_point(model, block, state, input, node_force);
    case model::SolidFormulation::HexSelectiveReduced:
      return hex8_selective_reduced(model, block, state, input, node_force);
    case model::SolidFormulation::TetOnePoint: return tet4_one_point(model, block, state, input, node_force);
  }
  return {};
}

SolidStepResult finish_solid_block(const model::SolidBlock& block, model::SolidBlockState& st, int n,
                                   const double* F, int n_nodes, const double* energy, const double* hg_energy,
                                   double* node_force, const double* inverted) {
  SolidStepResult result;
  const double* alive = st.alive.data();
  double* internal = st.internal_energy.data();
  double* hourglass = st.hourglass_energy.data();
  const double* volume = st.volume.data();
  const double* step = st.dt.data();
  // Energies and the smallest step over the live lanes (branch-free, so it vectorises).
  double sum_internal = 0.0, sum_hourglass = 0.0, dt_min = 1e300;
  bool trouble = false;
#pragma omp simd reduction(+ : sum_internal, sum_hourglass) reduction(min : dt_min) reduction(|| : trouble)
  for (int l = 0; l < W; ++l) {
    const double live = l < n ? alive[l] : 0.0;
    internal[l] += live * energy[l];
    hourglass[l] += live * hg_energy[l];
    sum_internal += live * energy[l];
    sum_hourglass += live * hg_energy[l];
    dt_min = std::min(dt_min, live != 0.0 ? step[l] : 1e300);
    trouble = trouble || (live != 0.0 && !(volume[l] > 0.0 && std::isfinite(energy[l])));
  }
  result.internal_energy_increment = sum_internal;
  result.hourglass_energy_increment = sum_hourglass;
  result.dt_min = dt_min;
  for (int l = 0; l < n && result.dt_min_lane < 0; ++l)
    if (alive[l] != 0.0 && step[l] == dt_min) result.dt_min_lane = l;
  // The first bad lane, only when there is one.
  st.bad_lane = -1;
  st.bad_kind = 0;
  if (inverted)
    for (int l = 0; l < n; ++l) trouble = trouble || (alive[l] != 0.0 && inverted[l] != 0.0);
  if (trouble)
    for (int l = 0; l < n; ++l) {
      const bool flipped = inverted && inverted[l] != 0.0;
      if (alive[l] == 0.0 || (volume[l] > 0.0 && std::isfinite(energy[l]) && !flipped)) continue;
      st.bad_lane = l;
      st.bad_kind = flipped || (std::isfinite(volume[l]) && volume[l] <= 0.0) ? 1 : 2;
      break;
    }
  // Scatter-add, lane by lane and corner by corner: a fixed order for every node.
  for (int l = 0; l < n; ++l) {
    if (alive[l] == 0.0) continue;
    for (int I = 0; I < n_nodes; ++I) {
      double* out = node_force + 3 * static_cast<std::size_t>(block.conn[I][l]);
      out[0] += F[(0 * n_nodes + I) * W + l];
      out[1] += F[(1 * n_nodes + I) * W + l];
      out[2] += F[(2 * n_nodes + I) * W + l];
    }
  }
  return result;
}

void update_material(const model::Material& material, const materials::BlockStrain& strain,
                     materials::BlockStress& stress, materials::BlockHistory& history) {
  namespace mt = materials;
  const model::MaterialParams& p = material.params;
  switch (material.law) {
    case model::MaterialLaw::Elastic:
      materials::elastic_update(std::get<materials::ElasticParams>(material.params), strain, stress, history);
      return;
    case model::MaterialLaw::Viscoelastic:
      return mt::viscoelastic_update(std::get<mt::ViscoelasticParams>(p), strain, stress, history);
    case model::MaterialLaw::Null: return mt::null_update(std::get<mt::NullParams>(p), strain, stress, history);
    case model::MaterialLaw::PiecewiseLinearPlasticity:
      return mt::piecewise_linear_plasticity_update(std::get<mt::PiecewiseLinearPlasticityParams>(p), strain, stress,
                                                    history);
    case model::MaterialLaw::LowDensityFoam:
      return mt::low_density_foam_update(std::get<mt::LowDensityFoamParams>(p), strain, stress, history);
    case model::MaterialLaw::OgdenRubber:
      return mt::ogden_rubber_update(std::get<mt::OgdenRubberParams>(p), strain, stress, history);
    case model::MaterialLaw::FuChangFoam:
      return mt::fu_chang_foam_update(std::get<mt::FuChangFoamParams>(p), strain, stress, history);
    case model::MaterialLaw::SimplifiedRubber:
      return mt::simplified_rubber_update(std::get<mt::SimplifiedRubberParams>(p), strain, stress, history);
    case model::MaterialLaw::Rigid: return;        // rigid parts have no element forces
    case model::MaterialLaw::Unsupported: return;  // compile refuses to run these
  }
}

}  // namespace hbm::elements
