// Joints and 1-D elements. Sources (../shared/reference/joints.md):
//   1  joint types and axes (VIVA+ landmarks, C);
//   2  Riener and Edrich 1999 passive moments, S; seated neighbour angles frozen (C);
//   3  ranges of motion, 38 CFR 4.71a plates (S; spine rows U);
//   4  Panjabi et al. 2001 cervical rotations at 1 N m per level (S, [SAFER] data); the
//      C7/T1 joint uses the C6-C7 row (adjacent level, E); translational neck stiffness and
//      all damping values are estimates (E);
//   5  VIVA+ thoracic (T1/T2 ... T12/L1) rotation curves and L1/L2 6-DOF curves, S;
//      the L1/L2 set is used for every lumbar level (E).
#include "hbm/body/joints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "hbm/body/anthropometry.hpp"

namespace hbm::body {

double riener_knee(double a, double k, double h) {
  return std::exp(1.800 - 0.0460 * a - 0.0352 * k + 0.0217 * h) - std::exp(-3.971 - 0.0004 * a + 0.0495 * k - 0.0128 * h) -
         4.820 + std::exp(2.220 - 0.150 * k);
}

double riener_ankle(double a, double k) {
  return std::exp(2.1016 - 0.0843 * a - 0.0176 * k) - std::exp(-7.9763 + 0.1949 * a + 0.0008 * k) - 1.792;
}

std::vector<std::pair<double, double>> passive_moment_curve(double initial_deg, double lo_deg, double hi_deg,
                                                            const std::function<double(double)>& moment) {
  // Anatomical angles: the 5-degree grid of the source tables within [lo, hi] and the
  // initial angle itself, so that the linear interpolation is exact (zero) there.
  std::vector<double> angles{initial_deg};
  for (double a = 5.0 * std::ceil(lo_deg / 5.0); a <= hi_deg + 1e-9; a += 5.0)
    if (std::abs(a - initial_deg) > 1e-6) angles.push_back(a);
  std::sort(angles.begin(), angles.end());
  const double m0 = moment(initial_deg);
  std::vector<std::pair<double, double>> curve;
  for (double a : angles) curve.push_back({deg(a - initial_deg), -(moment(a) - m0)});
  return curve;
}

namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

// Local frame: x the given axis, y the reference made perpendicular, z = x cross y.
Mat3 frame_from(const Vec3& x, const Vec3& reference) {
  Mat3 m;
  m.col(0) = x.normalized();
  m.col(1) = perpendicular(reference, m.col(0));
  m.col(2) = m.col(0).cross(m.col(1));
  return m;
}

struct Panjabi {
  const char* level;
  double flexion, extension, lateral_pos, lateral_neg, axial_pos, axial_neg;  // deg at 1 N m
};
const Panjabi kPanjabi[7] = {{"C0-C1", 6.9, 19.8, 3.3, 5.9, 5.6, 4.2}, {"C1-C2", 12.2, 12.1, 3.3, 3.1, 22.1, 32.7},
                             {"C2-C3", 3.1, 2.7, 3.7, 5.8, 1.9, 1.5},  {"C3-C4", 4.4, 3.1, 4.2, 5.2, 2.9, 2.1},
                             {"C4-C5", 5.5, 5.2, 4.2, 5.2, 3.4, 3.3},  {"C5-C6", 5.1, 4.5, 2.8, 3.8, 2.8, 2.5},
                             {"C6-C7", 3.6, 3.4, 2.4, 3.0, 1.3, 1.5}};

// Moment (kN mm) - rotation (rad) through (-neg deg, -1 N m), 0, (+pos deg, +1 N m), carried on
// linearly to four times the angle.
std::vector<std::pair<double, double>> bilinear_moment(double neg_deg, double pos_deg) {
  const double n = deg(neg_deg), p = deg(pos_deg);
  return {{-4.0 * n, -4.0}, {-n, -1.0}, {0.0, 0.0}, {p, 1.0}, {4.0 * p, 4.0}};
}

// Passive stiffness of a knee or an ankle about its flexion axis (local x): the moment
// curve, 0.5 N m s/rad damping (E) and stops at `stop_neg`, `stop_pos` (deg from the
// initial angle) of stiffness 100.
JointStiffness flexion_stiffness(std::vector<std::pair<double, double>> moment, double stop_neg, double stop_pos,
                                 std::string source) {
  JointStiffness st;
  st.moment[0] = std::move(moment);
  st.damping[0] = 500.0;
  st.stop_neg[0] = stop_neg;
  st.stop_pos[0] = stop_pos;
  st.stop_stiffness = 100.0;
  st.source = std::move(source);
  return st;
}

}  // namespace

