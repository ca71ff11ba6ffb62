// The model folder: the deck files and manifest.json (every part, landmark, joint, sensor
// and contact with its deck id; units, frame, mass regions and measurements).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <exception>
#include <vector>

#include "hbm/body/anthropometry.hpp"
#include "hbm/body/deck_assembly.hpp"
#include "hbm/body/generate.hpp"
#include "hbm/body/materials.hpp"
#include "hbm/core/atomic_file.hpp"
#include "hbm/io/keyword/writer.hpp"

namespace hbm::body {

namespace {

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

const char* family_name(Family f) {
  switch (f) {
    case Family::Solid: return "solid";
    case Family::Shell: return "shell";
    case Family::Beam: return "beam";
    case Family::Discrete: return "discrete";
  }
  return "";
}

}  // namespace

ModelFiles model_files(const BodyModel& model, const GenerateOptions& options, const GenerateReport& report) {
  const std::string title = fmt::format("hbm M50 seated occupant, mesh {:g} mm; mm ms kg kN GPa; x fwd y left z up",
                                        options.mesh_size);
  ModelFiles out;
  out.decks = assemble_decks(model, title);
  const ModelDecks& decks = out.decks;

  const Mesh& mesh = model.mesh;
  nlohmann::json m;
  m["model"] = "hbm M50 simplified 50th-percentile male seated occupant";
  m["generator"] = {{"command", "hbm build m50"}, {"mesh_size_mm", options.mesh_size}, {"seed", options.seed},
                    {"seed_note", "recorded only: the model has no random input"}};
  m["units"] = {{"length", "mm"}, {"time", "ms"}, {"mass", "kg"}, {"force", "kN"}, {"stress", "GPa"},
                {"moment", "kN mm (= N m)"}};
  m["frame"] = {{"name", "VIVA+ 50M seated frame (anthropometry-m50.md 1)"},
                {"x", "forward"},
                {"y", "occupant's left"},
                {"z", "up"},
                {"origin", "about the mid-point of the hip joint centres"},
                {"h_point", vec(skeleton().h_point)},
                {"sae_j211_occupant", "(x, -y, -z)"}};
  nlohmann::json files = nlohmann::json::array();
  for (const auto& [name, deck] : decks.files) files.push_back(name);
  m["files"] = files;

  // Parts with element counts.
  std::vector<int> count(mesh.parts.size(), 0);
  for (const Solid& e : mesh.solids) ++count[e.part];
  for (const Shell& e : mesh.shells) ++count[e.part];
  const std::vector<double> masses = part_masses(model);
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
    const BodyPart& bp = mesh.parts[p];
    const MaterialInfo& mi = material_info(bp.material);
    parts.push_back({{"id", bp.id},
                     {"name", bp.name},
                     {"anatomy", bp.anatomy},
                     {"region", bp.region},
                     {"side", bp.side},
                     {"material", bp.material},
                     {"material_id", decks.material_ids.at(bp.material)},
                     {"keyword", "*" + mi.keyword},
                     {"rigid", bp.rigid},
                     {"body", bp.body},
                     {"family", family_name(bp.family)},
                     {"section", bp.section},
                     {"elements", count[p]},
                     {"mass_kg", masses[p]}});
  }
  for (const LineElement& e : model.lines) {
    const bool beam = e.kind == LineElement::Kind::Beam6Dof || e.kind == LineElement::Kind::LoadCell;
    const std::string group = beam || e.kind == LineElement::Kind::Muscle ? e.name : e.group;
    bool seen = false;
    for (const auto& p : parts)
      if (p["name"] == group) seen = true;
    if (seen) continue;
    parts.push_back({{"id", decks.part_ids.at(group)},
                     {"name", group},
                     {"anatomy", e.source},
                     {"region", e.region},
                     {"side", ""},
                     {"rigid", false},
                     {"family", beam ? "beam" : "discrete"}});
  }
  m["parts"] = parts;
  nlohmann::json materials = nlohmann::json::array();
  for (const MaterialInfo& mi : material_catalogue())
    if (decks.material_ids.count(mi.key))
      materials.push_back({{"id", decks.material_ids.at(mi.key)},
                           {"key", mi.key},
                           {"keyword", "*" + mi.keyword},
                           {"title", mi.title},
                           {"density", mi.density},
                           {"source", mi.source}});
  m["materials"] = materials;

  nlohmann::json bodies = nlohmann::json::array();
  for (const RigidBody& b : model.bodies) {
    nlohmann::json pids = nlohmann::json::array();
    for (int p : b.parts) pids.push_back(p + 1);
    bodies.push_back({{"name", b.name},
                      {"anatomy", b.anatomy},
                      {"region", b.region},
                      {"lead_part", b.parts.empty() ? 0 : b.parts.front() + 1},
                      {"parts", pids},
                      {"mass_kg", b.mass},
                      {"com", vec(b.com)}});
  }
  m["rigid_bodies"] = bodies;

  nlohmann::json landmarks = nlohmann::json::object();
  for (const auto& [name, n] : model.landmarks) landmarks[name] = {{"node", node_id(n)}, {"xyz", vec(mesh.nodes[n])}};
  m["landmarks"] = landmarks;

