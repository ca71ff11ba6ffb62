#pragma once
// The formulation kernels behind solid_block_forces (internal to elements/).

#include "hbm/elements/solid_kernel.hpp"

namespace hbm::elements {

SolidStepResult hex8_one_point(const model::Model& model, const model::SolidBlock& block,
                               model::SolidBlockState& state, const SolidStepInput& input, double* node_force);
SolidStepResult hex8_selective_reduced(const model::Model& model, const model::SolidBlock& block,
                                       model::SolidBlockState& state, const SolidStepInput& input,
                                       double* node_force);
SolidStepResult tet4_one_point(const model::Model& model, const model::SolidBlock& block,
                               model::SolidBlockState& state, const SolidStepInput& input, double* node_force);

inline double block_volume0(const model::SolidBlock& block, int lane) { return block.volume0[lane]; }

// Common tail of every kernel: instability flags, energies, smallest step and the
// scatter-add of F[3][n_nodes][W] into the nodal forces (lanes past n and eroded lanes
// contribute nothing). inverted[l] != 0 (optional): the lane's deformation inverted this
// step, reported like a negative volume.
SolidStepResult finish_solid_block(const model::SolidBlock& block, model::SolidBlockState& state, int n,
                                   const double* F, int n_nodes, const double* energy, const double* hg_energy,
                                   double* node_force, const double* inverted = nullptr);

}  // namespace hbm::elements
