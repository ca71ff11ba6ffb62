#include "hbm/body/deck_assembly.hpp"

#include <fmt/format.h>

#include <set>
#include <string_view>

#include "hbm/body/materials.hpp"

namespace hbm::body {

using keyword::Deck;
using keyword::Keyword;

namespace {

// Id lists eight to a card.
void list_cards(Keyword& kw, const std::vector<int>& ids) {
  for (std::size_t i = 0; i < ids.size(); i += 8) {
    keyword::CardBuilder c = kw.add_card("list");
    for (std::size_t k = 0; k < 8 && i + k < ids.size(); ++k) c.set(fmt::format("ID{}", k + 1), ids[i + k]);
  }
}

int add_node_set(Deck& deck, int sid, const std::vector<int>& nodes) {
  Keyword& kw = deck.add("SET_NODE_LIST");
  kw.add_card("header").set("SID", sid);
  std::vector<int> ids;
  for (int n : nodes) ids.push_back(node_id(n));
  list_cards(kw, ids);
  return sid;
}

int add_part_set(Deck& deck, int sid, const std::vector<int>& pids) {
  Keyword& kw = deck.add("SET_PART_LIST");
  kw.add_card("header").set("SID", sid);
  list_cards(kw, pids);
  return sid;
}

int add_segment_set(Deck& deck, int sid, const std::vector<std::array<int, 4>>& quads) {
  Keyword& kw = deck.add("SET_SEGMENT");
  kw.add_card("header").set("SID", sid);
  for (const auto& q : quads)
    kw.add_card("segment").set("N1", node_id(q[0])).set("N2", node_id(q[1])).set("N3", node_id(q[2])).set("N4", node_id(q[3]));
  return sid;
}

void id_card(Keyword& kw, int id, const std::string& heading) { kw.add_card("id").set("ID", id).set("HEADING", heading); }

// Storage for n cards at once: at --mesh-size 3 the node and element keywords hold
// millions of cards, and growing them card by card copies hundreds of MB.
void reserve_cards(Keyword& kw, std::string_view card, std::size_t n) {
  kw.cards.reserve(n);
  kw.values.reserve(n * kw.spec->card(card)->fields.size());
}

constexpr const char* kNodeFields[8] = {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"};

}  // namespace

ModelDecks assemble_decks(const BodyModel& model, const std::string& title) {
  const Mesh& mesh = model.mesh;
  ModelDecks out;
  Deck main, nodes, parts, elements, contacts, joints, sensors;
  main.title = title;

  // ---------------------------------------------------------------- materials and parts
  std::set<std::string> used_materials, used_sections;
  for (const BodyPart& p : mesh.parts) {
    used_materials.insert(p.material);
    used_sections.insert(p.section);
  }
  const CardIds ids = add_materials_and_sections(parts, used_materials, used_sections);
  out.material_ids = ids.material;
  int next_mid = 1 + static_cast<int>(ids.material.size());
  int next_secid = 1 + static_cast<int>(ids.section.size());
  int next_curve = ids.next_curve;
  for (const BodyPart& p : mesh.parts) out.part_ids[p.name] = p.id;
  std::vector<int> lead_of_body(model.bodies.size(), -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    if (!model.bodies[b].parts.empty()) lead_of_body[b] = model.bodies[b].parts.front();
  std::vector<int> body_of_lead(mesh.parts.size(), -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    if (lead_of_body[b] >= 0) body_of_lead[lead_of_body[b]] = static_cast<int>(b);
  {
    Keyword& plain = parts.add("PART");
    for (const BodyPart& p : mesh.parts) {
      if (body_of_lead[p.id - 1] >= 0) continue;
      plain.add_card("heading").set("HEADING", p.anatomy);
      keyword::CardBuilder c = plain.add_card("1");
      c.set("PID", p.id).set("SECID", ids.section.at(p.section)).set("MID", ids.material.at(p.material));
      if (ids.hourglass.at(p.section) > 0) c.set("HGID", ids.hourglass.at(p.section));
    }
    // Rigid bodies: the lead part carries the body's mass and inertia.
    Keyword& inertia = parts.add("PART_INERTIA");
    for (const BodyPart& p : mesh.parts) {
      const int b = body_of_lead[p.id - 1];
      if (b < 0) continue;
      const RigidBody& body = model.bodies[b];
      inertia.add_card("heading").set("HEADING", p.anatomy);
      inertia.add_card("1").set("PID", p.id).set("SECID", ids.section.at(p.section)).set("MID", ids.material.at(p.material));
      inertia.add_card("inertia_3")
          .set("XC", body.com.x())
          .set("YC", body.com.y())
          .set("ZC", body.com.z())
          .set("TM", body.mass)
          .set("IRCS", 0);
      const Mat3& I = body.inertia;
      inertia.add_card("inertia_4")
          .set("IXX", I(0, 0))
          .set("IXY", I(0, 1))
          .set("IXZ", I(0, 2))
          .set("IYY", I(1, 1))
          .set("IYZ", I(1, 2))
          .set("IZZ", I(2, 2));
      inertia.add_card("inertia_5");
    }
    // Parts of one body are merged into its lead part.
    Keyword& merge = parts.add("CONSTRAINED_RIGID_BODIES");
    bool any = false;
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      for (std::size_t i = 1; i < model.bodies[b].parts.size(); ++i) {
        merge.add_card("1").set("PIDL", model.bodies[b].parts.front() + 1).set("PIDC", model.bodies[b].parts[i] + 1);
        any = true;
      }
    if (!any) parts.keywords.pop_back();
    // Extra nodes of each body (joint nodes, sensor nodes, embedding flesh).
    int sid = 1;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      if (model.bodies[b].extra_nodes.empty() || lead_of_body[b] < 0) continue;
      add_node_set(parts, sid, model.bodies[b].extra_nodes);
      parts.add("CONSTRAINED_EXTRA_NODES_SET").add_card("1").set("PID", lead_of_body[b] + 1).set("NSID", sid);
      ++sid;
    }
  }

  // ---------------------------------------------------------------- nodes and elements
  // The two biggest decks, built side by side: each section fills its own Deck.
#pragma omp parallel sections
  {
#pragma omp section
    {
      Keyword& kw = nodes.add("NODE");
      reserve_cards(kw, "1", mesh.nodes.size());
      for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
        const Vec3& p = mesh.nodes[i];
        kw.add_card("1").set("NID", node_id(static_cast<int>(i))).set("X", p.x()).set("Y", p.y()).set("Z", p.z());
      }
    }
#pragma omp section
    {
      // One card per element: id from the family's base, part, corner nodes.
      auto add_elements = [&](const char* name, const auto& list, int id_base, int corners) {
        Keyword& kw = elements.add(name);
        reserve_cards(kw, "1", list.size());
        for (std::size_t e = 0; e < list.size(); ++e) {
          keyword::CardBuilder c = kw.add_card("1");
          c.set("EID", id_base + static_cast<int>(e) + 1).set("PID", list[e].part + 1);
          for (int k = 0; k < corners; ++k) c.set(kNodeFields[k], node_id(list[e].n[k]));
        }
      };
      add_elements("ELEMENT_SOLID", mesh.solids, kSolidIdBase, 8);
      add_elements("ELEMENT_SHELL", mesh.shells, kShellIdBase, 4);
      if (!mesh.masses.empty()) {
        Keyword& masses = elements.add("ELEMENT_MASS");
        for (std::size_t e = 0; e < mesh.masses.size(); ++e)
          masses.add_card("1")
              .set("EID", kMassIdBase + static_cast<int>(e) + 1)
              .set("NID", node_id(mesh.masses[e].node))
              .set("MASS", mesh.masses[e].mass);
      }
    }
  }

  // ---------------------------------------------------------------- contacts
  {
    int sid = 100;
    int cid = 1;
    auto part_ids = [&](const std::vector<std::string>& names) {
      std::vector<int> pids;
      for (const std::string& n : names) {
        const int p = mesh.part_index(n);
        if (p >= 0) pids.push_back(p + 1);
      }
      return pids;
    };
    for (const ContactDef& c : model.contacts) {
      out.contact_ids[c.name] = cid;
      if (c.type == "CONTACT_INTERIOR") {
        const int ps = add_part_set(contacts, sid++, part_ids(c.slave));
        contacts.add("CONTACT_INTERIOR").add_card("list").set("PSID1", ps);
        ++cid;
        continue;
      }
      auto side = [&](const std::vector<std::string>& names, const std::string& kind, int& type) {
        if (names.empty()) {
          type = 0;
          return 0;
        }
        if (kind == "nodes") {
          type = 4;
          return add_node_set(contacts, sid++, model.node_sets.at(names.front()));
        }
        if (kind == "segments") {
          type = 0;
          return add_segment_set(contacts, sid++, model.segment_sets.at(names.front()));
        }
        type = 2;
        return add_part_set(contacts, sid++, part_ids(names));
      };
      int sstyp = 0, mstyp = 0;
      const int ssid = side(c.slave, c.slave_kind, sstyp);
      const int msid = side(c.master, c.master_kind, mstyp);
      Keyword& kw = contacts.add(c.type + "_ID");
      id_card(kw, cid++, c.name);
      keyword::CardBuilder c1 = kw.add_card("1");
      c1.set("SSID", ssid).set("SSTYP", sstyp);
      if (msid) c1.set("MSID", msid).set("MSTYP", mstyp);
      keyword::CardBuilder c2 = kw.add_card("2");
      if (c.friction > 0) c2.set("FS", c.friction).set("FD", c.friction);
      kw.add_card("3");
      if (c.soft != 0 && c.type != "CONTACT_TIED_NODES_TO_SURFACE") kw.add_card("A").set("SOFT", c.soft);
    }
  }

  // ---------------------------------------------------------------- joints and 1-D elements
  {
    int coordinate = 1;
    auto frame_system = [&](const std::array<int, 3>& n) {
      joints.add("DEFINE_COORDINATE_NODES")
          .add_card("1")
          .set("CID", coordinate)
          .set("N1", node_id(n[0]))
          .set("N2", node_id(n[1]))
          .set("N3", node_id(n[2]))
          .set("FLAG", 1);
      return coordinate++;
    };
    auto lead_pid = [&](const std::string& body) { return lead_of_body[model.body_index(body)] + 1; };
    int jid = 1, jsid = 1;
    for (const Joint& j : model.joints) {
      const bool rev = j.type == JointType::Revolute;
      Keyword& kw = joints.add(rev ? "CONSTRAINED_JOINT_REVOLUTE_ID" : "CONSTRAINED_JOINT_SPHERICAL_ID");
      id_card(kw, jid, j.name);
      keyword::CardBuilder c = kw.add_card("1");
      c.set("N1", node_id(j.nodes[0])).set("N2", node_id(j.nodes[1]));
      if (rev) c.set("N3", node_id(j.nodes[2])).set("N4", node_id(j.nodes[3]));
      out.joint_ids[j.name] = jid;
      int cida = 0, cidb = 0;
      if (j.frame_nodes[0][0] >= 0) {
        cida = frame_system(j.frame_nodes[0]);
        cidb = frame_system(j.frame_nodes[1]);
      }
      if (j.has_stiffness) {
        const JointStiffness& st = j.stiffness;
        int lc[3] = {0, 0, 0}, dlc[3] = {0, 0, 0};
        for (int a = 0; a < 3; ++a) {
          if (!st.moment[a].empty()) {
            add_curve(joints, next_curve, st.moment[a], 1.0, fmt::format("{} moment axis {}", j.name, a + 1));
            lc[a] = next_curve++;
          }
          if (st.damping[a] > 0) {
            add_curve(joints, next_curve, {{-1.0, -st.damping[a]}, {0.0, 0.0}, {1.0, st.damping[a]}}, 1.0,
                      fmt::format("{} damping axis {}", j.name, a + 1));
            dlc[a] = next_curve++;
          }
        }
        Keyword& s = joints.add("CONSTRAINED_JOINT_STIFFNESS_GENERALIZED");
        s.add_card("1")
            .set("JSID", jsid++)
            .set("PIDA", lead_pid(j.parent))
            .set("PIDB", lead_pid(j.child))
            .set("CIDA", cida)
            .set("CIDB", cidb)
            .set("JID", jid);
        s.add_card("2")
            .set("LCIDPH", lc[0])
            .set("LCIDT", lc[1])
            .set("LCIDPS", lc[2])
            .set("DLCIDPH", dlc[0])
            .set("DLCIDT", dlc[1])
            .set("DLCIDPS", dlc[2]);
        keyword::CardBuilder c3 = s.add_card("3");
        keyword::CardBuilder c4 = s.add_card("4");
        const char* es[3] = {"ESPH", "EST", "ESPS"};
        const char* ns[3] = {"NSAPH", "NSAT", "NSAPS"};
        const char* ps[3] = {"PSAPH", "PSAT", "PSAPS"};
        for (int a = 0; a < 3; ++a) {
          if (st.stop_neg[a] == 0.0 && st.stop_pos[a] == 0.0) continue;
          c3.set(es[a], st.stop_stiffness);
          c4.set(ns[a], st.stop_neg[a]).set(ps[a], st.stop_pos[a]);
        }
      }
      ++jid;
    }

    // 1-D elements: one part, material and section per group.
    std::map<std::string, int> group_part;
    int next_pid = static_cast<int>(mesh.parts.size()) + 1;
    int vid = 1;
    const int sec_translation = next_secid++, sec_rotation = next_secid++;
    add_card(joints.add("SECTION_DISCRETE"), "1", {{"SECID", sec_translation}, {"DRO", 0}});
    add_card(joints.add("SECTION_DISCRETE"), "1", {{"SECID", sec_rotation}, {"DRO", 1}});
    struct Element {
      int eid, pid, n1, n2, vid;
    };
    std::vector<Element> discrete, beams;
    std::vector<std::pair<int, Vec3>> orientations;
    for (const LineElement& e : model.lines) {
      const bool beam = e.kind == LineElement::Kind::Beam6Dof || e.kind == LineElement::Kind::LoadCell;
      const std::string group = beam || e.kind == LineElement::Kind::Muscle ? e.name : e.group;
      int pid;
      auto it = group_part.find(group);
      if (it != group_part.end()) {
        pid = it->second;
      } else {
        pid = next_pid++;
        group_part[group] = pid;
        out.part_ids[group] = pid;
        const int mid = next_mid++;
        int secid = e.rotational ? sec_rotation : sec_translation;
        switch (e.kind) {
          case LineElement::Kind::Spring:
            if (!e.curve.empty()) {
              add_curve(joints, next_curve, e.curve, 1.0, group);
              add_card(joints.add("MAT_SPRING_NONLINEAR_ELASTIC"), "1", {{"MID", mid}, {"LCD", next_curve++}});
            } else {
              add_card(joints.add("MAT_SPRING_ELASTIC"), "1", {{"MID", mid}, {"K", e.value}});
            }
            break;
          case LineElement::Kind::Damper:
            add_card(joints.add("MAT_DAMPER_VISCOUS"), "1", {{"MID", mid}, {"DC", e.value}});
            break;
          case LineElement::Kind::Muscle: {
            Keyword& m = joints.add("MAT_SPRING_MUSCLE");
            // Passive: A = 0, the exponential passive law from LMAX and KSH (E).
            add_card(m, "1", {{"MID", mid}, {"L0", e.l0}, {"VMAX", 0.01 * e.l0}, {"SV", 1.0}, {"A", 0.0},
                              {"FMAX", e.fmax}, {"TL", 1.0}, {"TV", 1.0}});
            add_card(m, "2", {{"FPE", 0.0}, {"LMAX", 1.6}, {"KSH", 4.0}});
            break;
          }
          case LineElement::Kind::LoadCell:
          case LineElement::Kind::Beam6Dof: {
            secid = next_secid++;
            const int cid = frame_system(e.frame_nodes);
            Keyword& sec = joints.add("SECTION_BEAM");
            add_card(sec, "1", {{"SECID", secid}, {"ELFORM", 6}});
            add_card(sec, "2_discrete", {{"VOL", 100.0}, {"INER", 10.0}, {"CID", cid}});
            if (e.kind == LineElement::Kind::LoadCell) {
              add_card(joints.add("MAT_LINEAR_ELASTIC_DISCRETE_BEAM"), "1",
                       {{"MID", mid}, {"RO", 1e-6}, {"TKR", 100.0}, {"TKS", 100.0}, {"TKT", 100.0}, {"RKR", 1e5},
                        {"RKS", 1e5}, {"RKT", 1e5}});
            } else {
              int lc[6];
              for (int d = 0; d < 6; ++d) {
                add_curve(joints, next_curve, e.curves[d], 1.0, fmt::format("{} dof {}", e.name, d + 1));
                lc[d] = next_curve++;
              }
              Keyword& m = joints.add("MAT_GENERAL_NONLINEAR_6DOF_DISCRETE_BEAM");
              add_card(m, "1", {{"MID", mid}, {"RO", 1e-6}, {"DAMPF", 0.9}});
              add_card(m, "2", {{"LCIDTR", lc[0]}, {"LCIDTS", lc[1]}, {"LCIDTT", lc[2]}, {"LCIDRR", lc[3]},
                                {"LCIDRS", lc[4]}, {"LCIDRT", lc[5]}});
              for (const char* card : {"3", "4", "5", "6", "7", "8"}) m.add_card(card);
            }
            break;
          }
        }
        Keyword& part = joints.add("PART");
        part.add_card("heading").set("HEADING", group);
        part.add_card("1").set("PID", pid).set("SECID", secid).set("MID", mid);
      }
      if (beam) {
        const int eid = kBeamIdBase + static_cast<int>(beams.size()) + 1;
        beams.push_back({eid, pid, e.n1, e.n2, 0});
        out.line_element_ids[e.name] = eid;
      } else {
        const int eid = kDiscreteIdBase + static_cast<int>(discrete.size()) + 1;
        orientations.push_back({vid, e.direction});
        discrete.push_back({eid, pid, e.n1, e.n2, vid++});
        out.line_element_ids[e.name] = eid;
      }
    }
    for (const auto& [id, d] : orientations)
      joints.add("DEFINE_SD_ORIENTATION").add_card("1").set("VID", id).set("IOP", 0).set("XT", d.x()).set("YT", d.y()).set("ZT", d.z());
    if (!discrete.empty()) {
      Keyword& kw = joints.add("ELEMENT_DISCRETE");
      for (const Element& e : discrete)
        kw.add_card("1").set("EID", e.eid).set("PID", e.pid).set("N1", node_id(e.n1)).set("N2", node_id(e.n2)).set("VID", e.vid);
    }
    if (!beams.empty()) {
      Keyword& kw = joints.add("ELEMENT_BEAM");
      for (const Element& e : beams)
        kw.add_card("1").set("EID", e.eid).set("PID", e.pid).set("N1", node_id(e.n1)).set("N2", node_id(e.n2));
    }
  }

  // ---------------------------------------------------------------- sensors and output
  {
    int acc = 1;
    std::vector<std::pair<int, std::string>> history;
    for (const Sensor& s : model.sensors) {
      if (s.kind == "accelerometer") {
        sensors.add("ELEMENT_SEATBELT_ACCELEROMETER")
            .add_card("1")
            .set("SBACID", acc++)
            .set("NID1", node_id(s.nodes[0]))
            .set("NID2", node_id(s.nodes[1]))
            .set("NID3", node_id(s.nodes[2]));
        history.push_back({node_id(s.nodes[0]), s.name});
      } else if (s.kind == "history_node" && s.name != "head_cog") {
        history.push_back({node_id(s.nodes[0]), s.name});
      }
    }
    Keyword& hist = sensors.add("DATABASE_HISTORY_NODE_ID");
    for (const auto& [id, name] : history) hist.add_card("id").set("ID", id).set("HEADING", name);
    Keyword& beam_hist = sensors.add("DATABASE_HISTORY_BEAM_ID");
    for (const Sensor& s : model.sensors)
      if (s.kind == "load_cell") beam_hist.add_card("id").set("ID", out.line_element_ids.at(s.name)).set("HEADING", s.name);
    for (const char* db : {"DATABASE_NODOUT", "DATABASE_ELOUT", "DATABASE_JNTFORC", "DATABASE_RCFORC",
                           "DATABASE_DEFORC"})
      sensors.add(db).add_card("1").set("DT", 0.1);
  }

  // ---------------------------------------------------------------- main
  add_card(main.add("CONTROL_TERMINATION"), "1", {{"ENDTIM", 100.0}});
  add_card(main.add("CONTROL_TIMESTEP"), "1", {{"DTINIT", 0.0}, {"TSSFAC", 0.9}, {"DT2MS", 0.0}});
  add_card(main.add("CONTROL_ENERGY"), "1", {{"HGEN", 2}, {"RWEN", 2}, {"SLNTEN", 2}});
  // IGNORE = 1: initial penetrations are tolerated and tracked rather than removed by
  // moving nodes at t = 0, which would invert the small tetrahedra of the joint caps.
  Keyword& contact_control = main.add("CONTROL_CONTACT");
  for (const char* card : {"1", "2", "3"}) contact_control.add_card(card);
  contact_control.add_card("4").set("IGNORE", 1);
  add_card(main.add("DATABASE_GLSTAT"), "1", {{"DT", 0.1}});
  add_card(main.add("DATABASE_MATSUM"), "1", {{"DT", 0.1}});
  add_card(main.add("DATABASE_BINARY_D3PLOT"), "1", {{"DT", 1.0}});
  Keyword& include = main.add("INCLUDE");
  for (const char* f : {"nodes.k", "parts.k", "elements.k", "contacts.k", "joints.k", "sensors.k"})
    include.add_card("1").set("FILENAME", f);

  // One by one: a braced list would copy every deck (its elements are const).
  const std::pair<const char*, Deck*> files[] = {{"main.k", &main},         {"nodes.k", &nodes},
                                                 {"parts.k", &parts},       {"elements.k", &elements},
                                                 {"contacts.k", &contacts}, {"joints.k", &joints},
                                                 {"sensors.k", &sensors}};
  for (const auto& [name, deck] : files) out.files.emplace_back(name, std::move(*deck));
  return out;
}

}  // namespace hbm::body

namespace hbm::body {

keyword::Deck merged_deck(const ModelDecks& decks) {
  keyword::Deck all;
  for (const auto& [name, deck] : decks.files) {
    if (all.title.empty()) all.title = deck.title;
    for (const keyword::Keyword& kw : deck.keywords)
      if (kw.name != "INCLUDE") all.keywords.push_back(kw);
  }
  return all;
}

}  // namespace hbm::body
