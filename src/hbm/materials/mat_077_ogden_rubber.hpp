#pragma once
// *MAT_OGDEN_RUBBER (LS-DYNA law 77, option O): Ogden hyperelasticity with an optional
// Prony series and frequency-independent damping, for solids that give the element's
// deformation gradient F (one-point hexahedron ELFORM 1, tetrahedron ELFORM 10).
//
// Strain energy (LS-DYNA theory manual, material 77; Ogden 1972, Proc. R. Soc. A 326):
//   W = sum_i sum_j (mu_j / alpha_j) (lambda_bar_i^alpha_j - 1) + K (J - 1 - ln J),
//   lambda_bar_i the principal stretches of F_bar = J^(-1/3) F (eigenvalues of
//   b_bar = F_bar F_bar^T are lambda_bar_i^2), K = 2 G (1 + nu) / (3 (1 - 2 nu)),
//   G = 1/2 sum_j mu_j alpha_j the small-strain shear modulus (PR = nu).
// Cauchy stress (Holzapfel 2000, eqs. 6.194-6.199 with the isochoric split):
//   sigma = (1/J) sum_i tau_i n_i (x) n_i + K (1 - 1/J) I,
//   tau_i = sum_j mu_j (lambda_bar_i^alpha_j - 1/3 sum_k lambda_bar_k^alpha_j),
// n_i the eigenvectors of b_bar. The stress is a function of F alone, so it is objective
// by construction (the element's Jaumann rotation of the stored stress is overwritten).
// J is the element's volume ratio V / V0 (exact for any hexahedron, so the pressure work
// balances the nodal forces), F_bar uses det F of the element's F (block_io.hpp).
// Rate effects: the Prony series and G/SIGF damping of viscous_terms.hpp, added to the
// hyperelastic stress.
// Wave speed: c^2 = (K + 4/3 G_t) / rho0 with the tangent shear estimate
//   G_t = sum_i G_i + G + sum_j 1/2 |mu_j alpha_j| max_k lambda_bar_k^alpha_j,
// which is G0 + sum G_i at rest and follows the alpha-power stiffening in compression.
//
// Not supported (reported): N > 0 (curve fit SGL, SW, ST, LCID1, DATA, LCID2, BSTART,
// TRAMP), PR < 0 (Mullins effect, TBHYS), REF, VFLAG = 1, ELFORM 2 (compile refuses the
// law with selectively reduced hexahedra).

#include "hbm/materials/block_io.hpp"
#include "hbm/materials/law_input.hpp"
#include "hbm/materials/viscous_terms.hpp"

namespace hbm::materials {

struct OgdenRubberParams {
  int n_terms = 0;
  double mu[8] = {};
  double alpha[8] = {};
  double nu = 0.0;
  double shear = 0.0;  // G = 1/2 sum mu alpha
  double bulk = 0.0;   // K
  PronySeries prony;
  double damping_G = 0.0, damping_limit = 0.0;  // G, SIGF
  double density = 0.0;
  double wave_speed = 0.0;  // at rest, instantaneous moduli
  int n_history = 0;        // 6 per Prony term, 6 for G/SIGF

  int friction_row() const { return 6 * prony.n; }
};

OgdenRubberParams ogden_rubber_params(LawInput& input);

void ogden_rubber_update(const OgdenRubberParams& p, const BlockStrain& strain, BlockStress& stress, BlockHistory& history);

}  // namespace hbm::materials
