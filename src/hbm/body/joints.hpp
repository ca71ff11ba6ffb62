#pragma once
// Joints and 1-D elements of the occupant model.
//
//   limbs: revolute wrists, elbows, knees, ankles; spherical gleno-humeral joints and hips;
//          passive moment-angle stiffness at knees and ankles (Riener and Edrich 1999);
//   neck:  C0/C1 ... C6/C7 at the centres of rotation, each with three translational and
//          three rotational springs and dampers (*ELEMENT_DISCRETE); a spherical C7/T1 joint
//          with stiffness, the neck's positioning joint; muscles from the scapulae to C3/C7;
//   spine: spherical thoracic joints T1/T2 ... T12/L1 with generalised stiffness; lumbar
//          discs L1/L2 ... L5/S1 as 6-DOF discrete beams;
//   ribs:  spherical costovertebral joints; acromio-clavicular joints;
//   load cells: a stiff zero-length discrete beam across the femur and tibia cuts.

#include <functional>
#include <utility>
#include <vector>

#include "hbm/body/body_model.hpp"
#include "hbm/body/bones.hpp"
#include "hbm/body/limbs.hpp"
#include "hbm/body/ribcage.hpp"
#include "hbm/body/trunk_geometry.hpp"

namespace hbm::body {

void build_joints(BodyModel& model, const Skeleton& s, const TrunkGeometry& trunk, const LimbSet& limbs,
                  const RibCage& cage, const Bones& bones);

// Riener and Edrich (1999) passive moments (N m = kN mm), angles in degrees: knee flexion,
// ankle plantarflexion, hip flexion positive (joints.md section 2).
double riener_knee(double ankle, double knee, double hip);
double riener_ankle(double ankle, double knee);

// The moment-angle curve of *CONSTRAINED_JOINT_STIFFNESS_GENERALIZED for a passive joint law
// `moment(anatomical angle, deg)` (N m, positive in the angle's sense) of a joint that starts
// at `initial_deg`. LS-DYNA (and hbm, constraints/joint_stiffness.hpp) measure the angle from
// the initial configuration and the curve gives the resisting moment, so the curve is
//   M_curve(d) = -(moment(initial + d) - moment(initial)),  d in rad,
// sampled at the anatomical angles of the 5-degree grid in [lo, hi] and at d = 0 exactly.
// The seated posture is the model's reference configuration: the deck starts at rest, so it
// carries no passive moment there (the constant moment(initial) stands for the muscle tone
// and seat support that hold a sitting person still); away from it the curve follows the
// published relation's change with the anatomical angle (docs/body_model.md).
std::vector<std::pair<double, double>> passive_moment_curve(double initial_deg, double lo_deg, double hi_deg,
                                                            const std::function<double(double)>& moment);

}  // namespace hbm::body
