// *ELEMENT_BEAM (+ _ORIENTATION, _OFFSET) with *SECTION_BEAM ELFORM 1, 2, 3 and 6: sections,
// laws, orientation, lumped mass and rotational inertia, blocks. Rigid beams (*MAT_RIGID
// parts) are kept "as read" for compile_rigid_bodies.
//
// Section properties: ELFORM 2 takes A, ISS, ITT, J (0: ISS + ITT), SA (0: A); ELFORM 1
// computes them from TS1/TS2 (s size) and TT1/TT2 (t size) at the two ends (mean of the
// two; a blank end takes the other's): rectangle b = TS, h = TT (CST = 0), tube outer
// diameter TS, inner TT (CST = 1), and places the section integration points (QR 1: 1,
// 2: 2x2 Gauss, 3: 3x3 Gauss, 5: 4x4 Gauss for rectangles; 8 points on the mean-radius
// circle with r^2 = 2 I / A for tubes, so that A and I are exact).
// Lumped mass (rho A + NSM) L / 2 per node (discrete beams: rho VOL / 2, INER / 2).
// Rotational inertia per node: max(rho L (ISS + ITT)/2, m L^2/12) with m the node's
// share, so that bending and torsion do not set the step below L/c (docs/elements.md).
#include <cmath>
#include <map>

#include "hbm/model/compile_blocks.hpp"
#include "hbm/model/compile_structural.hpp"