void build_joints(BodyModel& model, const Skeleton& s, const TrunkGeometry& trunk, const LimbSet& limbs,
                  const RibCage& cage, const Bones& bones) {
  // Adds the joint and its nodes on the two bodies: a revolute joint turns about its
  // frame's x axis, through node pairs 15 mm either side of the centre.
  auto add_joint = [&](Joint j) {
    if (j.type == JointType::Revolute) {
      const Vec3 a = j.frame.col(0);
      j.nodes[0] = model.body_node(j.parent, j.centre - 15.0 * a);
      j.nodes[1] = model.body_node(j.child, j.centre - 15.0 * a);
      j.nodes[2] = model.body_node(j.parent, j.centre + 15.0 * a);
      j.nodes[3] = model.body_node(j.child, j.centre + 15.0 * a);
    } else {
      j.nodes[0] = model.body_node(j.parent, j.centre);
      j.nodes[1] = model.body_node(j.child, j.centre);
    }
    if (j.has_stiffness || j.positioning) {
      const std::string bodies[2] = {j.parent, j.child};
      for (int b = 0; b < 2; ++b) {
        j.frame_nodes[b][0] = model.body_node(bodies[b], j.centre);
        j.frame_nodes[b][1] = model.body_node(bodies[b], j.centre + 20.0 * j.frame.col(0));
        j.frame_nodes[b][2] = model.body_node(bodies[b], j.centre + 20.0 * j.frame.col(1));
      }
    }
    model.joints.push_back(std::move(j));
  };

  // Seated posture angles (C from the landmarks).
  const Vec3 torso_line = s.c7t1 - s.h_point;
  for (int side = 0; side < 2; ++side) {
    const std::string sn = side_name(side);
    auto of_side = [&](const char* body) { return fmt::format("{}_{}", body, sn); };
    const Vec3 thigh = s.knee[side] - s.hip[side], shank = s.ankle[side] - s.knee[side];
    const Vec3 arm = s.elbow[side] - s.gh[side], fore = s.wrist[side] - s.elbow[side];
    const double knee_flexion = angle_deg(thigh, shank);
    const double hip_flexion = 180.0 - angle_deg(torso_line, thigh);
    const double elbow_flexion = angle_deg(arm, fore);
    const double shoulder_flexion = angle_deg(-torso_line, arm);
    const Vec3 up = Vec3::UnitZ();
    // Flexion axes (+y: positive rotation about it is knee flexion and ankle plantarflexion
    // for both sides; -y for the elbow and the hip).
    const Vec3 plus_y = Vec3::UnitY();
    const Vec3 knee_axis = s.knee_axis[side].dot(plus_y) > 0 ? s.knee_axis[side] : Vec3(-s.knee_axis[side]);
    const Vec3 ankle_axis = s.ankle_axis[side].dot(plus_y) > 0 ? s.ankle_axis[side] : Vec3(-s.ankle_axis[side]);
    const Vec3 elbow_axis = s.elbow_axis[side].dot(plus_y) < 0 ? s.elbow_axis[side] : Vec3(-s.elbow_axis[side]);
    const Vec3 wrist_axis = s.wrist_axis[side].dot(plus_y) < 0 ? s.wrist_axis[side] : Vec3(-s.wrist_axis[side]);

    // The limb joints of the positioning tree, proximal to distal: the range of motion (deg
    // from anatomical neutral) and the seated posture about the local axes.
    const Joint limb_joints[] = {
        {.name = of_side("shoulder"),
         .anatomical = sn + " gleno-humeral",
         .parent = of_side("scapula"),
         .child = of_side("humerus"),
         .centre = s.gh[side],
         .frame = frame_from(-plus_y, up),
         .positioning = true,
         .rom_min = {-60, -180, -90},
         .rom_max = {180, 0, 90},
         .posture = {shoulder_flexion, 0, 0},
         .axis_names = {"flexion(+)/extension", "abduction/adduction", "internal/external rotation"},
         .rom_source = "S: 38 CFR 4.71a plate I (extension U)"},
        {.name = of_side("elbow"),
         .anatomical = sn + " humero-ulnar",
         .type = JointType::Revolute,
         .parent = of_side("humerus"),
         .child = of_side("radius_ulna"),
         .centre = s.elbow[side],
         .frame = frame_from(elbow_axis, arm),
         .positioning = true,
         .rom_max = {145, 0, 0},
         .posture = {elbow_flexion, 0, 0},
         .axis_names = {"flexion(+)", "", ""},
         .rom_source = "S: 38 CFR 4.71a plate I"},
        {.name = of_side("wrist"),
         .anatomical = sn + " radio-carpal",
         .type = JointType::Revolute,
         .parent = of_side("radius_ulna"),
         .child = of_side("hand"),
         .centre = s.wrist[side],
         .frame = frame_from(wrist_axis, fore),
         .positioning = true,
         .rom_min = {-70, 0, 0},
         .rom_max = {80, 0, 0},
         .axis_names = {"palmar flexion(+)/dorsiflexion", "", ""},
         .rom_source = "S: 38 CFR 4.71a plate I"},
        {.name = of_side("hip"),
         .anatomical = sn + " acetabulo-femoral",
         .parent = "pelvis",
         .child = fmt::format("femur_{}_proximal", sn),
         .centre = s.hip[side],
         .frame = frame_from(-plus_y, up),
         .positioning = true,
         .rom_min = {-30, -25, -40},
         .rom_max = {125, 45, 60},
         .posture = {hip_flexion, 0, 0},
         .axis_names = {"flexion(+)/extension", "abduction/adduction", "external/internal rotation"},
         .rom_source = "S: 38 CFR 4.71a plate II"},
        // Knee: Riener-Edrich with the ankle neutral and the hip at its seated flexion.
        {.name = of_side("knee"),
         .anatomical = sn + " tibio-femoral",
         .type = JointType::Revolute,
         .parent = fmt::format("femur_{}_distal", sn),
         .child = fmt::format("tibia_{}_proximal", sn),
         .centre = s.knee[side],
         .frame = frame_from(knee_axis, thigh),
         .positioning = true,
         .has_stiffness = true,
         .stiffness = flexion_stiffness(
             passive_moment_curve(knee_flexion, 0.0, 140.0, [&](double k) { return riener_knee(0.0, k, hip_flexion); }),
             -knee_flexion, 140.0 - knee_flexion,
             fmt::format("S: Riener & Edrich 1999 knee law at hip {:.1f} deg, ankle 0 (C); stops 38 CFR (S)",
                         hip_flexion)),
         .rom_max = {140, 0, 0},
         .posture = {knee_flexion, 0, 0},
         .axis_names = {"flexion(+)", "", ""},
         .rom_source = "S: 38 CFR 4.71a plate II"},
        // Ankle: Riener-Edrich with the knee at its seated flexion. The foot is built at a
        // neutral ankle (skeleton.cpp: sole perpendicular to the shank).
        {.name = of_side("ankle"),
         .anatomical = sn + " talo-crural",
         .type = JointType::Revolute,
         .parent = fmt::format("tibia_{}_distal", sn),
         .child = of_side("foot"),
         .centre = s.ankle[side],
         .frame = frame_from(ankle_axis, shank),
         .positioning = true,
         .has_stiffness = true,
         .stiffness = flexion_stiffness(
             passive_moment_curve(0.0, -20.0, 45.0, [&](double a) { return riener_ankle(a, knee_flexion); }),
             -20.0, 45.0,
             fmt::format("S: Riener & Edrich 1999 ankle law at knee {:.1f} deg (C); stops 38 CFR (S)",
                         knee_flexion)),
         .rom_min = {-20, 0, 0},
         .rom_max = {45, 0, 0},
         .axis_names = {"plantarflexion(+)/dorsiflexion", "", ""},
         .rom_source = "S: 38 CFR 4.71a plate II"},
    };
    for (const Joint& j : limb_joints) add_joint(j);
    add_joint({.name = of_side("acromioclavicular"),
               .anatomical = sn + " acromio-clavicular",
               .parent = of_side("clavicle"),
               .child = of_side("scapula"),
               .centre = cage.clavicle_lateral[side]});
    // Load cells: a zero-length stiff discrete beam across the femur and tibia cuts, local r
    // along the bone (its axial force is the load-cell reading).
    auto load_cell = [&](const std::string& bone, const LimbEnvelope& env, double t_cut) {
      const Vec3 axis = env.axis;
      const Vec3 at = env.p0 + (t_cut + 0.5 * model.h) * axis;
      LineElement e;
      e.name = fmt::format("{}_{}_load_cell", bone, sn);
      e.group = "load_cell";
      e.region = bone == "femur" ? "thigh" : "leg";
      e.kind = LineElement::Kind::LoadCell;
      const std::string prox = fmt::format("{}_{}_proximal", bone, sn), dist = fmt::format("{}_{}_distal", bone, sn);
      e.n1 = model.body_node(prox, at);
      e.n2 = model.body_node(dist, at);
      const Mat3 f = frame_from(axis, up);
      e.frame_nodes = {model.body_node(prox, at), model.body_node(prox, at + 20.0 * f.col(0)),
                       model.body_node(prox, at + 20.0 * f.col(1))};
      e.source = "E: stiff transducer, 100 kN/mm and 1e5 kN mm/rad";
      model.sensors.push_back({e.name, "load_cell", {e.n1, e.n2}, static_cast<int>(model.lines.size()), prox,
                               fmt::format("{} {} load cell: beam axial force (local r), kN", sn, bone)});
      model.lines.push_back(e);
    };
    const LimbEnvelope* thigh_env = nullptr;
    const LimbEnvelope* shank_env = nullptr;
    for (const LimbEnvelope& env : limbs.envelopes) {
      if (env.name == fmt::format("thigh_{}", sn)) thigh_env = &env;
      if (env.name == fmt::format("shank_{}", sn)) shank_env = &env;
    }
    load_cell("femur", *thigh_env, limbs.femur_cut[side]);
    load_cell("tibia", *shank_env, limbs.tibia_cut[side]);

    // Neck muscles constraining the scapula (passive Hill elements, E): upper trapezius to the
    // C7 spinous process, levator scapulae to C3.
    const Vec3 acromion = landmark("acromion", kSideSign[side]);
    const Vec3 superior_angle = landmark("scapula_trigonum_spinae", kSideSign[side]) + Vec3(0, 0, 25.0);
    const std::pair<const char*, std::pair<Vec3, Vec3>> muscles[] = {
        {"trapezius", {acromion, landmark("C7_spinous")}},
        {"levator_scapulae", {superior_angle, s.cervical[2].centre - Vec3(18.0, 0, 0)}},
    };
    for (const auto& [name, ends] : muscles) {
      LineElement e;
      e.name = fmt::format("{}_{}", name, sn);
      e.group = "neck_muscle";
      e.region = "neck";
      e.kind = LineElement::Kind::Muscle;
      e.n1 = model.body_node(fmt::format("scapula_{}", sn), ends.first);
      e.n2 = model.body_node(std::string(name) == "trapezius" ? "C7" : "C3", ends.second);
      e.l0 = (ends.second - ends.first).norm();
      e.fmax = 0.5;
      e.source = "E: passive Hill muscle, FMAX 0.5 kN";
      model.lines.push_back(e);
    }
  }

  // Costovertebral joints: rib head to its vertebra.
  for (const RibCage::RibInfo& rib : cage.ribs) {
    Joint j;
    j.name = fmt::format("costovertebral_{}_{}", rib.number, side_name(rib.side));
    j.anatomical = fmt::format("{} costovertebral {}", side_name(rib.side), rib.number);
    j.parent = fmt::format("T{}", rib.number);
    j.child = rib.head_body;
    j.centre = rib.head_joint;
    add_joint(j);
  }

  // Thoracic spine: spherical joints with the VIVA+ rotation curves (S): about the lateral
  // axis (flexion/extension), the antero-posterior axis (lateral bending) and the axial one.
  std::vector<std::string> upper, lower;
  for (int i = 1; i <= 12; ++i) upper.push_back(fmt::format("T{}", i));
  for (int i = 2; i <= 12; ++i) lower.push_back(fmt::format("T{}", i));
  lower.push_back("L1");
  for (int i = 0; i < 12; ++i) {
    const Vec3 centre = s.joint_points[i + 1];  // T1/T2 ... T12/L1
    const double u = trunk.level_of(upper[i]);
    const Frame f = trunk.frame(u);
    Joint j;
    j.name = fmt::format("{}_{}", upper[i], lower[i]);
    j.anatomical = fmt::format("{}/{} intervertebral", upper[i], lower[i]);
    j.parent = lower[i];
    j.child = upper[i];
    j.centre = centre;
    j.frame = frame_from(f.e2, f.e1);
    j.has_stiffness = true;
    JointStiffness& st = j.stiffness;
    st.moment[0] = {{-1.5708, -254.2}, {0.0, 0.0}, {1.5708, 200.0}};
    st.moment[1] = {{-1.5708, -272.7}, {0.0, 0.0}, {1.5708, 233.7}};
    st.moment[2] = {{-1.5708, -220.6}, {0.0, 0.0}, {1.5708, 233.8}};
    st.damping = {200.0, 200.0, 200.0};
    st.source = "S: VIVA+ TSpine-Intervertebral curves 402004-402006 (axis assignment E); damping E";
    add_joint(j);
  }

  // C7/T1: spherical, stiffness from the Panjabi C6-C7 row (E: adjacent level); the neck's
  // positioning joint.
  {
    Joint j;
    j.name = "C7_T1";
    j.anatomical = "C7/T1 (neck positioning)";
    j.parent = "T1";
    j.child = "C7";
    j.centre = s.c7t1;
    const Frame f = trunk.frame(1.0);
    j.frame = frame_from(Vec3::UnitY(), f.e1);
    j.positioning = true;
    j.has_stiffness = true;
    const Panjabi& p = kPanjabi[6];
    j.stiffness.moment[0] = bilinear_moment(p.extension, p.flexion);
    j.stiffness.moment[1] = bilinear_moment(p.lateral_neg, p.lateral_pos);
    j.stiffness.moment[2] = bilinear_moment(p.axial_neg, p.axial_pos);
    j.stiffness.damping = {200.0, 200.0, 200.0};
    j.stiffness.stop_neg = {-45.0, -45.0, -80.0};
    j.stiffness.stop_pos = {45.0, 45.0, 80.0};
    j.stiffness.stop_stiffness = 50.0;
    j.stiffness.source = "S: Panjabi 2001 C6-C7 (used for C7/T1, E); stops 38 CFR spine rows (U)";
    j.axis_names = {"flexion(+)/extension", "lateral bending", "axial rotation"};
    j.rom_min = {-45, -45, -80};
    j.rom_max = {45, 45, 80};
    j.rom_source = "U: 38 CFR 4.71a general rating formula (whole cervical spine); use small changes only";
    add_joint(j);
  }

  // Neck: C0/C1 ... C6/C7, three springs and three dampers per direction pair.
  for (int level = 0; level < 7; ++level) {
    const std::string upper_body = level == 0 ? "skull" : fmt::format("C{}", level);
    const std::string lower_body = fmt::format("C{}", level + 1);
    const Vec3 centre = level == 0 ? Vec3(s.cervical[0].centre + Vec3(0, 0, 9.0)) : s.cervical[level - 1].bottom;
    const Vec3 below = s.cervical[level].centre;  // C1 for C0/C1
    const Vec3 axial = level == 0 ? Vec3(s.cervical[0].centre - s.cervical[1].centre).normalized()
                                  : Vec3(s.cervical[level - 1].centre - below).normalized();
    const Vec3 ap = perpendicular(Vec3::UnitX(), axial), lat = axial.cross(ap);
    const int n_up = model.body_node(upper_body, centre), n_low = model.body_node(lower_body, centre);
    const Panjabi& p = kPanjabi[level];
    const std::string tag = p.level;
    struct Dof {
      const char* name;
      Vec3 dir;
      bool rot;
    };
    const Dof dofs[6] = {{"ap", ap, false},         {"lateral", lat, false},      {"axial", axial, false},
                         {"flexion", lat, true},    {"lateral_bending", ap, true}, {"axial_rotation", axial, true}};
    for (const Dof& d : dofs) {
      LineElement spring;
      spring.name = fmt::format("neck_{}_{}_spring", tag, d.name);
      spring.region = "neck";
      spring.rotational = d.rot;
      spring.n1 = n_low;
      spring.n2 = n_up;
      spring.direction = d.dir;
      if (d.rot) {
        spring.kind = LineElement::Kind::Spring;
        spring.group = fmt::format("neck_{}_{}", tag, d.name);
        const std::string n = d.name;
        spring.curve = n == "flexion" ? bilinear_moment(p.extension, p.flexion)
                       : n == "lateral_bending" ? bilinear_moment(p.lateral_neg, p.lateral_pos)
                                                 : bilinear_moment(p.axial_neg, p.axial_pos);
        spring.source = fmt::format("S: Panjabi 2001 {} (1 N m rotations)", tag);
      } else {
        spring.kind = LineElement::Kind::Spring;
        spring.group = std::string("neck_translation_") + (std::string(d.name) == "axial" ? "axial" : "shear");
        spring.value = std::string(d.name) == "axial" ? 0.5 : 0.1;
        spring.source = "E: 0.1 kN/mm shear, 0.5 kN/mm axial";
      }
      model.lines.push_back(spring);
      LineElement damper = spring;
      damper.name = fmt::format("neck_{}_{}_damper", tag, d.name);
      damper.kind = LineElement::Kind::Damper;
      damper.curve.clear();
      damper.group = d.rot ? "neck_damper_rotation" : "neck_damper_translation";
      damper.value = d.rot ? 200.0 : 1.0e-3;
      damper.source = "E: 0.2 N m s/rad, 1 N s/mm";
      model.lines.push_back(damper);
    }
  }

  // Lumbar discs: 6-DOF discrete beams with the VIVA+ L1-L2 curves (S; all levels E).
  const std::vector<std::pair<double, double>> shear = {{-10, -4.53}, {0, 0}, {10, 5.95}};
  const std::vector<std::pair<double, double>> axial = {{-1.5, -1.612}, {-1, -0.847}, {-0.5, -0.349}, {0, 0},
                                                        {0.5, 0.269},   {1, 0.568},   {1.5, 1.036}};
  const std::vector<std::pair<double, double>> rot_r = {
      {-0.081263, -18.5735}, {-0.062937, -7.78672}, {-0.044611, -3.1106}, {-0.026285, -1.08348},
      {-0.007959, -0.204708}, {0, 0}, {0.018326, 0.424053}, {0.036652, 1.2592}, {0.054978, 2.904},
      {0.073304, 6.14334}, {0.09163, 12.5231}};
  const std::vector<std::pair<double, double>> rot_s = {
      {-0.086499, -20.7173}, {-0.067942, -8.17546}, {-0.049386, -3.11588}, {-0.030829, -1.07476},
      {-0.012273, -0.251348}, {0, 0}, {0.018556, 0.273899}, {0.037113, 0.942026}, {0.055669, 2.5718},
      {0.074225, 6.54734}, {0.092782, 16.245}};
  const std::vector<std::pair<double, double>> rot_t = {
      {-0.080634, -11.4849}, {-0.066036, -7.2021}, {-0.051438, -4.34601}, {-0.03684, -2.44135},
      {-0.022242, -1.17119}, {-0.007645, -0.324159}, {0, 0}, {0.014598, 0.711821}, {0.029196, 2.04726},
      {0.043794, 4.55265}, {0.058392, 9.25298}};
  const char* names[6] = {"L1", "L2", "L3", "L4", "L5", "pelvis"};
  for (int i = 0; i < 5; ++i) {
    const Vec3 at = s.joint_points[13 + i];  // L1/L2 ... L5/S1
    const std::string up_body = names[i], low_body = names[i + 1];
    const double u = i < 4 ? trunk.level_of(names[i + 1]) : 0.0;
    const Frame f = trunk.frame(u);
    LineElement e;
    e.name = fmt::format("disc_{}_{}", names[i], i < 4 ? names[i + 1] : "S1");
    e.group = "lumbar_disc";
    e.region = "abdomen";
    e.kind = LineElement::Kind::Beam6Dof;
    e.n1 = model.body_node(low_body, at);
    e.n2 = model.body_node(up_body, at);
    // Local r antero-posterior, s lateral, t axial (VIVA+ beams: t axial).
    e.frame_nodes = {model.body_node(low_body, at), model.body_node(low_body, at + 20.0 * f.e1),
                     model.body_node(low_body, at + 20.0 * f.e2)};
    e.curves = {shear, shear, axial, rot_r, rot_s, rot_t};
    e.source = "S: VIVA+ L1-L2 6-DOF curves 502011-502016 (used for every lumbar level, E)";
    model.lines.push_back(e);
  }
  (void)bones;
}

}  // namespace hbm::body
