// *ELEMENT_DISCRETE with *SECTION_DISCRETE and the spring/damper laws S01, S02, S04,
// S05, S06, S08, S15: laws per part, element checks and blocks. Discrete elements have no
// mass of their own (as in LS-DYNA): their nodes take it from other elements or
// *ELEMENT_MASS.
#include <cmath>
#include <map>

#include "hbm/materials/mat_springs.hpp"
#include "hbm/model/compile_blocks.hpp"
#include "hbm/model/compile_structural.hpp"

namespace hbm::model {

namespace {

struct PendingDiscrete {
  std::int32_t element = 0;  // index into DiscreteElements "as read"
  double scale = 1.0, offset = 0.0, length0 = 0.0;
  Vec3 axis = Vec3::UnitX();
  bool fixed_axis = false;   // VID: along a fixed vector
};

// *DEFINE_SD_ORIENTATION by VID: IOP 0 the vector XT, YT, ZT; IOP 2 the direction from
// NID1 to NID2 at t = 0 (both fixed in space). IOP 1 and 3 (the axis projected onto a
// plane) are reported and the element acts along its nodes.
std::unordered_map<std::int64_t, Vec3> sd_orientations(CompileContext& c) {
  std::unordered_map<std::int64_t, Vec3> out;
  const Model& m = c.model;
  for (const keyword::Keyword& kw : c.deck.keywords) {
    if (!is(kw, "DEFINE_SD_ORIENTATION")) continue;
    for (std::size_t i = 0; i < kw.n_cards(); ++i) {
      const keyword::CardView card = kw.card(i);
      if (card.name() != "1") continue;
      const std::int64_t vid = card.integer("VID");
      const std::int64_t iop = card.integer("IOP");
      Vec3 v = Vec3::Zero();
      if (iop == 0) {
        v = Vec3(card.real("XT"), card.real("YT"), card.real("ZT"));
      } else if (iop == 2) {
        const NodeIndex a = c.node(kw, card, "NID1"), b = c.node(kw, card, "NID2");
        if (a == kNone || b == kNone) continue;
        v = Vec3(m.node_x0[3 * b] - m.node_x0[3 * a], m.node_x0[3 * b + 1] - m.node_x0[3 * a + 1],
                 m.node_x0[3 * b + 2] - m.node_x0[3 * a + 2]);
      } else {
        c.warning(kw, card.line(),
                  fmt::format("orientation {}: IOP={} is not supported (0 and 2 are); its springs act along their "
                              "nodes",
                              vid, iop),
                  "IOP", std::to_string(iop));
        continue;
      }
      if (!(v.norm() > 0.0)) {
        c.error(kw, card.line(), fmt::format("orientation {}: the vector is zero", vid), "XT");
        continue;
      }
      out[vid] = v.normalized();
    }
  }
  return out;
}

// The law of a discrete part from its *MAT_ and *SECTION_DISCRETE cards; -1 on error.
int discrete_law(StructuralContext& sc, PartIndex part_index) {
  CompileContext& c = sc.c;
  Model& m = c.model;
  const Part& part = m.parts[part_index];
  std::size_t section_card = 0, material_card = 0;
  const keyword::Keyword* section = sc.section_of(part, "SECTION_DISCRETE", section_card);
  const keyword::Keyword* material = sc.material_of(part, material_card);
  if (!section || !material) return -1;
  SpringLaw law;
  if (!materials::spring_law(*material, material->card(material_card), c.curve_index, m.curves, c.file(*material), c.diag,
                             law))
    return -1;
  const keyword::CardView s = section->card(section_card);
  law.torsional = s.integer("DRO") == 1;
  law.kd = s.real("KD");
  law.v0 = s.real("V0");
  law.clearance = s.real("CL");
  law.fail_deflection = s.real("FD");
  if (law.kd != 0.0 && !(law.v0 > 0.0))
    c.error(*section, s.line(), fmt::format("section {}: KD is given, so V0 must be positive", s.integer("SECID")),
            "V0");
  if (const keyword::Card* raw = StructuralContext::next_card(*section, section_card, "2")) {
    const keyword::CardView s2(*section, *raw);
    law.compression_limit = s2.real("CDL");
    law.tension_limit = s2.real("TDL");
  }
  if (law.torsional) sc.rotational = true;
  m.discretes.laws.push_back(law);
  c.echo("discrete part {}: {} MID={} DRO={} K={} C={} KD={} V0={} CL={} FD={}", part.id.value,
         materials::spring_law_name(law.kind), law.material_id, law.torsional ? 1 : 0, law.stiffness, law.damping,
         law.kd, law.v0, law.clearance, law.fail_deflection);
  return static_cast<int>(m.discretes.laws.size()) - 1;
}

}  // namespace

void compile_discrete(StructuralContext& sc) {
  CompileContext& c = sc.c;
  Model& m = c.model;
  DiscreteElements& d = m.discretes;
  std::map<PartIndex, int> part_law;
  std::map<PartIndex, std::vector<PendingDiscrete>> groups;
  std::unordered_map<std::int64_t, char> seen;
  const auto orientations = sd_orientations(c);
  for (const keyword::Keyword& kw : c.deck.keywords) {
    if (!is(kw, "ELEMENT_DISCRETE")) continue;
    for (std::size_t i = 0; i < kw.n_cards(); ++i) {
      const keyword::CardView card = kw.card(i);
      const std::int64_t eid = card.integer("EID");
      if (!seen.emplace(eid, 1).second) {
        c.error(kw, card.line(), fmt::format("discrete element {} is defined twice", eid), "EID", std::to_string(eid));
        continue;
      }
      const PartIndex part = c.part(kw, card, "PID");
      const NodeIndex n1 = c.node(kw, card, "N1");
      const NodeIndex n2 = c.node(kw, card, "N2");
      if (part == kNone || n1 == kNone || n2 == kNone) continue;
      auto [it, fresh] = part_law.emplace(part, -1);
      if (fresh) it->second = discrete_law(sc, part);
      if (it->second < 0) continue;
      const SpringLaw& law = d.laws[it->second];
      const Vec3 x1(m.node_x0[3 * n1], m.node_x0[3 * n1 + 1], m.node_x0[3 * n1 + 2]);
      const Vec3 x2(m.node_x0[3 * n2], m.node_x0[3 * n2 + 1], m.node_x0[3 * n2 + 2]);
      PendingDiscrete p;
      p.length0 = (x2 - x1).norm();
      if (p.length0 > 0.0) p.axis = (x2 - x1) / p.length0;
      if (!law.torsional && n1 == n2) {
        c.error(kw, card.line(), fmt::format("discrete element {}: N1 = N2 is not allowed for a translational spring", eid));
        continue;
      }
      if (!law.torsional && law.kind != SpringLawKind::Muscle && p.length0 == 0.0 && card.integer("VID") == 0 &&
          law.kind != SpringLawKind::Viscous && law.kind != SpringLawKind::NonlinearViscous)
        c.warning(kw, card.line(),
                  fmt::format("discrete element {}: its nodes coincide, so the spring acts along x until they separate",
                              eid));
      if (const std::int64_t vid = card.integer("VID"); vid != 0) {
        auto o = orientations.find(vid);
        if (o == orientations.end()) {
          c.error(kw, card.line(), fmt::format("VID {} is not a usable *DEFINE_SD_ORIENTATION", vid), "VID");
          continue;
        }
        p.axis = o->second;
        p.fixed_axis = true;
        p.length0 = (x2 - x1).dot(p.axis);
      }
      p.scale = card.blank("S") || card.real("S") == 0.0 ? 1.0 : card.real("S");
      p.offset = card.real("OFFSET");
      p.element = add_two_node_element(d, eid, part, n1, n2);
      groups[part].push_back(p);
    }
  }
  for (const auto& [part, elements] : groups) {
    DiscreteBlock prototype;
    prototype.part = part;
    prototype.law = part_law[part];
    pack_blocks(prototype, elements, d, [&](DiscreteBlock& block, int l, const PendingDiscrete& e) {
      block.conn[0][l] = d.nodes[2 * e.element];
      block.conn[1][l] = d.nodes[2 * e.element + 1];
      block.scale[l] = e.scale;
      block.offset[l] = e.offset;
      block.length0[l] = e.length0;
      for (int k = 0; k < 3; ++k) block.axis0[k][l] = e.axis[k];
      block.fixed_axis[l] = e.fixed_axis ? 1 : 0;
    });
  }
}

}  // namespace hbm::model
