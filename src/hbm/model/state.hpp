#pragma once
// State: everything the time loop changes. A run is a function of (Model, initial
// State). Sized once by make_state(); nothing in the step allocates.
//
// Central-difference timing: at the start of cycle n the State holds x_n, v_{n-1/2},
// the stresses at t_n ... and dt_{n+1/2} (the step about to be taken).

#include <cstdint>
#include <string>
#include <vector>

#include "hbm/contact/contact_state.hpp"
#include "hbm/core/types.hpp"
#include "hbm/model/model.hpp"
#include "hbm/model/structural_state.hpp"

namespace hbm::model {

// Per-block arrays, component-major [component][lane].
struct SolidBlockState {
  std::vector<double> stress;            // [n_points][6][W] Cauchy stress
  std::vector<double> history;           // [n_points][n_history][W]
  std::vector<double> hourglass;         // [3][4][W] accumulated stiffness hourglass forces Q_i,alpha
  std::vector<double> volume;            // [W] current volume
  std::vector<double> dt;                // [W] element stable step (before TSSFAC)
  std::vector<double> added_mass;        // [W] mass added by mass scaling
  std::vector<double> alive;             // [W] 1, or 0 once eroded (lanes keep their place)
  std::vector<double> internal_energy;   // [W] accumulated stress work
  std::vector<double> hourglass_energy;  // [W] accumulated hourglass work
  std::vector<double> deformation;       // [9][W] F of ELFORM 1 for laws that use F (solid_hex8.cpp)
  // Instability found by the kernel in its last call (checked at the stage boundary).
  int bad_lane = -1;
  int bad_kind = 0;  // 1 negative volume, 2 not finite
};

struct BodyState {
  Vec3 x = Vec3::Zero();      // centre of mass
  Vec3 v = Vec3::Zero();      // velocity at the half step
  Mat3 R = Mat3::Identity();  // rotation, principal body frame -> global
  Vec3 L = Vec3::Zero();      // angular momentum about the com, global axes (half step)
  Vec3 omega = Vec3::Zero();  // angular velocity, global axes (half step)
  Vec3 force = Vec3::Zero();  // resultant of the forces on its nodes at t_n
  Vec3 torque = Vec3::Zero(); // about the com
  Vec3 joint_torque = Vec3::Zero();  // torque of the joint stiffnesses (stage 5; internal: no external work)
  Vec3 acceleration = Vec3::Zero();
  Vec3 angular_acceleration = Vec3::Zero();
};

struct WallState {
  double offset = 0.0;        // moving wall: displacement along the normal
  double velocity = 0.0;      // moving wall: velocity along the normal
  Vec3 force = Vec3::Zero();  // force the nodes exert on the wall during the last step
  Vec3 impulse = Vec3::Zero();// accumulated impulse of that force
};

struct Energies {
  double kinetic = 0.0;
  double internal = 0.0;
  double hourglass = 0.0;
  double damping = 0.0;
  double sliding = 0.0;
  double external_work = 0.0;
  double initial_total = 0.0;
  double peak = 0.0;  // largest energy magnitude the run has held (scale of the ratio check)
  double total() const { return kinetic + internal + hourglass + damping + sliding; }
  double ratio() const;  // total / (initial_total + external_work)
};

struct StopReport {
  bool stopped = false;       // an instability or limit ended the run early
  std::string reason;         // one sentence
  std::int64_t element_id = 0;
  std::int64_t part_id = 0;
  std::int64_t node_id = 0;
  double time = 0.0;
  std::int64_t cycle = 0;
};

struct State {
  double time = 0.0;
  std::int64_t cycle = 0;
  double dt = 0.0;         // dt_{n+1/2}: the step from t_n to t_{n+1}
  double dt_previous = 0.0;  // dt_{n-1/2}
  double dt_initial = 0.0;   // first step (DTMIN check)

  std::vector<double> x;             // [3n] coordinates
  std::vector<double> v;             // [3n] velocities at the half step
  std::vector<double> a;             // [3n] accelerations at t_n
  std::vector<double> force;         // [3n] total nodal force at t_n
  std::vector<double> external_force;  // [3n] applied (body) force at t_n
  std::vector<double> mass;          // [n] current nodal mass (model mass + added mass)

  std::vector<SolidBlockState> solid;
  // Rotational degrees of freedom (nodes with Model::node_inertia > 0; empty without any).
  std::vector<double> omega;         // [3n] angular velocity at the half step
  std::vector<double> moment;        // [3n] total nodal moment at t_n
  std::vector<double> inertia;       // [n] current rotational inertia (model + mass scaling)
  StructuralState structural;        // shells, beams, discrete elements, belts (model/structural_state.hpp)
  std::vector<BodyState> bodies;
  std::vector<WallState> walls;
  std::vector<double> motion_velocity;  // [n_motions] integrated velocity of VAD=1 motions
  contact::ContactState contact;        // candidates, touching pairs, resultants (contact/contact_state.hpp)
  std::vector<JointState> joints;                     // [n_joints] (model/joint.hpp)
  std::vector<JointStiffnessState> joint_stiffnesses; // [n_joint_stiffnesses]
  double joint_dt_reference = 0.0;  // time step the joint penalty stiffness is based on (constraints/joints.hpp)

  Energies energy;
  std::vector<double> part_internal;   // [n_parts]
  std::vector<double> part_hourglass;  // [n_parts]
  double added_mass = 0.0;             // total mass added by mass scaling
  StopReport stop;
};

// A State at t = 0 with the initial velocities, stresses zero and dt from the elements.
State make_state(const Model& model);

}  // namespace hbm::model