  auto lead_part = [&](const std::string& body) {
    const int b = model.body_index(body);
    return b >= 0 && !model.bodies[b].parts.empty() ? model.bodies[b].parts.front() + 1 : 0;
  };
  nlohmann::json joints = nlohmann::json::array();
  nlohmann::json tree = nlohmann::json::array();
  for (const Joint& j : model.joints) {
    nlohmann::json axes = nlohmann::json::array();
    for (int a = 0; a < 3; ++a) axes.push_back(vec(j.frame.col(a)));
    nlohmann::json nodes = nlohmann::json::array();
    for (int n : j.nodes)
      if (n >= 0) nodes.push_back(node_id(n));
    nlohmann::json entry = {{"id", decks.joint_ids.at(j.name)},
                            {"name", j.name},
                            {"anatomical", j.anatomical},
                            {"type", j.type == JointType::Revolute ? "revolute" : "spherical"},
                            {"parent", j.parent},
                            {"child", j.child},
                            {"parent_part", lead_part(j.parent)},
                            {"child_part", lead_part(j.child)},
                            {"centre", vec(j.centre)},
                            {"axes", axes},
                            {"nodes", nodes},
                            {"positioning", j.positioning}};
    if (j.has_stiffness) entry["stiffness"] = {{"source", j.stiffness.source},
                                               {"stop_neg_deg", j.stiffness.stop_neg},
                                               {"stop_pos_deg", j.stiffness.stop_pos}};
    if (j.positioning) {
      entry["axis_names"] = j.axis_names;
      entry["rom_min_deg"] = j.rom_min;
      entry["rom_max_deg"] = j.rom_max;
      entry["posture_deg"] = j.posture;
      entry["rom_source"] = j.rom_source;
      if (j.frame_nodes[0][0] >= 0)
        entry["local_system_nodes"] = {{"parent", {node_id(j.frame_nodes[0][0]), node_id(j.frame_nodes[0][1]), node_id(j.frame_nodes[0][2])}},
                                       {"child", {node_id(j.frame_nodes[1][0]), node_id(j.frame_nodes[1][1]), node_id(j.frame_nodes[1][2])}}};
      tree.push_back({{"joint", j.name}, {"parent", j.parent}, {"child", j.child}});
    }
    joints.push_back(entry);
  }
  m["joints"] = joints;
  m["joint_tree"] = tree;

  nlohmann::json sensors = nlohmann::json::array();
  for (const Sensor& s : model.sensors) {
    nlohmann::json nodes = nlohmann::json::array();
    for (int n : s.nodes) nodes.push_back(node_id(n));
    nlohmann::json entry = {{"name", s.name}, {"kind", s.kind}, {"nodes", nodes}, {"description", s.description}};
    if (s.kind == "load_cell") entry["element"] = decks.line_element_ids.at(s.name);
    if (!s.body.empty()) entry["body"] = s.body;
    sensors.push_back(entry);
  }
  m["sensors"] = sensors;

  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactDef& c : model.contacts)
    contacts.push_back({{"id", decks.contact_ids.at(c.name)},
                        {"name", c.name},
                        {"type", "*" + c.type},
                        {"covers", c.covers},
                        {"slave", c.slave},
                        {"master", c.master}});
  m["contacts"] = contacts;

  nlohmann::json regions = nlohmann::json::array();
  for (const RegionMass& r : report.regions)
    regions.push_back({{"name", r.region}, {"side", r.side}, {"mass", r.total()}, {"target", r.target}, {"sd", r.sd},
                       {"deformable", r.deformable}, {"rigid", r.rigid}, {"point", r.point}, {"bone_scale", r.bone_scale}});
  m["regions"] = regions;
  nlohmann::json measures = nlohmann::json::array();
  for (const Measure& x : report.measures)
    measures.push_back({{"name", x.name}, {"value", x.value}, {"target", x.target}, {"sd", x.sd}, {"method", x.method}});
  m["measures"] = measures;
  m["counts"] = {{"nodes", report.n_nodes},      {"hexahedra", report.n_hex},   {"tetrahedra", report.n_tet},
                 {"shells", report.n_shell},     {"beams", report.n_beam},      {"discrete", report.n_discrete},
                 {"deformable_elements", report.n_deformable}, {"rigid_elements", report.n_rigid},
                 {"joints", model.joints.size()}, {"contacts", model.contacts.size()}};
  m["mass_total_kg"] = report.total_mass;
  m["notes"] = report.notes;
  out.manifest = m.dump(1) + "\n";
  return out;
}

void write_m50(const BodyModel& model, const GenerateOptions& options, const GenerateReport& report,
               const std::filesystem::path& dir) {
  const ModelFiles files = model_files(model, options, report);
  std::filesystem::create_directories(dir);
  // The files are written side by side (nodes.k and elements.k take most of the time at
  // --mesh-size 3). Each file is its own, so the bytes do not depend on the threads.
  const auto& decks = files.decks.files;
  std::vector<std::exception_ptr> failed(decks.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < decks.size(); ++i) {
    try {
      keyword::write_deck(decks[i].second, dir / decks[i].first);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  write_file_atomically(dir / "manifest.json", files.manifest);
}

}  // namespace hbm::body
