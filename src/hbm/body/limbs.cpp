// Limb segments. Cross-section radii are estimates (E) sized to ANSUR II circumferences of
// the matched 50th-percentile subset (anthropometry-m50.md section 5): upper thigh 594.9,
// lower thigh 393.3, calf 377.5, ankle 223.7, biceps 341.3 (flexed), forearm 300.5,
// wrist 172.8, hand breadth 87.4, foot breadth 100.5, heel breadth 71.2 mm; the thigh's
// front 58-61 mm above the knee axis near the knee gives the knee top 60.8 mm above the
// knee centre that ANSUR's knee height sitting 550.9 less the lateral femoral epicondyle
// height 490.1 mm implies (knee height sitting 550.8 mm at 9 mm). Bone radii from
// skeleton-geometry.md section 6 (E).
#include "hbm/body/limbs.hpp"

#include <fmt/format.h>

#include <utility>

namespace hbm::body {

namespace {

// Radii in anatomical terms; `lateral_dir` tells which of +e2 / -e2 is lateral.
Egg anatomical(double anterior, double posterior, double lateral, double medial, bool e2_lateral, double p = 2.0) {
  Egg e;
  e.front = anterior;
  e.back = posterior;
  e.left = e2_lateral ? lateral : medial;
  e.right = e2_lateral ? medial : lateral;
  e.p = p;
  return e;
}

struct Row {
  double t;  // fraction of the segment length
  double anterior, posterior, lateral, medial;
};

LimbEnvelope make_envelope(const std::string& name, const Vec3& p0, const Vec3& p1, const Vec3& front,
                           const Vec3& lateral, const std::vector<Row>& rows, double p = 2.0) {
  LimbEnvelope env(name, p0, p1, front);
  const bool e2_lateral = env.e2.dot(lateral) > 0;
  for (const Row& r : rows)
    env.stations.push_back({r.t * env.length, anatomical(r.anterior, r.posterior, r.lateral, r.medial, e2_lateral, p)});
  return env;
}

Plane plane(const Vec3& point, const Vec3& normal) { return {point, normal.normalized()}; }

// Clip planes of an envelope between a start plane and an end plane (normals along +axis).
void clip_between(LimbEnvelope& env, const Plane& start, const Plane& end) {
  env.clips.push_back({start.point, -start.normal});
  env.clips.push_back(end);
}

// The spec of a limb segment between two joint planes, as every segment starts it: the
// envelope clipped to the planes, meshed over its whole length, and the bone's half-axes.
// The caller adds the bones, caps, flesh part and any further clip planes.
SegmentSpec segment_between(LimbEnvelope envelope, const Plane& start, const Plane& end, double bone_rx,
                            double bone_ry) {
  clip_between(envelope, start, end);
  SegmentSpec spec;
  spec.name = envelope.name;
  spec.t_end = envelope.length;
  spec.envelope = std::move(envelope);
  spec.start = start;
  spec.end = end;
  spec.bone_rx = bone_rx;
  spec.bone_ry = bone_ry;
  return spec;
}

// Meshes a limb segment and keeps its envelope, which the trunk keeps out of.
SegmentResult mesh_segment(BodyModel& model, const SegmentSpec& spec, LimbSet& set) {
  SegmentResult result = build_segment(model, spec);
  set.envelopes.push_back(spec.envelope);
  return result;
}

}  // namespace

LimbSet build_limbs(BodyModel& model, const Skeleton& s, const TrunkGeometry& trunk) {
  LimbSet set;
  // The torso's guaranteed flesh (C plus kTorsoMinFlesh) as an exclusion for the upper arms.
  // Extra clearance: the sag of an h-long chord of the arm's faces over the torso's ~130 mm
  // radius, so that torso nodes on that surface are not inside arm cells.
  Exclusion torso_core;
  {
    const double sag = model.h * model.h / (8.0 * 130.0);
    Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
    for (int k = 0; k <= 40; ++k)
      for (int j = 0; j < 36; ++j) {
        const double u = k / 40.0, th = 2.0 * kPi * j / 36.0;
        const Vec3 p = trunk.on_cavity(u, th, -kTorsoMinFlesh - 10.0);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    torso_core.add(
        [&trunk, sag](const Vec3& p, double c) {
          double u, th, r;
          trunk.locate(p, u, th, r);
          if (u < 0.0 || u > 1.0) return false;
          return r <= trunk.cavity_radius(u, th) + kTorsoMinFlesh + c + sag;
        },
        lo, hi);
  }
  for (int side = 0; side < 2; ++side) {
    const std::string sn = side_name(side);
    const Vec3 lateral(0.0, kSideSign[side], 0.0);
    const Vec3 up = Vec3::UnitZ(), forward = Vec3::UnitX();

    // ---------------------------------------------------------------- joint planes
    const Vec3 arm = (s.elbow[side] - s.gh[side]).normalized();
    const Vec3 fore = (s.wrist[side] - s.elbow[side]).normalized();
    const Vec3 hand_axis = (s.fingertip[side] - s.wrist[side]).normalized();
    const Vec3 thigh_axis = (s.knee[side] - s.hip[side]).normalized();
    const Vec3 shank_axis = (s.ankle[side] - s.knee[side]).normalized();
    const Plane shoulder = plane(s.gh[side], arm);
    const Plane elbow = plane(s.elbow[side], arm + fore);
    const Plane wrist = plane(s.wrist[side], fore + hand_axis);
    const Plane hip = plane(s.hip[side], thigh_axis);
    const Plane knee = plane(s.knee[side], thigh_axis + shank_axis);
    const Plane ankle = plane(s.ankle[side], shank_axis);
    set.hip_plane[side] = hip;
    set.shoulder_plane[side] = shoulder;

    // ---------------------------------------------------------------- parts
    auto flesh = [&](const std::string& seg, const std::string& region, const std::string& material) {
      return model.part(fmt::format("{}_{}_flesh", seg, sn), fmt::format("{} {} flesh", sn, seg), region, sn, material,
                        "solid_hex", Family::Solid);
    };
    auto bone = [&](const std::string& body, const std::string& anatomy, const std::string& region) {
      model.body(body, region, anatomy);
      return model.part(body + "_bone", anatomy, region, sn, "bone_rigid", "shell_rigid", Family::Shell, body);
    };
    auto cap = [&](const std::string& joint, const std::string& segment, const std::string& region) {
      return model.part(fmt::format("cap_{}_{}_{}", joint, sn, segment),
                        fmt::format("{} {} joint cap on the {}", sn, joint, segment), region, sn, "joint_foam",
                        "solid_tet", Family::Solid);
    };
    // A long bone cut at mid-length for a load cell (joints.cpp): a proximal and a distal
    // rigid part, their spans from `gap0` past the start to `gap1` before the end.
    auto bone_with_load_cell = [&](const std::string& stem, const std::string& anatomy, const std::string& region,
                                   double length, double gap0, double gap1) {
      const int proximal = bone(fmt::format("{}_{}_proximal", stem, sn),
                                fmt::format("{} {}, proximal of the load cell", sn, anatomy), region);
      const int distal = bone(fmt::format("{}_{}_distal", stem, sn),
                              fmt::format("{} {}, distal of the load cell", sn, anatomy), region);
      return std::vector<BoneSpan>{{gap0, 0.5 * length, proximal}, {0.5 * length + 1e-3, length - gap1, distal}};
    };

    // ---------------------------------------------------------------- upper arm
    {
      LimbEnvelope env = make_envelope(fmt::format("upper_arm_{}", sn), s.gh[side], s.elbow[side], forward, lateral,
                                       {{0.0, 40, 44, 46, 27},
                                        {0.2, 45, 47, 48, 33},
                                        {0.5, 47, 49, 44, 40},
                                        {0.85, 40, 41, 39, 38},
                                        {1.0, 38, 40, 38, 36}});
      SegmentSpec spec = segment_between(std::move(env), shoulder, elbow, 11.0, 11.0);
      const int bone_part = bone(fmt::format("humerus_{}", sn), fmt::format("{} humerus", sn), "upper_arm");
      spec.bones = {{8.0, spec.t_end - 10.0, bone_part}};
      spec.caps = {{s.gh[side], 28.0, cap("shoulder", "humerus", "upper_arm")},
                   {s.elbow[side], 26.0, cap("elbow", "humerus", "upper_arm"), CapLayer::Last}};
      spec.exclusion = &torso_core;
      spec.flesh_part = flesh("upper_arm", "upper_arm", "flesh_arm");
      set.upper_arm[side] = mesh_segment(model, spec, set);
    }
    // ---------------------------------------------------------------- forearm
    {
      LimbEnvelope env = make_envelope(fmt::format("forearm_{}", sn), s.elbow[side], s.wrist[side], up, lateral,
                                       {{0.0, 38, 38, 39, 37},
                                        {0.25, 41, 42, 46, 43},
                                        {0.7, 31, 31, 35, 33},
                                        {1.0, 22, 22, 31, 29}});
      SegmentSpec spec = segment_between(std::move(env), elbow, wrist, 10.0, 10.0);
      const int bone_part =
          bone(fmt::format("radius_ulna_{}", sn), fmt::format("{} radius and ulna", sn), "forearm_hand");
      spec.bones = {{10.0, spec.t_end - 8.0, bone_part}};
      spec.caps = {{s.elbow[side], 26.0, cap("elbow", "forearm", "forearm_hand"), CapLayer::First},
                   {s.wrist[side], 22.0, cap("wrist", "forearm", "forearm_hand"), CapLayer::Last}};
      spec.flesh_part = flesh("forearm", "forearm_hand", "flesh_arm");
      set.forearm[side] = mesh_segment(model, spec, set);
    }
    // ---------------------------------------------------------------- hand
    {
      LimbEnvelope env = make_envelope(fmt::format("hand_{}", sn), s.wrist[side], s.fingertip[side], up, lateral,
                                       {{0.0, 23, 23, 30, 28},
                                        {0.3, 42, 42, 17, 17},
                                        {0.6, 41, 41, 14, 14},
                                        {0.9, 30, 30, 11, 11},
                                        {1.0, 16, 16, 8, 8}});
      SegmentSpec spec = segment_between(std::move(env), wrist, plane(s.fingertip[side], hand_axis), 14.0, 6.0);
      const int bone_part = bone(fmt::format("hand_{}", sn), fmt::format("{} hand bones (lumped)", sn), "forearm_hand");
      spec.bones = {{10.0, 0.55 * spec.t_end, bone_part}};
      spec.caps = {{s.wrist[side], 22.0, cap("wrist", "hand", "forearm_hand"), CapLayer::First}};
      spec.flesh_part = flesh("hand", "forearm_hand", "flesh_arm");
      set.hand[side] = mesh_segment(model, spec, set);
    }
    // ---------------------------------------------------------------- thigh
    {
      LimbEnvelope env = make_envelope(fmt::format("thigh_{}", sn), s.hip[side], s.knee[side], up, lateral,
                                       {{0.0, 72, 88, 84, 88},
                                        {0.2, 78, 88, 85, 86},
                                        {0.55, 68, 72, 72, 66},
                                        {0.88, 61, 60, 58, 55},
                                        {1.0, 58, 58, 55, 52}});
      SegmentSpec spec = segment_between(std::move(env), hip, knee, 14.0, 14.0);
      // Thighs meet at the mid-sagittal plane.
      spec.envelope.clips.push_back({Vec3(0.0, 0.0, 0.0), -lateral});
      set.femur_cut[side] = 0.5 * spec.t_end;
      spec.bones = bone_with_load_cell("femur", "femur", "thigh", spec.t_end, 10.0, 12.0);
      spec.caps = {{s.hip[side], 40.0, cap("hip", "femur", "thigh")},
                   {s.knee[side], 36.0, cap("knee", "femur", "thigh"), CapLayer::Last}};
      spec.flesh_part = flesh("thigh", "thigh", "flesh_leg");
      set.thigh[side] = mesh_segment(model, spec, set);
    }
    // ---------------------------------------------------------------- shank
    {
      const Vec3 shin = perpendicular(forward + up, shank_axis);
      LimbEnvelope env = make_envelope(fmt::format("shank_{}", sn), s.knee[side], s.ankle[side], shin, lateral,
                                       {{0.0, 50, 60, 55, 53},
                                        {0.2, 30, 86, 54, 50},
                                        {0.3, 28, 90, 52, 50},
                                        {0.6, 25, 60, 42, 40},
                                        {0.9, 22, 36, 36, 33},
                                        {1.0, 24, 38, 37, 35}});
      SegmentSpec spec = segment_between(std::move(env), knee, ankle, 13.0, 13.0);
      set.tibia_cut[side] = 0.5 * spec.t_end;
      spec.bones = bone_with_load_cell("tibia", "tibia and fibula", "leg", spec.t_end, 12.0, 10.0);
      spec.caps = {{s.knee[side], 36.0, cap("knee", "tibia", "leg"), CapLayer::First},
                   {s.ankle[side], 26.0, cap("ankle", "tibia", "leg"), CapLayer::Last}};
      spec.flesh_part = flesh("leg", "leg", "flesh_leg");
      set.shank[side] = mesh_segment(model, spec, set);
    }
    // ---------------------------------------------------------------- foot
    {
      const Vec3 f = s.foot_forward[side], u = s.foot_up[side];
      // Foot axis 40 mm below the ankle centre at the heel; sole 71.9 mm below the ankle
      // centre [ANSUR lateral malleolus height]; breadth 100.5, heel breadth 71.2 mm [ANSUR].
      const Vec3 a0 = s.ankle[side] - 50.0 * f - 40.0 * u;
      const Vec3 a1 = s.ankle[side] + 225.0 * f - 52.0 * u;
      const Vec3 axis = (a1 - a0).normalized();
      LimbEnvelope env = make_envelope(fmt::format("foot_{}", sn), a0, a1, u, lateral,
                                       {{0.0, 18, 18, 21, 21},
                                        {0.06, 56, 26, 32, 32},
                                        {0.2, 56, 26, 35, 35},
                                        {0.55, 30, 19, 49, 49},
                                        {0.85, 20, 12, 41, 39},
                                        {1.0, 9, 7, 22, 22}});
      SegmentSpec spec = segment_between(std::move(env), plane(a0, axis), plane(a1, axis), 10.0, 14.0);
      spec.envelope.clips.push_back({s.ankle[side], -shank_axis});  // below the ankle plane
      const int bone_part = bone(fmt::format("foot_{}", sn), fmt::format("{} foot bones (lumped)", sn), "foot");
      spec.bones = {{22.0, 0.72 * spec.t_end, bone_part}};
      spec.caps = {{s.ankle[side], 36.0, cap("ankle", "foot", "foot")}};
      spec.flesh_part = flesh("foot", "foot", "flesh_leg");
      set.foot[side] = mesh_segment(model, spec, set);
    }
  }
  return set;
}

}  // namespace hbm::body
