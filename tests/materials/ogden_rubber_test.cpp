// *MAT_OGDEN_RUBBER against closed-form answers:
// - uniaxial, equibiaxial and simple shear nominal stresses of the incompressible Ogden
//   solid (Ogden 1972; Holzapfel 2000 section 6.5) within 1 % for PR = 0.4999 and four
//   parameter sets (materials.md: Naseri adipose, VIVA+ muscle, Hybrid III scalp; Ogden's
//   three-term fit of Treloar's rubber data);
// - objectivity: a pre-stressed element turned rigidly (in one go, and step by step with the
//   Prony stresses following the Jaumann rate) keeps its rotated stress;
// - Prony relaxation after a fast shear ramp follows the exact linear viscoelastic answer
//   G_inf + sum G_i (exp(beta_i t_r) - 1) / (beta_i t_r) exp(-beta_i t) within 1 %.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deck_fixture.hpp"
#include "hbm/elements/solid_kernel.hpp"
#include "hbm/model/state.hpp"
#include "material_fixture.hpp"

namespace hbm {
namespace {

using solver::DriveMode;

struct OgdenSet {
  const char* name;
  std::vector<double> mu, alpha;
  double uniaxial_low, uniaxial_high, biaxial_low, biaxial_high, shear_high;
};

const std::vector<OgdenSet>& sets() {
  static const std::vector<OgdenSet> s = {
      // With ALPHA = 20 (and 8) the stress grows so fast that at nu = 0.4999 the bulk
      // modulus from the small-strain shear modulus no longer holds J near 1 at large
      // stretch: the ranges stop where the incompressible closed form still applies
      // (DeviationBeyondShrinksWithCompressibility shows why).
      {"naseri_adipose", {3.5e-8}, {20.0}, -0.4, 0.25, -0.08, 0.25, 1.0},
      {"viva_muscle", {8.0e-7}, {8.0}, -0.5, 0.6, -0.2, 0.4, 1.5},
      {"hybrid3_scalp", {3.18e-4, -4.01e-4}, {1.492, -3.316}, -0.5, 1.0, -0.3, 0.6, 2.0},
      {"treloar_rubber", {0.63, 0.0012, -0.01}, {1.3, 5.0, -2.0}, -0.5, 2.0, -0.3, 1.0, 2.0},
  };
  return s;
}

std::string ogden_card(const OgdenSet& set, double pr, const std::string& prony = "") {
  std::string mu, alpha;
  for (std::size_t j = 0; j < set.mu.size(); ++j) {
    mu += fmt::format("{:10.4g}", set.mu[j]);
    alpha += fmt::format("{:10.4g}", set.alpha[j]);
  }
  return fmt::format("*MAT_OGDEN_RUBBER\n         1    1.0E-6{:10.7g}\n{}\n{}\n{}", pr, mu, alpha, prony);
}

double uniaxial(const OgdenSet& s, double lambda) {
  double p = 0.0;
  for (std::size_t j = 0; j < s.mu.size(); ++j)
    p += s.mu[j] * (std::pow(lambda, s.alpha[j] - 1.0) - std::pow(lambda, -0.5 * s.alpha[j] - 1.0));
  return p;
}
double biaxial(const OgdenSet& s, double lambda) {
  double p = 0.0;
  for (std::size_t j = 0; j < s.mu.size(); ++j)
    p += s.mu[j] * (std::pow(lambda, s.alpha[j] - 1.0) - std::pow(lambda, -2.0 * s.alpha[j] - 1.0));
  return p;
}
double shear(const OgdenSet& s, double gamma) {
  const double l = 0.5 * gamma + std::sqrt(1.0 + 0.25 * gamma * gamma);
  double d = 0.0;
  for (std::size_t j = 0; j < s.mu.size(); ++j) d += s.mu[j] * (std::pow(l, s.alpha[j]) - std::pow(l, -s.alpha[j]));
  return d / (l + 1.0 / l);
}

double worst_error(const model::Material& m, DriveMode mode, double strain, double (*exact)(const OgdenSet&, double),
                   const OgdenSet& set, bool stretch_argument) {
  const auto points = test::drive(m, mode, strain, 1e-3, 400);
  double worst = 0.0;
  for (const auto& p : points) {
    if (std::fabs(p.strain) < 0.02) continue;
    const double expected = exact(set, stretch_argument ? 1.0 + p.strain : p.strain);
    worst = std::max(worst, std::fabs(p.stress - expected) / std::fabs(expected));
  }
  return worst;
}

void expect_path(const model::Material& m, DriveMode mode, double strain, double (*exact)(const OgdenSet&, double),
                 const OgdenSet& set, bool stretch_argument) {
  const double worst = worst_error(m, mode, strain, exact, set, stretch_argument);
  EXPECT_LT(worst, 0.01) << set.name << " " << solver::drive_mode_name(mode) << " to " << strain;
  ::testing::Test::RecordProperty(fmt::format("{}_{}_{}", set.name, solver::drive_mode_name(mode), strain), fmt::format("{:.3g}", worst));
}

TEST(OgdenRubber, ClosedFormIncompressibleResponses) {
  for (const OgdenSet& set : sets()) {
    const model::Material m = test::material_from(ogden_card(set, 0.4999));
    ASSERT_EQ(m.law, model::MaterialLaw::OgdenRubber);
    expect_path(m, DriveMode::Uniaxial, set.uniaxial_low, uniaxial, set, true);
    expect_path(m, DriveMode::Uniaxial, set.uniaxial_high, uniaxial, set, true);
    expect_path(m, DriveMode::Biaxial, set.biaxial_low, biaxial, set, true);
    expect_path(m, DriveMode::Biaxial, set.biaxial_high, biaxial, set, true);
    expect_path(m, DriveMode::Shear, set.shear_high, shear, set, false);
  }
}

// Beyond those ranges the gap to the incompressible answer is the compressibility: it
// shrinks in proportion to 1 - 2 nu (ten times smaller for nu = 0.49999).
TEST(OgdenRubber, DeviationBeyondShrinksWithCompressibility) {
  const OgdenSet& set = sets()[0];
  for (auto [mode, strain] : {std::pair{DriveMode::Uniaxial, 0.4}, std::pair{DriveMode::Biaxial, -0.1}}) {
    auto (*exact)(const OgdenSet&, double) = mode == DriveMode::Uniaxial ? uniaxial : biaxial;
    const double e4 = worst_error(test::material_from(ogden_card(set, 0.4999)), mode, strain, exact, set, true);
    const double e5 = worst_error(test::material_from(ogden_card(set, 0.49999)), mode, strain, exact, set, true);
    EXPECT_GT(e4, 0.01) << solver::drive_mode_name(mode);
    EXPECT_LT(e5, 0.15 * e4) << solver::drive_mode_name(mode);
  }
}

TEST(OgdenRubber, CompileDerivesModuliAndReportsUnsupportedForms) {
  const model::Material m = test::material_from(ogden_card(sets()[0], 0.49998, "    8.0E-7     0.006\n    1.8E-6      0.05\n"));
  const auto& p = std::get<materials::OgdenRubberParams>(m.params);
  EXPECT_DOUBLE_EQ(p.shear, 0.5 * 3.5e-8 * 20.0);
  // 1 - 2 nu = 4e-5 is formed by cancellation, so the two evaluations agree to ~1e-11.
  EXPECT_NEAR(p.bulk, 2.0 * p.shear * 1.49998 / (3.0 * 0.00004), 1e-9 * p.bulk);
  EXPECT_EQ(p.prony.n, 2);
  EXPECT_EQ(m.n_history, 12);
  EXPECT_NEAR(m.shear_modulus, p.shear + 8.0e-7 + 1.8e-6, 1e-18);
  EXPECT_NEAR(m.wave_speed, std::sqrt((p.bulk + 4.0 / 3.0 * m.shear_modulus) / 1e-6), 1e-9);
  EXPECT_LT(m.step_factor, 0.9);
  // The curve fit (N > 0) is refused with the card's line and field.
  Diagnostics diag;
  const auto deck = keyword::read_deck_text(R"(*KEYWORD
*MAT_OGDEN_RUBBER
         7    1.0E-6    0.4999         2
       10.        2.        1.       501        1.
*END
)", "fit.k", diag);
  EXPECT_FALSE(model::compile_material(deck, 7, diag));
  EXPECT_TRUE(diag.contains("fit.k:3: error: *MAT_OGDEN_RUBBER: N=2: the test-data curve fit is not supported"))
      << diag.format_all();
}

// A hexahedron with jittered corners; x = F X for the given F.
struct Element {
  model::Model model;
  model::State state;
  explicit Element(const std::string& material, unsigned seed, bool tet = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    const double corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    std::string deck = "*KEYWORD\n*NODE\n";
    for (int I = 0; I < 8; ++I)
      deck += fmt::format("{:8d}{:16.10f}{:16.10f}{:16.10f}\n", I + 1, 2.0 * corner[I][0] + jitter(rng),
                          1.5 * corner[I][1] + jitter(rng), corner[I][2] + jitter(rng));
    deck += tet ? "*ELEMENT_SOLID\n       1       1       1       2       4       5       5       5       5       5\n"
                : "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n";
    deck += fmt::format("*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1{:10d}\n",
                        tet ? 10 : 1);
    deck += material + "*CONTROL_TERMINATION\n       1.0\n*END\n";
    auto m = test::compile_deck(deck);
    if (m) model = std::move(*m);
    state = model::make_state(model);
  }
  // Places the nodes at x = F X with velocities v and runs the kernel once. Without v the
  // nodes get the solver's v = (x - x_before) / dt, from which the hexahedron integrates F
  // (exactly, for a homogeneous motion of any size); the tetrahedron takes F from x.
  void place(const Mat3& F, const std::vector<Vec3>& velocity, double dt) {
    for (int n = 0; n < model.n_nodes; ++n) {
      const Vec3 X(model.node_x0[3 * n], model.node_x0[3 * n + 1], model.node_x0[3 * n + 2]);
      const Vec3 x = F * X;
      for (int k = 0; k < 3; ++k) {
        state.v[3 * n + k] = velocity.empty() ? (x[k] - state.x[3 * n + k]) / dt : velocity[n][k];
        state.x[3 * n + k] = x[k];
      }
    }
    elements::SolidStepInput in{state.x.data(), state.v.data(), dt, 0.0};
    std::fill(state.force.begin(), state.force.end(), 0.0);
    elements::solid_block_forces(model, model.solid_blocks[0], state.solid[0], in, state.force.data());
  }
  Mat3 stress() const {
    constexpr int W = model::kBlockWidth;
    const double* s = state.solid[0].stress.data();
    Mat3 out;
    out << s[0], s[3 * W], s[5 * W], s[3 * W], s[W], s[4 * W], s[5 * W], s[4 * W], s[2 * W];
    return out;
  }
};

TEST(OgdenRubber, RigidRotationOfAPrestressedElementRotatesItsStress) {
  const std::string card = ogden_card(sets()[3], 0.4999);
  Mat3 F0;
  F0 << 1.3, 0.25, 0.0, -0.1, 0.85, 0.15, 0.05, 0.0, 0.95;
  const Mat3 R = Eigen::AngleAxisd(1.9, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  Mat3 sigma_tet = Mat3::Zero();
  for (bool tet : {true, false}) {
    Element e(card, 5, tet);
    e.place(F0, {}, 1e-6);
    const Mat3 sigma0 = e.stress();
    // The hexahedron's F, integrated over the one jump from X to F0 X, is F0 itself: the
    // same stress as the tetrahedron's F from x (both exact for a homogeneous F).
    if (tet) sigma_tet = sigma0;
    EXPECT_GT(sigma0.norm(), 0.1);
    EXPECT_LE((sigma0 - sigma_tet).norm(), 1e-10 * sigma_tet.norm()) << sigma0 << "\ntet\n" << sigma_tet;
    e.place(R * F0, {}, 1e-6);
    const Mat3 expected = R * sigma0 * R.transpose();
    EXPECT_LE((e.stress() - expected).norm(), 1e-11 * sigma0.norm()) << (tet ? "tet" : "hex") << "\n" << e.stress()
                                                                      << "\nexpected\n" << expected;
  }
}

// The compressible closed form, volumetric term included (LS-DYNA law 77: W_vol =
// K (J - 1 - ln J), so p = K (1 - 1/J), K = 2 G (1 + nu) / (3 (1 - 2 nu))), at a homogeneous
// F with J = 1.027 and shear, on the hexahedron (F integrated over one jump) and the
// tetrahedron (F from x); the answer from Eigen's eigen-solver of b_bar = J^(-2/3) F F^T.
Mat3 closed_form_stress(const OgdenSet& set, double nu, const Mat3& F) {
  const double J = F.determinant();
  const Mat3 b_bar = std::pow(J, -2.0 / 3.0) * F * F.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(b_bar);
  double G = 0.0;
  for (std::size_t j = 0; j < set.mu.size(); ++j) G += 0.5 * set.mu[j] * set.alpha[j];
  const double K = 2.0 * G * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
  Mat3 sigma = K * (1.0 - 1.0 / J) * Mat3::Identity();
  for (std::size_t j = 0; j < set.mu.size(); ++j) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = std::pow(std::sqrt(eig.eigenvalues()[k]), set.alpha[j]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 n = eig.eigenvectors().col(k);
      sigma += set.mu[j] * (p[k] - p.sum() / 3.0) / J * n * n.transpose();
    }
  }
  return sigma;
}

TEST(OgdenRubber, CompressibleStressWithTheVolumetricTermMatchesTheClosedForm) {
  Mat3 F;
  F << 1.15, 0.12, 0.0, 0.0, 0.94, 0.05, 0.0, 0.0, 0.95;
  for (int k : {0, 3})
    for (double nu : {0.49998, 0.4999983}) {
      const Mat3 expected = closed_form_stress(sets()[k], nu, F);
      for (bool tet : {false, true}) {
        Element e(ogden_card(sets()[k], nu), 7, tet);
        e.place(F, {}, 1e-6);
        EXPECT_LE((e.stress() - expected).norm(), 1e-9 * expected.norm())
            << sets()[k].name << " nu " << nu << (tet ? " tet\n" : " hex\n") << e.stress() << "\nexpected\n" << expected;
      }
    }
}

TEST(OgdenRubber, StepwiseRotationCarriesThePronyStress) {
  // Prony terms that do not relax (beta tiny) hold the stress of a fast stretch; a quarter
  // turn in 2000 steps must rotate the total stress (the Prony part through the Jaumann rate).
  // On the tetrahedron, whose F comes from x alone: this test feeds the spin at the half-step
  // geometry (D = 0 exactly), not the solver's v = (x_n - x_n-1) / dt from which the
  // hexahedron integrates F (RigidRotationOfAPrestressedElementRotatesItsStress covers that).
  const std::string card = ogden_card(sets()[1], 0.4999, "    4.0E-6     1e-12\n");
  Element e(card, 9, /*tet=*/true);
  const int n_load = 50, n_turn = 2000;
  const double dt = 1e-3;
  Mat3 F = Mat3::Identity();
  auto velocities = [&](const Mat3& L, const Mat3& F_now) {
    std::vector<Vec3> v;
    for (int n = 0; n < e.model.n_nodes; ++n)
      v.push_back(L * F_now * Vec3(e.model.node_x0[3 * n], e.model.node_x0[3 * n + 1], e.model.node_x0[3 * n + 2]));
    return v;
  };
  // Stretch along x with lateral contraction (isochoric), velocity gradient L = F_dot F^-1.
  const Mat3 L_load = Vec3(0.2, -0.1, -0.1).asDiagonal();
  for (int k = 0; k < n_load; ++k) {
    // L_load is diagonal, so exp(L dt) is the diagonal of exponentials.
    const Mat3 F_next = Vec3((L_load.diagonal() * dt).array().exp()).asDiagonal() * F;
    e.place(F, velocities(L_load, F), dt);
    F = F_next;
  }
  e.place(F, {}, 1e-12);
  const Mat3 sigma0 = e.stress();
  const Vec3 axis = Vec3(0.3, 1.0, -0.4).normalized();
  const double omega = 0.5 * 3.14159265358979 / (n_turn * dt);
  Mat3 spin;
  spin << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  spin *= omega;
  for (int k = 0; k < n_turn; ++k) {
    const Mat3 R_half = Eigen::AngleAxisd(omega * (k + 0.5) * dt, axis).toRotationMatrix();
    // Velocities and geometry of the rigid turn both at the half step, so that D = 0 exactly
    // (with the geometry at step k, L = spin R_half R_k^T has a symmetric part of order
    // omega^2 dt, a real stretch of the path that the Prony terms would rightly respond to).
    std::vector<Vec3> v;
    for (int n = 0; n < e.model.n_nodes; ++n) {
      const Vec3 X(e.model.node_x0[3 * n], e.model.node_x0[3 * n + 1], e.model.node_x0[3 * n + 2]);
      v.push_back(spin * (R_half * F * X));
    }
    e.place(R_half * F, v, dt);
  }
  const Mat3 R = Eigen::AngleAxisd(omega * n_turn * dt, axis).toRotationMatrix();
  e.place(R * F, {}, 1e-12);
  const Mat3 expected = R * sigma0 * R.transpose();
  EXPECT_LE((e.stress() - expected).norm(), 2e-3 * sigma0.norm()) << e.stress() << "\nexpected\n" << expected;
}

TEST(OgdenRubber, PronyRelaxationAfterAShearStepIsExponential) {
  const OgdenSet& set = sets()[0];
  const model::Material m =
      test::material_from(ogden_card(set, 0.49998, "    8.0E-7     0.006\n    1.8E-6      0.05\n    2.2E-6       0.6\n"));
  const double gamma = 1e-3, ramp = 0.5;  // ms
  solver::DriveOptions o;
  o.mode = DriveMode::Shear;
  o.strain = gamma;
  o.rate = gamma / ramp;
  o.steps = 50;
  o.hold_time = 1000.0;
  o.hold_steps = 1000;
  const auto points = solver::drive_material(m, o);
  const double G[3] = {8.0e-7, 1.8e-6, 2.2e-6}, beta[3] = {0.006, 0.05, 0.6};
  const double g_inf = 0.5 * 3.5e-8 * 20.0;
  double worst = 0.0;
  for (const auto& p : points) {
    if (p.time <= ramp + 1e-9) continue;
    double expected = g_inf * gamma;
    for (int i = 0; i < 3; ++i)
      expected += G[i] * gamma * std::expm1(beta[i] * ramp) / (beta[i] * ramp) * std::exp(-beta[i] * p.time);
    worst = std::max(worst, std::fabs(p.stress - expected) / expected);
  }
  EXPECT_LT(worst, 0.01);
  RecordProperty("prony_relaxation_error", fmt::format("{:.3g}", worst));
}

}  // namespace
}  // namespace hbm
