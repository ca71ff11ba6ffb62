#include "hbm/body/measure.hpp"

#include <cmath>
#include <limits>

#include "hbm/body/anthropometry.hpp"

namespace hbm::body {

namespace {
constexpr double kCogAboveTragion = 26.4;           // S [VIVA] head.md, head anatomical frame
constexpr double kEctocanthusAboveFrankfort = 17.0;  // C [ANSUR] 130.9 - (915.2 - 801.3)
}  // namespace

std::vector<Measure> measure_body(const BodyModel& model, const Skeleton& s) {
  const Mesh& mesh = model.mesh;
  const BodyTargets& t = body_targets();
  // Node lists of some flesh parts (right side for the limbs).
  auto nodes_of = [&](std::initializer_list<const char*> names) {
    std::vector<char> want(mesh.parts.size(), 0);
    for (const char* n : names) {
      const int p = mesh.part_index(n);
      if (p >= 0) want[p] = 1;
    }
    std::vector<char> mark(mesh.nodes.size(), 0);
    for (const Solid& e : mesh.solids)
      if (want[e.part])
        for (int n : e.n) mark[n] = 1;
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < mark.size(); ++i)
      if (mark[i]) out.push_back(mesh.nodes[i]);
    return out;
  };
  const int r = 0;  // right side
  const Vec3 hip = s.hip[r], knee = s.knee[r], ankle = s.ankle[r];
  const Vec3 shank = (ankle - knee).normalized(), thigh = (knee - hip).normalized();
  const double L_thigh = (knee - hip).norm(), L_shank = (ankle - knee).norm();
  const std::vector<Vec3> foot = nodes_of({"foot_right_flesh", "cap_ankle_right_foot"});
  double ankle_height = 0.0;
  for (const Vec3& p : foot) ankle_height = std::max(ankle_height, (p - ankle).dot(shank));
  const Vec3 vertex = mesh.nodes[model.landmarks.at("vertex")];
  const double pelvis_chain = (s.l5s1 - s.h_point).norm();
  const double trunk_chain = (vertex - s.l5s1).norm();
  const std::vector<Vec3> pelvis = nodes_of({"pelvis_outer_flesh", "pelvis_inner_flesh"});
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& p : pelvis) lowest = std::min(lowest, p.z());
  const double h_seat = s.h_point.z() - lowest;
  // Knee top and front: thigh-side flesh within 40 mm of the knee along the thigh (with the
  // thigh horizontal the top of the knee is the thigh's upper surface there).
  const std::vector<Vec3> thigh_side = nodes_of({"thigh_right_flesh", "cap_knee_right_femur"});
  double knee_top = 0.0, knee_front = 0.0, underside = 0.0;
  const Vec3 thigh_up = perpendicular(Vec3::UnitZ(), thigh);
  for (const Vec3& p : thigh_side) {
    const double along = (p - hip).dot(thigh);
    const Vec3 off = p - (hip + along * thigh);
    if (along > L_thigh - 40.0) knee_top = std::max(knee_top, off.dot(thigh_up));
    if (along > L_thigh - 50.0 && along < L_thigh - 30.0) underside = std::max(underside, -off.dot(thigh_up));
  }
  // Buttock-knee length as ANSUR measures it: the horizontal (x) distance from a plate on the
  // rearmost buttock to the most anterior point of the knee, the flesh of the knee joint (the
  // thigh's end and both knee caps; the shin below is not the knee). Along the 12-degree raised
  // thigh axis instead, the buttock's lowest rear corner would count 19 mm extra.
  for (const Vec3& p : nodes_of({"thigh_right_flesh", "cap_knee_right_femur", "cap_knee_right_tibia"}))
    if ((p - knee).norm() < 80.0) knee_front = std::max(knee_front, p.x() - knee.x());
  std::vector<Vec3> seat = pelvis;
  for (const Vec3& p : nodes_of({"thigh_right_flesh", "thigh_left_flesh"})) seat.push_back(p);
  double rear = 0.0, breadth = 0.0;
  for (const Vec3& p : seat) {
    rear = std::min(rear, p.x() - knee.x());
    if (p.x() < hip.x() + 150.0) breadth = std::max(breadth, std::abs(p.y()));
  }
  // Eye height sitting as ANSUR takes it: seat to the ectocanthus (outer eye corner), sitting
  // erect with the head in the Frankfort plane, i.e. the sitting height less the ectocanthus'
  // depth below the vertex along the head's vertical axis (the Frankfort normal). The
  // generator builds the head from its centre of gravity: the tragion (Frankfort plane) 26.4
  // mm below the CoG ([VIVA] head.md) and the vertex 130.9 mm above the tragion ([ANSUR]).
  // The ectocanthus lies 17.0 mm above the Frankfort plane (C, [ANSUR] means: tragion-top of
  // head 130.9 less sitting height minus eye height sitting, 915.2 - 801.3 = 113.9).
  // (The VIVA+ orbit landmark is the orbitale, a Frankfort-plane point 17 mm below the eye,
  // and VIVA+'s bony meatus sits 14 mm below the tragion of its own head.md CoG offset: a
  // straight sacral-plate-to-orbitale line read 1.2 % short.)
  const Vec3 head_up = (s.vertex - s.head_cog).normalized();
  const double eye_below_vertex = (vertex - s.head_cog).dot(head_up) + kCogAboveTragion - kEctocanthusAboveFrankfort;
  std::vector<Measure> m;
  m.push_back({"stature", ankle_height + L_shank + L_thigh + pelvis_chain + trunk_chain, t.stature, 0.0,
               "ankle height + shank + thigh + |sacral plate - H| + |vertex - sacral plate|"});
  m.push_back({"sitting_height", h_seat + pelvis_chain + trunk_chain, t.sitting_height, t.sitting_height_sd,
               "H above the lowest buttock node + |sacral plate - H| + |vertex - sacral plate|"});
  m.push_back({"eye_height_sitting", h_seat + pelvis_chain + trunk_chain - eye_below_vertex, t.eye_height_sitting, 22.5,
               "sitting height - ectocanthus depth below the vertex along the head axis (Frankfort plane)"});
  m.push_back({"knee_height_sitting", ankle_height + L_shank + knee_top, t.knee_height_sitting, 12.9,
               "ankle height + shank + thigh upper surface above its axis at the knee"});
  m.push_back({"popliteal_height", ankle_height + L_shank - underside, t.popliteal_height, 13.2,
               "ankle height + shank - thigh underside below its axis 30-50 mm behind the knee"});
  m.push_back({"buttock_knee_length", knee_front - rear, t.buttock_knee_length, 16.6,
               "horizontal: rearmost buttock to the most anterior knee flesh"});
  m.push_back({"hip_breadth_sitting", 2.0 * breadth, t.hip_breadth_sitting, 13.8,
               "widest flesh across pelvis and thighs"});
  m.push_back({"ankle_height", ankle_height, t.ankle_height, 5.3, "sole to ankle centre along the shank"});
  return m;
}

}  // namespace hbm::body
