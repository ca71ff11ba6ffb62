#include "hbm/body/generate.hpp"

#include <fmt/format.h>

#include <chrono>

#include "hbm/body/bone_surface.hpp"
#include "hbm/body/bones.hpp"
#include "hbm/body/head_neck.hpp"
#include "hbm/body/joints.hpp"
#include "hbm/body/limbs.hpp"
#include "hbm/body/sensors.hpp"
#include "hbm/body/trunk.hpp"

namespace hbm::body {

BodyModel generate_m50(const GenerateOptions& options, GenerateReport* report) {
  if (!(options.mesh_size >= 2.0 && options.mesh_size <= 60.0))
    throw std::invalid_argument(fmt::format("mesh size {} mm is outside 2-60 mm", options.mesh_size));
  const auto start = std::chrono::steady_clock::now();
  BodyModel model(options.mesh_size);
  const Skeleton& s = skeleton();

  // Geometry: limbs first (the trunk keeps out of them), then the rib cage on the trunk's
  // cavity wall, the trunk meshes around it, head and neck, the embedded bones.
  const TrunkGeometry trunk(s);
  const LimbSet limbs = build_limbs(model, s, trunk);
  const RibCage cage = build_ribcage(model, trunk, s);
  const TrunkResult trunk_mesh = build_trunk(model, trunk, cage, s, limbs);
  const HeadNeck head = build_head_neck(model, s, trunk);
  const Bones bones = build_bones(model, s, trunk, cage);

  // Mechanics and instrumentation.
  build_joints(model, s, trunk, limbs, cage, bones);
  build_sensors(model, s, cage, head);
  build_contacts(model, cage, trunk_mesh);
  const std::vector<RegionMass> regions = balance_masses(model);
  // Rigid bone surfaces refined for contact after the mass balance, which keeps the
  // bodies' mass and inertia of the flesh-sized surface (bone_surface.hpp).
  BoneSurfaceStats bone_surface;
  if (options.refine_bones) bone_surface = refine_bone_surfaces(model);

  if (report) {
    GenerateReport& r = *report;
    r.regions = regions;
    r.measures = measure_body(model, s);
    r.n_nodes = static_cast<int>(model.mesh.nodes.size());
    for (const Solid& e : model.mesh.solids) {
      (e.tet() ? r.n_tet : r.n_hex) += 1;
      (model.mesh.parts[e.part].rigid ? r.n_rigid : r.n_deformable) += 1;
    }
    for (const Shell& e : model.mesh.shells) {
      ++r.n_shell;
      (model.mesh.parts[e.part].rigid ? r.n_rigid : r.n_deformable) += 1;
    }
    for (const LineElement& l : model.lines)
      (l.kind == LineElement::Kind::Beam6Dof || l.kind == LineElement::Kind::LoadCell ? r.n_beam : r.n_discrete) += 1;
    r.total_mass = 0.0;
    for (const RegionMass& m : regions) r.total_mass += m.total();
    if (bone_surface.rigid_shells_after > bone_surface.rigid_shells_before)
      r.notes.push_back(fmt::format("rigid bone shells subdivided for contact (edges about {:.1f} mm): {} -> {}",
                                    bone_surface.target, bone_surface.rigid_shells_before,
                                    bone_surface.rigid_shells_after));
    if (trunk_mesh.min_flesh < 8.0 - 1e-9)
      r.notes.push_back(fmt::format("torso flesh thinned to {:.1f} mm by the arms", trunk_mesh.min_flesh));
    r.notes.push_back(
        "contacts: the article uses segment-based contact (SOFT = 2); this deck writes SOFT = 1 (mass-based penalty "
        "stiffness) until hbm's solver has SOFT = 2");
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return model;
}

}  // namespace hbm::body
