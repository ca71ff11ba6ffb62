// The solid material laws of materials/mat_<number>_*.hpp: one *MAT keyword -> Material
// (parameters checked, initial wave speed and moduli, history size, listing echo), and
// the initial-geometry gradients b0 / V0 of the blocks whose law takes F.
//
// A law's parameter messages are kept until the elements are known and reported only when
// a deformable solid part uses the material: *MAT_NULL and *MAT_PIECEWISE_LINEAR_PLASTICITY
// also serve shells and beams, whose compile reads the card again with its own checks.
#include <algorithm>
#include <cmath>

#include "hbm/core/hex_geometry.hpp"
#include "hbm/core/stable_step.hpp"
#include "hbm/materials/law_input.hpp"
#include "hbm/model/compile_context.hpp"
#include "hbm/model/compile_material.hpp"

namespace hbm::model {

namespace {

void set_moduli(Material& mat, double bulk, double shear, double wave_speed) {
  mat.bulk_modulus = bulk;
  mat.shear_modulus = shear;
  mat.wave_speed = wave_speed;
  mat.step_factor = solid_step_factor(bulk, shear);
}

}  // namespace

bool compile_material_law(CompileContext& c, const keyword::Keyword& kw, const std::string& base) {
  static const char* const kLaws[] = {"MAT_VISCOELASTIC", "MAT_NULL", "MAT_PIECEWISE_LINEAR_PLASTICITY",
                                      "MAT_LOW_DENSITY_FOAM", "MAT_OGDEN_RUBBER", "MAT_FU_CHANG_FOAM",
                                      "MAT_SIMPLIFIED_RUBBER/FOAM"};
  if (std::find(std::begin(kLaws), std::end(kLaws), base) == std::end(kLaws)) return false;
  const keyword::Card* raw = kw.find_card("1");
  if (!raw) return true;
  const keyword::CardView card(kw, *raw);
  Model& m = c.model;
  Material mat;
  mat.id = MaterialId(card.integer("MID"));
  mat.title = kw.title();
  mat.keyword = "*" + base;
  mat.density = card.real("RO");
  if (!(mat.density > 0.0))
    c.error(kw, card.line(), fmt::format("material {}: field RO: {} must be positive", mat.id.value, mat.density), "RO");

  Diagnostics messages(c.diag.strict());
  const materials::CurveLibrary library{&m.curves, &c.curve_index, &m.tables, &c.table_index};
  materials::LawInput in(kw, c.file(kw), mat.density, messages, library);
  const double rho = mat.density;
  if (base == "MAT_VISCOELASTIC") {
    auto p = materials::viscoelastic_params(in);
    mat.law = MaterialLaw::Viscoelastic;
    set_moduli(mat, p.bulk, p.G0, p.wave_speed);
    mat.n_history = p.n_history;
    c.echo("*MAT_VISCOELASTIC {}: RO={} BULK={} G0={} GI={} BETA={} (c={})", mat.id.value, rho, p.bulk, p.G0, p.GI,
           p.beta, p.wave_speed);
    mat.params = p;
  } else if (base == "MAT_NULL") {
    auto p = materials::null_params(in);
    mat.law = MaterialLaw::Null;
    if (p.E > 0.0) {
      mat.bulk_modulus = p.E / (3.0 * (1.0 - 2.0 * p.nu));
      mat.shear_modulus = 0.0;
    }
    mat.n_history = p.n_history;
    c.echo("*MAT_NULL {}: RO={} MU={} YM={} PR={} (no stress but viscosity; YM/PR contact stiffness only)",
           mat.id.value, rho, p.viscosity, p.E, p.nu);
    mat.params = p;
  } else if (base == "MAT_PIECEWISE_LINEAR_PLASTICITY") {
    auto p = materials::piecewise_linear_plasticity_params(in);
    mat.law = MaterialLaw::PiecewiseLinearPlasticity;
    set_moduli(mat, p.bulk, p.G, p.wave_speed);
    mat.n_history = p.n_history;
    c.echo("*MAT_PIECEWISE_LINEAR_PLASTICITY {}: RO={} E={} PR={} SIGY={} Ep={} curve={} C={} P={} FAIL={} (c={})",
           mat.id.value, rho, p.E, p.nu, p.tabulated ? p.curve.y.front() : p.yield, p.hardening, p.tabulated, p.C,
           p.P, p.fail, p.wave_speed);
    mat.params = p;
  } else if (base == "MAT_LOW_DENSITY_FOAM") {
    auto p = materials::low_density_foam_params(in);
    mat.law = MaterialLaw::LowDensityFoam;
    set_moduli(mat, p.modulus / 3.0, p.modulus / 2.0, p.wave_speed);
    mat.step_factor = 1.0;  // zero Poisson's ratio
    mat.uses_deformation_gradient = true;
    mat.bulk_viscosity = p.bulk_viscosity;
    mat.n_history = p.n_history;
    c.echo("*MAT_LOW_DENSITY_FOAM {}: RO={} E={} TC={} HU={} BETA={} DAMP={} SHAPE={} FAIL={} BVFLAG={} ED={} "
           "BETA1={} (modulus {}, c={})",
           mat.id.value, rho, p.E, p.TC, p.HU, p.BETA, p.DAMP, p.SHAPE, p.fail, p.bulk_viscosity, p.ED, p.BETA1,
           p.modulus, p.wave_speed);
    mat.params = std::move(p);
  } else if (base == "MAT_OGDEN_RUBBER") {
    auto p = materials::ogden_rubber_params(in);
    mat.law = MaterialLaw::OgdenRubber;
    const double g_instant = p.shear + p.prony.sum_G() + p.damping_G;
    set_moduli(mat, p.bulk, g_instant, p.wave_speed);
    mat.uses_deformation_gradient = true;
    mat.n_history = p.n_history;
    std::string terms, prony;
    for (int j = 0; j < p.n_terms; ++j) terms += fmt::format(" MU{}={} ALPHA{}={}", j + 1, p.mu[j], j + 1, p.alpha[j]);
    for (int i = 0; i < p.prony.n; ++i) prony += fmt::format(" G{}={} BETA{}={}", i + 1, p.prony.G[i], i + 1, p.prony.beta[i]);
    c.echo("*MAT_OGDEN_RUBBER {}: RO={} PR={}{}{} G={} SIGF={} (G0={} K={} c={})", mat.id.value, rho, p.nu, terms,
           prony, p.damping_G, p.damping_limit, p.shear, p.bulk, p.wave_speed);
    mat.params = p;
  } else if (base == "MAT_FU_CHANG_FOAM") {
    auto p = materials::fu_chang_foam_params(in);
    mat.law = MaterialLaw::FuChangFoam;
    set_moduli(mat, p.modulus / 3.0, p.modulus / 2.0, p.wave_speed);
    mat.step_factor = 1.0;
    mat.uses_deformation_gradient = true;
    mat.bulk_viscosity = p.bulk_viscosity;
    mat.n_history = p.n_history;
    std::string rates;
    for (int r = 0; r < p.n_rates; ++r) rates += fmt::format("{}{}", r ? "," : "", p.rates[r]);
    c.echo("*MAT_FU_CHANG_FOAM {}: RO={} E={} TC={} FAIL={} DAMP={} rates=[{}] BVFLAG={} SFLAG={} RFLAG={} TFLAG={} "
           "SRAF={} HU={} SHAPE={} (modulus {}, c={})",
           mat.id.value, rho, p.E, p.TC, p.fail, p.DAMP, rates, p.bulk_viscosity, p.sflag, p.rflag, p.tflag, p.sraf,
           p.HU, p.SHAPE, p.modulus, p.wave_speed);
    mat.params = std::move(p);
  } else {
    auto p = materials::simplified_rubber_params(in);
    mat.law = MaterialLaw::SimplifiedRubber;
    set_moduli(mat, p.bulk, p.shear + p.prony.sum_G() + p.damping_G, p.wave_speed);
    mat.uses_deformation_gradient = true;
    mat.n_history = p.n_history;
    c.echo("*MAT_SIMPLIFIED_RUBBER/FOAM {}: RO={} KM={} MU={} G={} SIGF={} Prony terms={} (G0={} c={})",
           mat.id.value, rho, p.bulk, p.damping, p.damping_G, p.damping_limit, p.prony.n, p.shear, p.wave_speed);
    mat.params = std::move(p);
  }
  if (messages.has_errors()) mat.law = MaterialLaw::Unsupported;  // reported if a solid part uses it

  auto [it, inserted] = c.material_index.emplace(mat.id.value, static_cast<MaterialIndex>(m.materials.size()));
  if (!inserted) {
    c.error(kw, card.line(), fmt::format("material {} is defined twice", mat.id.value), "MID",
            std::to_string(mat.id.value));
    return true;
  }
  if (!messages.items().empty()) c.material_messages.emplace_back(it->second, std::move(messages));
  m.materials.push_back(std::move(mat));
  return true;
}

void compile_reference_gradients(CompileContext& c) {
  Model& m = c.model;
  std::vector<char> used(m.materials.size(), 0);
  for (const SolidBlock& block : m.solid_blocks) used[block.material] = 1;
  // The deferred parameter messages of materials that deformable solids use.
  for (const auto& [material, messages] : c.material_messages)
    if (used[material]) c.diag.append(messages);
  for (SolidBlock& block : m.solid_blocks) {
    const Material& mat = m.materials[block.material];
    if (!mat.uses_deformation_gradient) continue;
    if (block.formulation == SolidFormulation::HexSelectiveReduced) {
      const Part& part = m.parts[block.part];
      const std::string message =
          fmt::format("part {}: {} (material {}) needs the deformation gradient, which ELFORM 2 does not provide "
                      "yet; use ELFORM 1",
                      part.id.value, mat.keyword, mat.id.value);
      const std::string file = m.files.empty() ? "" : m.files[part.file];
      if (c.runnable) c.diag.error(file, part.line, "*PART", message);
      else c.diag.warning(file, part.line, "*PART", message);
      continue;
    }
    // The one-point hexahedron integrates its F from its velocity gradient (solid_hex8.cpp);
    // the tetrahedron's F is exact from b0 / V0 per corner and lane, [3][4][W].
    if (block.formulation != SolidFormulation::TetOnePoint) continue;
    block.gradient0.assign(3 * 4 * static_cast<std::size_t>(kBlockWidth), 0.0);
    for (int l = 0; l < kBlockWidth; ++l) {
      double x[3][4], b[3][4];
      for (int I = 0; I < 4; ++I)
        for (int k = 0; k < 3; ++k) x[k][I] = m.node_x0[3 * block.conn[I][l] + k];
      const double volume = tet_gradients(x, b);
      for (int k = 0; k < 3; ++k)
        for (int I = 0; I < 4; ++I)
          block.gradient0[(static_cast<std::size_t>(k) * 4 + I) * kBlockWidth + l] = b[k][I] / volume;
    }
  }
}

std::optional<Material> compile_material(const keyword::Deck& deck, std::int64_t id, Diagnostics& diag,
                                         std::string* listing) {
  Model model;
  model.files = deck.files;
  CompileContext c{deck, diag, model};
  compile_curves(c);
  compile_tables(c);
  compile_materials_sections(c);
  for (const auto& [material, messages] : c.material_messages)
    if (model.materials[material].id.value == id) diag.append(messages);
  if (listing) *listing = c.listing;
  auto it = c.material_index.find(id);
  if (it == c.material_index.end()) {
    diag.error(deck.files.empty() ? "" : deck.files[0], 0, "*MAT", fmt::format("material {} is not defined", id));
    return std::nullopt;
  }
  if (diag.has_errors()) return std::nullopt;
  return model.materials[it->second];
}

}  // namespace hbm::model