namespace hbm::model {

namespace {

struct PartBeam {
  bool usable = false;
  bool rigid = false;
  BeamFormulation formulation = BeamFormulation::BelytschkoSchwer;
  int law = -1, section = -1;
};

struct PendingBeam {
  std::int32_t element = 0;
  Mat3 axes = Mat3::Identity();  // columns r, s, t at t = 0
  double length = 0.0;
  Vec3 w1 = Vec3::Zero(), w2 = Vec3::Zero();  // _OFFSET links N1 -> end 1, N2 -> end 2 (global)
};

// Columns r (along `chord`), s (from `guide`, else the global axis least aligned with r), t.
Mat3 beam_axes(const Vec3& chord, const Vec3& guide) {
  const double length = chord.norm();
  const Vec3 r = length > 0.0 ? Vec3(chord / length) : Vec3::UnitX();
  Vec3 sv = guide - guide.dot(r) * r;
  if (sv.norm() < 1e-8 * (guide.norm() + 1e-300)) {
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (std::fabs(r[j]) < std::fabs(r[k])) k = j;
    const Vec3 a = Vec3::Unit(k);
    sv = a - a.dot(r) * r;
  }
  sv.normalize();
  Mat3 axes;
  axes.col(0) = r;
  axes.col(1) = sv;
  axes.col(2) = r.cross(sv);
  return axes;
}

// Rectangle or tube properties and integration points.
void integrated_section(BeamSection& s, int cst, double ts, double tt, int qr) {
  if (cst == 1) {
    const double D = ts, d = tt;
    s.area = M_PI / 4.0 * (D * D - d * d);
    s.iss = s.itt = M_PI / 64.0 * (D * D * D * D - d * d * d * d);
    s.torsion = 2.0 * s.iss;
    const double r = s.area > 0.0 ? std::sqrt(2.0 * s.iss / s.area) : 0.0;
    s.n_points = 8;
    for (int i = 0; i < 8; ++i) {
      s.point_s[i] = r * std::cos(2.0 * M_PI * i / 8.0);
      s.point_t[i] = r * std::sin(2.0 * M_PI * i / 8.0);
      s.point_w[i] = s.area / 8.0;
    }
    return;
  }
  const double b = ts, h = tt;  // size along s and along t
  s.area = b * h;
  s.iss = b * h * h * h / 12.0;  // about s: fibres at distance t
  s.itt = h * b * b * b / 12.0;
  const double lo = std::min(b, h), hi = std::max(b, h);
  s.torsion = hi > 0.0 ? hi * lo * lo * lo * (1.0 / 3.0 - 0.21 * lo / hi * (1.0 - std::pow(lo / hi, 4) / 12.0)) : 0.0;
  static const double g1[1] = {0.0}, w1[1] = {2.0};
  static const double g2[2] = {-0.5773502691896257, 0.5773502691896257}, w2[2] = {1.0, 1.0};
  static const double g3[3] = {-0.7745966692414834, 0.0, 0.7745966692414834}, w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  static const double g4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double w4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const double* g = g2;
  const double* w = w2;
  int n = 2;
  if (qr == 1) g = g1, w = w1, n = 1;
  else if (qr == 3 || qr == 4) g = g3, w = w3, n = 3;
  else if (qr == 5) g = g4, w = w4, n = 4;
  s.n_points = n * n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int p = i * n + j;
      s.point_s[p] = 0.5 * b * g[i];
      s.point_t[p] = 0.5 * h * g[j];
      s.point_w[p] = 0.25 * s.area * w[i] * w[j];
    }
}

const keyword::Card* card_named(const keyword::Keyword& kw, std::size_t from, std::string_view prefix) {
  for (std::size_t i = from + 1; i < kw.n_cards(); ++i) {
    const std::string_view n = kw.cards[i].spec->name;
    if (n == "1" || n == "title") return nullptr;
    if (n.starts_with(prefix)) return &kw.cards[i];
  }
  return nullptr;
}

// Section and law of a beam part; false with an error when they cannot be used.
bool beam_part(StructuralContext& sc, PartIndex part_index, PartBeam& pb) {
  CompileContext& c = sc.c;
  Model& m = c.model;
  const Part& part = m.parts[part_index];
  std::size_t card = 0;
  const keyword::Keyword* kw = sc.section_of(part, "SECTION_BEAM", card);
  if (!kw) return false;
  const keyword::CardView c1 = kw->card(card);
  const std::int64_t secid = c1.integer("SECID");
  int elform = static_cast<int>(c1.integer("ELFORM"));
  if (elform == 0) elform = 1;
  BeamSection s;
  s.shear_factor = c1.blank("SHRF") || c1.real("SHRF") == 0.0 ? 1.0 : c1.real("SHRF");
  s.nsm = c1.real("NSM");
  const keyword::Card* raw2 = card_named(*kw, card, "2_");
  if (!raw2) {
    c.error(*kw, c1.line(), fmt::format("section {}: card 2 is missing", secid));
    return false;
  }
  const keyword::CardView c2(*kw, *raw2);
  if (c2.name() == "2_shape") {
    c.error(*kw, c2.line(), fmt::format("section {}: standard section shapes (STYPE) are not supported", secid), "STYPE");
    return false;
  }
  switch (elform) {
    case 1:
    case 11: {
      const auto mean = [](double a, double b) { return a > 0.0 && b > 0.0 ? 0.5 * (a + b) : std::max(a, b); };
      const int cst = static_cast<int>(std::lround(c1.real("CST")));
      const int qr = static_cast<int>(std::lround(c1.blank("QR/IRID") ? 2.0 : c1.real("QR/IRID")));
      if (cst != 0 && cst != 1)
        c.error(*kw, c1.line(), fmt::format("section {}: CST={} is not supported (0 and 1 are)", secid, cst), "CST");
      if (qr < 1 || qr > 5)
        c.warning(*kw, c1.line(), fmt::format("section {}: QR={} is not supported; 2x2 Gauss is used", secid, qr), "QR/IRID");
      integrated_section(s, cst, mean(c2.real("TS1"), c2.real("TS2")), mean(c2.real("TT1"), c2.real("TT2")),
                         qr < 1 || qr > 5 ? 2 : qr);
      pb.formulation = BeamFormulation::HughesLiu;
      if (elform == 11)
        c.warning(*kw, c1.line(), fmt::format("section {}: ELFORM 11 runs as Hughes-Liu ELFORM 1", secid), "ELFORM");
      break;
    }
    case 2:
    case 13:
      s.area = c2.real("A");
      s.iss = c2.real("ISS");
      s.itt = c2.real("ITT");
      s.torsion = c2.real("J") > 0.0 ? c2.real("J") : s.iss + s.itt;
      s.shear_area = c2.real("SA");
      pb.formulation = BeamFormulation::BelytschkoSchwer;
      if (elform == 13)
        c.warning(*kw, c1.line(), fmt::format("section {}: ELFORM 13 runs as Belytschko-Schwer ELFORM 2", secid),
                  "ELFORM");
      break;
    case 3:
      s.area = c2.real("A");
      pb.formulation = BeamFormulation::Truss;
      break;
    case 6:
      s.volume = c2.real("VOL");
      s.inertia = c2.real("INER");
      s.cid = c2.integer("CID");
      s.fixed_axes = s.cid != 0;
      s.cable_area = c2.real("CA");
      s.cable_offset = c2.real("OFFSET");
      pb.formulation = BeamFormulation::DiscreteBeam;
      break;
    default:
      c.error(*kw, c1.line(),
              fmt::format("section {}: ELFORM={} is not supported (1, 2, 3 and 6 are)", secid, elform), "ELFORM",
              std::to_string(elform));
      return false;
  }
  if (s.shear_area <= 0.0) s.shear_area = s.area;
  if (pb.formulation != BeamFormulation::DiscreteBeam && !part.rigid && !(s.area > 0.0)) {
    c.error(*kw, c1.line(), fmt::format("section {}: the cross-section area must be positive", secid), "A");
    return false;
  }
  c.echo("*SECTION_BEAM {}: ELFORM={} A={} ISS={} ITT={} J={} SA={} points={} VOL={} INER={} CID={}", secid, elform,
         s.area, s.iss, s.itt, s.torsion, s.shear_area, s.n_points, s.volume, s.inertia, s.cid);
  m.beams.sections.push_back(s);
  pb.section = static_cast<int>(m.beams.sections.size()) - 1;
  pb.rigid = part.rigid;
  if (pb.rigid) return true;

  // The law.
  std::size_t mcard = 0;
  const keyword::Keyword* mk = sc.material_of(part, mcard);
  if (!mk) return false;
  const keyword::CardView mc = mk->card(mcard);
  const std::string& base = mk->spec->name;
  BeamLaw law;
  law.material_id = mc.integer(0);
  law.density = mc.has("RO") ? mc.real("RO") : 0.0;
  const bool discrete = pb.formulation == BeamFormulation::DiscreteBeam;
  auto curve = [&](const keyword::CardView& cv, const char* field) {
    const std::int64_t id = std::llround(cv.real(field));
    if (id == 0) return CurveIndex{kNone};
    auto it = c.curve_index.find(id);
    if (it == c.curve_index.end()) {
      c.error(*mk, cv.line(), fmt::format("{} {} is not defined by any *DEFINE_CURVE card", field, id), field);
      return CurveIndex{kNone};
    }
    return it->second;
  };
  if (base == "MAT_ELASTIC" && !discrete) {
    law.kind = BeamLawKind::Elastic;
    law.E = mc.real("E");
    law.nu = mc.real("PR");
    law.G = law.E / (2.0 * (1.0 + law.nu));
    if (!(law.E > 0.0)) c.error(*mk, mc.line(), "field E must be positive", "E");
  } else if (base == "MAT_LINEAR_ELASTIC_DISCRETE_BEAM" && discrete) {
    law.kind = BeamLawKind::LinearDiscrete;
    const char* k[6] = {"TKR", "TKS", "TKT", "RKR", "RKS", "RKT"};
    const char* d[6] = {"TDR", "TDS", "TDT", "RDR", "RDS", "RDT"};
    const char* f[6] = {"FOR", "FOS", "FOT", "MOR", "MOS", "MOT"};
    for (std::size_t i = 0; i < mk->n_cards(); ++i) {
      const keyword::CardView cv = mk->card(i);
      for (int j = 0; j < 6; ++j) {
        if (cv.name() == "1") law.stiffness[j] = cv.real(k[j]);
        if (cv.name() == "2") law.damping[j] = cv.real(d[j]);
        if (cv.name() == "3") law.preload[j] = cv.real(f[j]);
      }
    }
  } else if (base == "MAT_GENERAL_NONLINEAR_6DOF_DISCRETE_BEAM" && discrete) {
    law.kind = BeamLawKind::Nonlinear6Dof;
    law.unload_kt = mc.real("KT");
    law.unload_kr = mc.real("KR");
    law.unload_option = static_cast<int>(mc.integer("UNLDOPT"));
    law.strain_input = mc.integer("IFLAG") == 1;
    law.damping[0] = mc.real("DAMPF");  // DAMPF, the same for all six directions
    if (law.unload_option != 0 && law.unload_option != 2)
      c.warning(*mk, mc.line(),
                fmt::format("UNLDOPT={} is not supported (0 and 2 are); the loading curves are used for unloading",
                            law.unload_option),
                "UNLDOPT");
    // OFFSET is reported by the reader (a Use::Unsupported field).
    for (std::size_t i = 0; i < mk->n_cards(); ++i) {
      const keyword::CardView cv = mk->card(i);
      for (int j = 0; j < 6; ++j) {
        if (cv.name() == "2") law.load[j] = curve(cv, cv.spec().fields[j].name.data());
        if (cv.name() == "3") law.unload[j] = curve(cv, cv.spec().fields[j].name.data());
        if (cv.name() == "4") law.damp_curve[j] = curve(cv, cv.spec().fields[j].name.data());
        if (cv.name() == "5") law.damp_scale[j] = curve(cv, cv.spec().fields[j].name.data());
        if (cv.name() == "6") law.fail_tension[j] = cv.real(j);
        if (cv.name() == "7") law.fail_compression[j] = cv.real(j);
        if (cv.name() == "8") law.initial[j] = cv.real(j);
      }
    }
    for (int j = 0; j < 6; ++j) law.stiffness[j] = curve_max_slope(m, law.load[j]);
    for (int j = 0; j < 3; ++j) law.stiffness[j] = std::max(law.stiffness[j], law.unload_kt);
    for (int j = 3; j < 6; ++j) law.stiffness[j] = std::max(law.stiffness[j], law.unload_kr);
  } else if (base == "MAT_CABLE_DISCRETE_BEAM" && discrete) {
    law.kind = BeamLawKind::Cable;
    law.E = mc.real("E");
    law.stress_curve = curve(mc, "LCID");
    law.preload_force = mc.real("F0");
    law.preload_hold = mc.real("TMAXF0");
    law.preload_ramp = mc.real("TRAMP");
    for (std::size_t i = 0; i < mk->n_cards(); ++i) {
      const keyword::CardView cv = mk->card(i);
      if (cv.name() != "2") continue;
      law.max_strain = cv.real("MXEPS");
      law.max_force = cv.real("MXFRC");
      // TSTART and FRACL0 are reported by the reader (Use::Unsupported fields).
    }
    if (!(s.cable_area > 0.0))
      c.error(*kw, c1.line(), fmt::format("section {}: *MAT_CABLE_DISCRETE_BEAM needs the cable area CA > 0", secid),
              "CA");
  } else {
    const std::string message =
        fmt::format("part {}: {} is not simulated on {} (beams run *MAT_ELASTIC and *MAT_RIGID; discrete beams "
                    "*MAT_066, *MAT_071 and *MAT_119)",
                    part.id.value, m.materials[part.material].keyword, discrete ? "discrete beams" : "beams");
    const std::string file = m.files.empty() ? "" : m.files[part.file];
    if (c.runnable) c.diag.error(file, part.line, "*PART", message);
    else c.diag.warning(file, part.line, "*PART", message);
    return false;
  }
  if (law.kind == BeamLawKind::Elastic || law.kind == BeamLawKind::Cable) {
    if (!(law.density > 0.0)) c.error(*mk, mc.line(), "field RO must be positive", "RO");
  }
  m.beams.laws.push_back(law);
  pb.law = static_cast<int>(m.beams.laws.size()) - 1;
  return true;
}

}  // namespace

