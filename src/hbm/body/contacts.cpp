// The 11 contacts of the model (specification: 4 automatic single surface, 5 automatic
// surface-to-surface, 1 tied nodes-to-surface, 1 interior). The pairs each one covers are
// written to the manifest. Friction 0.2 (E) on flesh contacts.
//
// Stiffness: the article's model uses segment-based contact (SOFT = 2) on the flesh, foam
// and viscera contacts; hbm's solver has only the penalty (SOFT = 0) and mass-based
// (SOFT = 1) formulations, so the deck writes SOFT = 1 until SOFT = 2 is built (kSoft).
#include <fmt/format.h>

#include <set>

#include "hbm/body/sensors.hpp"
#include "hbm/body/trunk.hpp"

namespace hbm::body {

namespace {
constexpr int kSoft = 1;  // the article: 2 (segment-based), not simulated by hbm yet
}  // namespace

void build_contacts(BodyModel& model, const RibCage& cage, const TrunkResult& trunk) {
  const Mesh& mesh = model.mesh;
  std::vector<std::string> flesh, caps, ribcage, junctions, viscera, girdle, clavicles, foams, pelvis_outer;
  for (const BodyPart& p : mesh.parts) {
    const std::string& n = p.name;
    const bool is_flesh = (n.size() > 6 && n.compare(n.size() - 6, 6, "_flesh") == 0) && n != "pelvis_inner_flesh";
    if (is_flesh) flesh.push_back(n);
    if (n.rfind("cap_", 0) == 0) caps.push_back(n);
    if (p.family == Family::Shell && (n.rfind("rib_", 0) == 0 || n.rfind("cartilage_", 0) == 0 || n == "sternum") &&
        !p.rigid)
      ribcage.push_back(n);
    if (n.rfind("junction_", 0) == 0) junctions.push_back(n);
    if (n.rfind("viscera_", 0) == 0) viscera.push_back(n);
    if (n.rfind("scapula_", 0) == 0 || n.rfind("clavicle_", 0) == 0) girdle.push_back(n);
    if (n.rfind("clavicle_", 0) == 0) clavicles.push_back(n);
  }
  foams = viscera;
  foams.push_back("pelvis_inner_flesh");
  foams.insert(foams.end(), caps.begin(), caps.end());
  pelvis_outer = {"pelvis_outer_flesh"};
  std::vector<std::string> body_surface = flesh;
  body_surface.push_back("head_skin");
  std::vector<std::string> wall = ribcage;
  wall.insert(wall.end(), junctions.begin(), junctions.end());
  for (const char* n : {"thorax_flesh", "abdomen_flesh", "neck_flesh", "pelvis_outer_flesh", "pelvis_inner_flesh",
                        "pelvis_bone", "sacrum"})
    wall.push_back(n);

  auto add = [&](ContactDef c) { model.contacts.push_back(std::move(c)); };
  add({"body_flesh", "CONTACT_AUTOMATIC_SINGLE_SURFACE", body_surface, {}, "parts", "parts",
       "flesh of all segments and the head skin: segment against segment (arm-torso, thigh-thigh, thigh-pelvis, "
       "neck-torso, ...) and every self contact",
       0.2, kSoft});
  add({"rib_cage", "CONTACT_AUTOMATIC_SINGLE_SURFACE", ribcage, {}, "parts", "parts",
       "rib cortical shells, costal cartilage and sternum among themselves (not the junction_* end elements of "
       "cartilages 1-10, tied to the sternum or the cartilage above)",
       0.1, 1});
  add({"viscera", "CONTACT_AUTOMATIC_SINGLE_SURFACE", viscera, {}, "parts", "parts",
       "lung-like, heart-like and liver-like viscera, self contact", 0.0, kSoft});
  add({"pelvis_inner", "CONTACT_AUTOMATIC_SINGLE_SURFACE", {"pelvis_inner_flesh"}, {}, "parts", "parts",
       "pelvis inner tetrahedral layer, self contact", 0.2, kSoft});
  add({"caps_to_flesh", "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", caps, flesh, "parts", "parts",
       "joint caps (slave) against all flesh (master); caps are in no contact with each other", 0.2, kSoft});
  add({"viscera_to_wall", "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", viscera, wall, "parts", "parts",
       "viscera (slave) against the rib cage, the thoracic, abdominal and neck flesh and the pelvis (master)", 0.0, kSoft});
  add({"pelvis_layers", "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", {"pelvis_inner_flesh"}, pelvis_outer, "parts", "parts",
       "pelvis inner flesh layer (slave) against the outer flesh (master)", 0.2, kSoft});
  add({"clavicle_segment", "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", {"clavicle_skin"}, clavicles, "segments", "parts",
       "segment contact: thoracic skin over the clavicles (slave segments) against the clavicles (master), "
       "for belt loading (the article: SOFT = 2; this deck SOFT = 1 until hbm has SOFT = 2)",
       0.2, kSoft});
  add({"girdle_to_ribs", "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", ribcage, girdle, "parts", "parts",
       "rib cage (slave) against the scapulae and clavicles (master)", 0.1, 1});
  add({"ribcage_tied_to_flesh", "CONTACT_TIED_NODES_TO_SURFACE", {"tie_slave"}, {"tie_master"}, "nodes", "segments",
       "outer edge of ribs, costal cartilage and sternum (slave nodes) tied to the inner surface of the thoracic "
       "and abdominal flesh; the ends of cartilages 1-7 tied to the sternum's lateral faces and the tips of "
       "cartilages 8-10 to the cartilage above (master segments)",
       0.0, 0});
  add({"interior", "CONTACT_INTERIOR", foams, {}, "parts", "parts",
       "interior contact of the foam and tetrahedral parts: viscera, pelvis inner layer, joint caps", 0.0, 0});

  // Sets used by the contacts. The tie's main segments: the flesh's inner surface and the
  // faces the cartilage ends lie on (rib_ties.hpp). Its secondary nodes: the outer edge of
  // the ribs, cartilages and sternum, and the cartilage ends, less the main segments' own
  // nodes (a node is tied to a segment or carries tied nodes, not both) and the nodes of
  // rigid bodies (a constraint tie cannot move them).
  std::vector<char> rigid(mesh.nodes.size(), 0);
  for (const Shell& sh : mesh.shells)
    if (mesh.parts[sh.part].rigid)
      for (int n : sh.n) rigid[n] = 1;
  for (const RigidBody& b : model.bodies)
    for (int n : b.extra_nodes) rigid[n] = 1;
  // Flesh faces holding a node of an embedded bone (vertebrae, scapulae) are left out: a
  // constraint tie cannot act on a rigid body (LS-DYNA; hbm would hold the node by a spring).
  // The sternum's faces by the clavicles are kept: the manubrium's corners are held by the
  // clavicle (bones.cpp), and cartilage 1 ends there (4 nodes, held by penalty springs).
  std::vector<std::array<int, 4>> master;
  for (const auto& q : trunk.cavity_wall)
    if (!rigid[q[0]] && !rigid[q[1]] && !rigid[q[2]] && !rigid[q[3]]) master.push_back(q);
  std::set<std::array<int, 4>> joint;
  for (const auto& q : cage.joint_master)
    if (joint.insert(q).second) master.push_back(q);
  std::vector<char> excluded = rigid;
  for (const auto& q : master)
    for (int n : q) excluded[n] = 1;
  std::vector<int> tie;
  for (const std::vector<int>* list : {&cage.tie_nodes, &cage.cartilage_end_nodes})
    for (int n : *list)
      if (!excluded[n]) {
        excluded[n] = 1;  // once
        tie.push_back(n);
      }
  model.node_sets["tie_slave"] = tie;
  model.segment_sets["tie_master"] = master;
  // Thoracic skin within 40 mm of a clavicle.
  std::vector<std::array<int, 4>> skin;
  const int n_rad = trunk.torso.spec().n_radial();
  for (int k = 0; k + 1 < trunk.torso.n_levels(); ++k)
    for (const auto& q : trunk.torso.outer_wall(k)) {
      Vec3 c = Vec3::Zero();
      for (int n : q) c += mesh.nodes[n];
      c /= 4.0;
      bool near = false;
      for (const auto& path : cage.clavicle_path)
        for (const Vec3& p : path)
          if ((p - c).norm() < 40.0) near = true;
      if (near) skin.push_back(q);
    }
  (void)n_rad;
  model.segment_sets["clavicle_skin"] = skin;
}

}  // namespace hbm::body
