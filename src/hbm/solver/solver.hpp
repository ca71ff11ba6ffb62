#pragma once
// One explicit central-difference cycle, as a short list of stages (docs/time_loop.md):
//   1. time functions and activation (curves are evaluated where used)
//   2. external loads: body forces
//   3. element internal forces, block by block, gathered to the nodes
//   4. contact forces: interior, penalty interfaces, ties (contact/contact_stage.hpp)
//   5. joints and joint stiffnesses (discrete elements: a later issue)
//   6. accelerations; rigid bodies; nodal constraints and prescribed motion; rigid walls
//   7. central-difference velocity and position update
//   8. energy balance and instability checks
//   9. next time step (TSSFAC, DT2MS mass scaling, LCTM)
// History and field output are written by the run loop (run.hpp) between cycles.

#include <vector>

#include "hbm/elements/solid_kernel.hpp"
#include "hbm/elements/structural_kernel.hpp"
#include "hbm/model/model.hpp"
#include "hbm/model/state.hpp"

namespace hbm::solver {

// Scratch the stages share; sized once by make_workspace, never resized in a step.
struct Workspace {
  std::vector<elements::SolidStepResult> block_result;  // [n_blocks]
  std::vector<double> v_old;                            // [3n] v_{n-1/2}
  std::vector<std::uint8_t> node_fixed;                 // [n] active SPC mask (bits 0-2)
  std::vector<double> sum_scratch;                      // deterministic sums
  std::vector<double> node_work;                        // [n] per-node work of the cycle
  double dt_element_min = 0.0;                          // smallest element step (before TSSFAC)
  std::int64_t dt_element_id = 0;                       // element that sets it
  bool any_element = false;
  double dt_rigid = 1e300;                              // step of the rigid elements (no deformable ones)
  std::vector<elements::StructuralResult> structural_result;  // [shell + beam + discrete blocks]
};

Workspace make_workspace(const model::Model& model);

// Stage 0: the initial energy and the first time step. Call once before the first step.
void initialize(const model::Model& model, model::State& state, Workspace& work);

// One cycle: t_n -> t_{n+1}. Returns false when the run must stop (state.stop says why).
bool step(const model::Model& model, model::State& state, Workspace& work);

// The stages (each in its own file).
void apply_body_loads(const model::Model& model, model::State& state);
void apply_rigid_body_loads(const model::Model& model, model::State& state);  // rigid_body_loads.cpp
void apply_joints(const model::Model& model, model::State& state);           // joints.cpp
bool compute_element_forces(const model::Model& model, model::State& state, Workspace& work);
// Shells, beams, discrete elements and seat belts (structural_forces.cpp): forces and
// moments onto the nodes, their energies and steps folded into work.dt_element_min.
bool compute_structural_forces(const model::Model& model, model::State& state, Workspace& work);
// Rotational DOF: omega_{n+1/2} = omega_{n-1/2} + dt_avg M_n / I, rotational SPC
// (rotational_update.cpp); returns the reaction work.
double update_rotations(const model::Model& model, model::State& state, double dt_average);
// Mass scaling of shells, beams and discrete elements (added to state.mass and
// state.inertia); returns the mass added (time_step_structural.cpp).
double scale_structural_mass(const model::Model& model, model::State& state, double target, bool all);
// Stable step of rigid shells and beams when the model has no deformable element.
double rigid_structural_step(const model::Model& model);
double rigid_element_step(const model::Model& model);
double next_time_step(const model::Model& model, model::State& state, Workspace& work);
void update_nodes(const model::Model& model, model::State& state, Workspace& work, double dt_average);
void update_energies(const model::Model& model, model::State& state, Workspace& work);
bool check_limits(const model::Model& model, model::State& state);
// Adds to an energy stop the solid element with the most negative internal energy (a
// passive element cannot go below zero: the energy came from there), if there is one.
void name_energy_source(const model::Model& model, model::State& state);

}  // namespace hbm::solver