void compile_beams(StructuralContext& sc) {
  CompileContext& c = sc.c;
  Model& m = c.model;
  BeamElements& bm = m.beams;
  std::map<PartIndex, PartBeam> parts;
  std::map<PartIndex, std::vector<PendingBeam>> groups;
  std::unordered_map<std::int64_t, char> seen;
  for (const keyword::Keyword& kw : c.deck.keywords) {
    if (!is(kw, "ELEMENT_BEAM")) continue;
    for (std::size_t i = 0; i < kw.n_cards(); ++i) {
      const keyword::CardView card = kw.card(i);
      if (card.name() != "1") continue;
      const std::int64_t eid = card.integer("EID");
      if (!seen.emplace(eid, 1).second) {
        c.error(kw, card.line(), fmt::format("beam element {} is defined twice", eid), "EID", std::to_string(eid));
        continue;
      }
      const PartIndex part = c.part(kw, card, "PID");
      const NodeIndex n1 = c.node(kw, card, "N1"), n2 = c.node(kw, card, "N2");
      if (part == kNone || n1 == kNone || n2 == kNone) continue;
      auto [it, fresh] = parts.emplace(part, PartBeam{});
      if (fresh) it->second.usable = beam_part(sc, part, it->second);
      const PartBeam& pb = it->second;
      if (!pb.usable) continue;
      const Vec3 x1(m.node_x0[3 * n1], m.node_x0[3 * n1 + 1], m.node_x0[3 * n1 + 2]);
      const Vec3 x2(m.node_x0[3 * n2], m.node_x0[3 * n2 + 1], m.node_x0[3 * n2 + 2]);
      const bool discrete = pb.formulation == BeamFormulation::DiscreteBeam;
      // _OFFSET: WX1..WZ2 in the global axes (LOCAL = 1) or in the axes of the nodes' chord
      // (LOCAL = 2, the default); ELFORM 1 and 2 only (their nodes carry rotations).
      Vec3 w1 = Vec3::Zero(), w2 = Vec3::Zero();
      bool local_offsets = true;
      for (std::size_t j = i + 1; j < kw.n_cards() && kw.card(j).name() != "1"; ++j) {
        const keyword::CardView oc = kw.card(j);
        if (oc.name() != "offset") continue;
        w1 = Vec3(oc.real("WX1"), oc.real("WY1"), oc.real("WZ1"));
        w2 = Vec3(oc.real("WX2"), oc.real("WY2"), oc.real("WZ2"));
        const std::int64_t local = card.integer("LOCAL");
        if (local != 1 && local != 2)
          c.error(kw, card.line(), fmt::format("beam element {}: LOCAL={} is not 1 or 2", eid, local), "LOCAL");
        local_offsets = local != 1;
        if ((w1.norm() > 0.0 || w2.norm() > 0.0) && pb.formulation != BeamFormulation::HughesLiu &&
            pb.formulation != BeamFormulation::BelytschkoSchwer) {
          c.warning(kw, oc.line(),
                    fmt::format("beam element {}: offsets of trusses and discrete beams are not supported and are "
                                "ignored",
                                eid),
                    "WX1");
          w1 = w2 = Vec3::Zero();
        }
      }
      const double length = (x2 + w2 - x1 - w1).norm();
      if (!discrete && !(length > 0.0)) {
        c.error(kw, card.line(), fmt::format("beam element {}: its nodes coincide (zero length needs ELFORM 6)", eid));
        continue;
      }
      // Orientation: N3, or the _ORIENTATION vector, gives s in the plane of r and it.
      Vec3 guide = Vec3::Zero();
      if (card.integer("N3") != 0) {
        const NodeIndex n3 = c.node(kw, card, "N3");
        if (n3 != kNone) guide = Vec3(m.node_x0[3 * n3], m.node_x0[3 * n3 + 1], m.node_x0[3 * n3 + 2]) - x1;
      }
      for (std::size_t j = i + 1; j < kw.n_cards() && kw.card(j).name() != "1"; ++j)
        if (kw.card(j).name() == "orientation")
          guide = Vec3(kw.card(j).real("VX"), kw.card(j).real("VY"), kw.card(j).real("VZ"));
      PendingBeam p;
      p.length = length;
      const BeamSection& section = bm.sections[pb.section];
      if (local_offsets && (w1.norm() > 0.0 || w2.norm() > 0.0)) {
        const Mat3 chord = beam_axes(x2 - x1, guide);
        w1 = chord * w1;
        w2 = chord * w2;
      }
      p.w1 = w1;
      p.w2 = w2;
      if (discrete && section.fixed_axes) {
        p.axes = Mat3::Identity();  // replaced by the CID axes in compile_structural_finish
      } else {
        p.axes = beam_axes(x2 + w2 - x1 - w1, guide);  // the frame of the beam's ends
      }
      p.element = add_two_node_element(bm, eid, part, n1, n2);
      if (pb.rigid) {
        const double rho = m.materials[m.parts[part].material].density;
        bm.rigid_mass.push_back((rho * section.area + section.nsm) * length);
        continue;
      }
      bm.rigid_mass.push_back(0.0);
      // Lumped mass and rotational inertia.
      const BeamLaw& law = bm.laws[pb.law];
      double half = 0.0, inertia = 0.0;
      if (discrete) {
        const double volume = section.volume > 0.0 ? section.volume : section.cable_area * length;
        half = 0.5 * law.density * volume;
        inertia = 0.5 * section.inertia;
      } else {
        half = 0.5 * (law.density * section.area + section.nsm) * length;
        if (pb.formulation != BeamFormulation::Truss)
          inertia = std::max(0.5 * law.density * length * (section.iss + section.itt), half * length * length / 12.0);
      }
      m.node_mass[n1] += half;
      m.node_mass[n2] += half;
      if (pb.formulation != BeamFormulation::Truss && law.kind != BeamLawKind::Cable) {
        sc.inertia[n1] += inertia;
        sc.inertia[n2] += inertia;
        sc.rotational = true;
      }
      groups[part].push_back(p);
    }
  }
  for (const auto& [part, elements] : groups) {
    const PartBeam& pb = parts[part];
    BeamBlock prototype;
    prototype.formulation = pb.formulation;
    prototype.part = part;
    prototype.law = pb.law;
    prototype.section = pb.section;
    pack_blocks(prototype, elements, bm, [&](BeamBlock& block, int l, const PendingBeam& e) {
      const NodeIndex n1 = bm.nodes[2 * e.element], n2 = bm.nodes[2 * e.element + 1];
      block.conn[0][l] = n1;
      block.conn[1][l] = n2;
      block.length0[l] = e.length;
      const Vec3 d(m.node_x0[3 * n2] - m.node_x0[3 * n1], m.node_x0[3 * n2 + 1] - m.node_x0[3 * n1 + 1],
                   m.node_x0[3 * n2 + 2] - m.node_x0[3 * n1 + 2]);
      const Vec3 local = e.axes.transpose() * d;
      for (int a = 0; a < 3; ++a) {
        block.offset0[a][l] = local[a];
        for (int k = 0; k < 3; ++k) block.axes0[a][k][l] = e.axes(k, a);
        block.end_offset0[a][l] = e.w1[a];
        block.end_offset0[3 + a][l] = e.w2[a];
      }
      if (l < block.n && (e.w1.norm() > 0.0 || e.w2.norm() > 0.0)) block.has_end_offsets = true;
    });
  }
}

}  // namespace hbm::model
