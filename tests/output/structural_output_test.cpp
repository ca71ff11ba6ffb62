// elout, deforc, sbtout and secforc (output/elout.cpp, deforc.cpp, sbtout.cpp,
// secforc.cpp, section_forces.cpp) against independent answers:
// - deforc: a spring of stiffness k held stretched by d reports k d (and k times its
//   change in length at every state);
// - elout: a Belytschko-Schwer beam held stretched by d reports the axial force E A d / L;
//   shells report the global stress tensor: a plate in an inclined plane, held in uniaxial
//   stress along an in-plane direction at 30 deg to its N1 -> N2 edge, gives
//   sigma = E eps d d^T in global axes (quad and triangle); solids of
//   *DATABASE_HISTORY_SOLID(_SET) held in a uniform strain report lambda tr(eps) I + 2 mu eps;
// - secforc: a solid bar held in the exact linear-elastic field of axial load plus pure
//   bending (every node prescribed) reports the axial force E eps0 A and the moment about
//   the section centre of the element stresses;
// - sbtout: the belt force is the material curve at the belt's strain, the retractor
//   force follows its payout curve after locking.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "output_test_support.hpp"

namespace hbm {
namespace {

// Displacement curve 20: ramp 0 -> 1 over [0, t1], then held.
std::string ramp_hold(double t1, double t_end) {
  return fmt::format("*DEFINE_CURVE\n20\n0,0\n{},1\n{},1\n", t1, 10 * t_end);
}

// A deck compiled and run with all output into the test's fresh output folder; no model
// (and no run) when it does not compile, which compile_deck reports as a test failure.
struct OutputRun {
  std::optional<model::Model> model;
  std::filesystem::path dir;
};
OutputRun compile_and_run(const std::string& deck) {
  OutputRun run{test::compile_deck(deck), test::fresh_output_directory()};
  if (run.model) test::run_with_output(*run.model, run.dir);
  return run;
}

// elout.csv's columns of the stress tensor's components (i, j).
const char* const kStressColumns[3][3] = {{"sxx", "sxy", "szx"}, {"sxy", "syy", "syz"}, {"szx", "syz", "szz"}};

TEST(Deforc, SpringHeldStretchedReportsKTimesD) {
  const double k = 3.0, d = 0.5;
  const std::string deck = "*KEYWORD\n*NODE\n1,0,0,0\n2,10,0,0\n*ELEMENT_MASS\n1,1,1e-3\n2,2,1e-3\n"
                           "*BOUNDARY_SPC_NODE\n1,0,1,1,1\n2,0,0,1,1\n"
                           "*PART\nspring\n1,1,1\n*SECTION_DISCRETE\n1,0\n0,0\n" +
                           fmt::format("*MAT_SPRING_ELASTIC\n1,{}\n", k) + "*ELEMENT_DISCRETE\n7,1,1,2,0,1.0,0,0\n" +
                           fmt::format("*BOUNDARY_PRESCRIBED_MOTION_NODE\n2,1,2,20,{}\n", d) + ramp_hold(1.0, 2.0) +
                           test::one_real("DATABASE_DEFORC", 0.05) +
                           // A plane through the spring: secforc sees the same tension.
                           "*DATABASE_CROSS_SECTION_PLANE\n0,5,0,0,15,0,0\n0,0,0,0,0\n" +
                           test::one_real("DATABASE_SECFORC", 0.05) + test::one_real("CONTROL_TERMINATION", 2.0) +
                           "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  const test::Csv csv = test::read_csv(run.dir / "deforc.csv");
  ASSERT_GE(csv.rows.size(), 40u);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.at(r, "element"), 7.0);
    // 1e-8: the CSV's 9 significant digits.
    EXPECT_NEAR(csv.at(r, "force"), k * csv.at(r, "elongation"), 1e-8 * k * d) << "row " << r;
    EXPECT_NEAR(csv.at(r, "fx"), csv.at(r, "force"), 1e-12);
  }
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_NEAR(csv.at(last, "force"), k * d, 1e-9 * k * d);
  EXPECT_NEAR(csv.at(last, "elongation"), d, 1e-9);
  EXPECT_EQ(csv.at(last, "fy"), 0.0);
  const test::Csv sec = test::read_csv(run.dir / "secforc.csv");
  EXPECT_NEAR(sec.at(sec.rows.size() - 1, "fx"), k * d, 1e-9 * k * d) << "section through the spring";
  RecordProperty("deforc_force_over_kd", fmt::format("{:.12g}", csv.at(last, "force") / (k * d)));
  const std::string ascii = test::read_text(run.dir / "deforc");
  EXPECT_EQ(test::count_of(ascii, "spring/damper number"), static_cast<int>(csv.rows.size()));
  EXPECT_NE(ascii.find("resultant force"), std::string::npos);
}

TEST(Elout, BeamHeldStretchedReportsAxialForce) {
  const double E = 210.0, A = 24.0, L = 100.0, d = 0.01;
  const std::string deck =
      "*KEYWORD\n*NODE\n1,0,0,0\n2,100,0,0\n1000,0,100,0\n*ELEMENT_BEAM\n3,1,1,2,1000\n*PART\nbeam\n1,1,1\n" +
      fmt::format("*SECTION_BEAM\n1,2,0.8333333333\n{},{},{},{},{}\n", A, 72.0, 32.0, 60.0, A) +
      fmt::format("*MAT_ELASTIC\n1,7.8e-6,{},0.3\n", E) +
      "*BOUNDARY_SPC_NODE\n1,0,1,1,1,1,1,1\n2,0,0,1,1,1,1,1\n1000,0,1,1,1\n" +
      fmt::format("*BOUNDARY_PRESCRIBED_MOTION_NODE\n2,1,2,20,{}\n", d) + ramp_hold(0.5, 1.0) +
      "*DATABASE_HISTORY_BEAM\n3\n" + test::one_real("DATABASE_ELOUT", 0.02) +
      // A plane through the beam: secforc sees the same axial force and no moment.
      "*DATABASE_CROSS_SECTION_PLANE\n0,50,0,0,60,0,0\n0,0,0,0,0\n" + test::one_real("DATABASE_SECFORC", 0.02) +
      test::one_real("CONTROL_TERMINATION", 1.0) + "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  const test::Csv csv = test::read_csv(run.dir / "elout.csv");
  ASSERT_GE(csv.rows.size(), 20u);
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.at(last, "element"), 3.0);
  EXPECT_EQ(csv.at(last, "type"), 0.0);
  // Held at d: the load that holds it is E A d / L (small strain; the rate form integrates
  // E A ln(1 + d/L), 5e-5 relative below it at d/L = 1e-4).
  const double expected = E * A * d / L;
  EXPECT_NEAR(csv.at(last, "axial") / expected, 1.0, 2e-4);
  EXPECT_NEAR(csv.at(last, "shear_s"), 0.0, 1e-9 * expected);
  EXPECT_NEAR(csv.at(last, "moment_s1"), 0.0, 1e-9 * expected * L);
  const test::Csv sec = test::read_csv(run.dir / "secforc.csv");
  EXPECT_NEAR(sec.at(sec.rows.size() - 1, "fx") / expected, 1.0, 2e-4) << "section through the beam";
  EXPECT_NEAR(sec.at(sec.rows.size() - 1, "mz"), 0.0, 1e-6 * expected * L);
  RecordProperty("elout_axial_over_EAd_L", fmt::format("{:.9g}", csv.at(last, "axial") / expected));
  EXPECT_NE(test::read_text(run.dir / "elout").find("beam/truss # =        3"), std::string::npos);
}

// One Belytschko-Tsay shell (10 x 5, NIP 3) held in uniaxial stress along x: u_x = eps x,
// u_y = -nu eps y, so every point through the thickness carries sig-xx = E eps, sig-yy = 0.
TEST(Elout, ShellHeldInUniaxialStressReportsEEps) {
  const double E = 210.0, nu = 0.3, eps = 1e-4;
  const std::string deck =
      "*KEYWORD\n*NODE\n1,0,0,0\n2,10,0,0\n3,10,5,0\n4,0,5,0\n*ELEMENT_SHELL\n9,1,1,2,3,4\n*PART\nplate\n1,1,1\n"
      "*SECTION_SHELL\n1,2,0.8333,3\n0.5,0.5,0.5,0.5\n" +
      fmt::format("*MAT_ELASTIC\n1,7.8e-6,{},{}\n", E, nu) +
      "*BOUNDARY_SPC_NODE\n1,0,1,1,1,1,1,1\n2,0,0,1,1,1,1,1\n3,0,0,0,1,1,1,1\n4,0,1,0,1,1,1,1\n" +
      fmt::format("*BOUNDARY_PRESCRIBED_MOTION_NODE\n2,1,2,20,{0}\n3,1,2,20,{0}\n3,2,2,20,{1}\n4,2,2,20,{1}\n",
                  10 * eps, -5 * nu * eps) +
      ramp_hold(0.05, 0.1) + "*DATABASE_HISTORY_SHELL\n9\n" + test::one_real("DATABASE_ELOUT", 0.01) +
      test::one_real("CONTROL_TERMINATION", 0.1) + "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  const test::Csv csv = test::read_csv(run.dir / "elout.csv");
  ASSERT_GE(csv.rows.size(), 3u * 10u);
  ASSERT_EQ(csv.rows.size() % 3, 0u) << "three points per state";
  for (std::size_t r = csv.rows.size() - 3; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.at(r, "type"), 1.0);
    EXPECT_EQ(csv.at(r, "element"), 9.0);
    // 1e-3: stresses built on the deformed geometry (strain 1e-4).
    EXPECT_NEAR(csv.at(r, "sxx") / (E * eps), 1.0, 1e-3);
    EXPECT_NEAR(csv.at(r, "syy"), 0.0, 1e-3 * E * eps);
    EXPECT_NEAR(csv.at(r, "sxy"), 0.0, 1e-3 * E * eps);
  }
  RecordProperty("elout_shell_sxx_over_Eeps", fmt::format("{:.9g}", csv.at(csv.rows.size() - 1, "sxx") / (E * eps)));
  EXPECT_NE(test::read_text(run.dir / "elout").find("e l e m e n t   s t r e s s"), std::string::npos);
}

// A quad (nodes 1-4, plate coordinates (0,0) (10,0) (10,10) (0,10)) and a triangle (2, 5,
// 3; node 5 at (20,5)) in the plane spanned by p = (2,1,2)/3 and q = (1,2,-2)/3 (normal
// (-2,2,1)/3): X = 5 p + 3 q + a p + b q (a, b the plate coordinates). Every node is
// prescribed to the displacement field of uniaxial stress sigma0 = E eps along
// d = cos 30 p + sin 30 q: u = eps (d d^T - nu e e^T) (X - X0), e = n x d, rotations held;
// X0 = X1 - 2 p - 3 q lies off the plate so that no displacement component is zero (SF = 0
// on a prescribed motion means 1).
// The global stress at every point through the thickness is sigma0 d d^T whatever the
// element frame (the quad's e1 is p, the triangle's e1 runs from node 2 to node 5).
TEST(Elout, InclinedShellsInUniaxialStressReportTheGlobalTensor) {
  const double E = 210.0, nu = 0.3, eps = 1e-4;
  const Vec3 p = Vec3(2, 1, 2) / 3, q = Vec3(1, 2, -2) / 3, n = p.cross(q);
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  const Vec3 d = c * p + sn * q, e = n.cross(d);
  const Mat3 strain = eps * (d * d.transpose() - nu * e * e.transpose());
  const double plate[5][2] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {20, 5}};
  const Vec3 origin = 5 * p + 3 * q;
  std::string nodes = "*NODE\n", motion = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n", spc = "*BOUNDARY_SPC_NODE\n";
  for (int i = 0; i < 5; ++i) {
    const Vec3 X = origin + plate[i][0] * p + plate[i][1] * q;
    const Vec3 u = strain * (X - (origin - 2 * p - 3 * q));
    nodes += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", i + 1, X.x(), X.y(), X.z());
    for (int k = 0; k < 3; ++k) motion += fmt::format("{},{},2,20,{:.17g}\n", i + 1, k + 1, u[k]);
    spc += fmt::format("{},0,0,0,0,1,1,1\n", i + 1);
  }
  const std::string deck = "*KEYWORD\n" + nodes + "*ELEMENT_SHELL\n9,1,1,2,3,4\n10,1,2,5,3,3\n*PART\nplate\n1,1,1\n"
                           "*SECTION_SHELL\n1,2,0.8333,3\n0.5,0.5,0.5,0.5\n" +
                           fmt::format("*MAT_ELASTIC\n1,7.8e-6,{},{}\n", E, nu) + spc + motion +
                           ramp_hold(0.05, 0.1) + "*DATABASE_HISTORY_SHELL\n9,10\n" +
                           test::one_real("DATABASE_ELOUT", 0.01) + test::one_real("CONTROL_TERMINATION", 0.1) +
                           "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  const test::Csv csv = test::read_csv(run.dir / "elout.csv");
  ASSERT_EQ(csv.rows.size() % 6, 0u) << "two elements of three points per state";
  ASSERT_GE(csv.rows.size(), 6u * 10u);
  const Mat3 expected = E * eps * d * d.transpose();
  double worst = 0.0;
  for (std::size_t r = csv.rows.size() - 6; r < csv.rows.size(); ++r) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        // 1e-3 E eps: the stress is built on the deformed geometry (strain 1e-4).
        EXPECT_NEAR(csv.at(r, kStressColumns[i][j]), expected(i, j), 1e-3 * E * eps)
            << "element " << csv.at(r, "element") << " ipt " << csv.at(r, "ipt") << " " << kStressColumns[i][j];
        worst = std::max(worst, std::abs(csv.at(r, kStressColumns[i][j]) - expected(i, j)) / (E * eps));
      }
  }
  RecordProperty("elout_inclined_shell_max_error_over_Eeps", fmt::format("{:.3g}", worst));
  // The ASCII line of the triangle's first point carries the same sig-zz (column 4).
  const std::string text = test::read_text(run.dir / "elout");
  const std::size_t at = text.rfind("\n       10        1     1 ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(text.substr(at + 1 + 25 + 2 * 12, 12)), expected(2, 2), 1e-3 * E * eps);
}

// Two unit cubes, element 1 (ELFORM 1, *DATABASE_HISTORY_SOLID) and element 11 (ELFORM 2,
// through a *SET_SOLID of *DATABASE_HISTORY_SOLID_SET), every node prescribed to the
// displacement u = eps (X - X0) of one uniform strain with shears (X0 off the mesh so that
// no component is zero: SF = 0 means 1). Linear elasticity gives the stress of both
// elements (ELFORM 2: the mean of 8 equal points): sigma = lambda tr(eps) I + 2 mu eps.
TEST(Elout, SolidHistoriesReportTheStressOfAUniformStrain) {
  const double E = 100.0, nu = 0.3, lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  Mat3 eps;
  eps << 1.0, 0.4, -0.3, 0.4, -0.5, 0.2, -0.3, 0.2, 0.7;
  eps *= 1e-4;
  const Vec3 X0(-0.37, -0.61, -0.83);
  const test::Box a{.part = 1}, b{.x0 = 3.0, .part = 2, .first_node = 101, .first_element = 11};
  std::string motion = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (const test::Box* box : {&a, &b})
    for (int k = 0; k <= 1; ++k)
      for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= 1; ++i) {
          const Vec3 u = eps * (Vec3(box->x0 + i, j, k) - X0);
          for (int c = 0; c < 3; ++c) motion += fmt::format("{},{},2,20,{:.17g}\n", box->node_id(i, j, k), c + 1, u[c]);
        }
  const std::string deck = "*KEYWORD\n" + test::box_mesh(a) + test::box_mesh(b) + test::elastic_part(1) +
                           test::elastic_part(2, "", 2) + motion + ramp_hold(2.0, 3.0) +
                           "*DATABASE_HISTORY_SOLID\n1\n*SET_SOLID\n5\n11\n*DATABASE_HISTORY_SOLID_SET\n5\n" +
                           test::one_real("DATABASE_ELOUT", 0.5) + test::one_real("CONTROL_TERMINATION", 3.0) +
                           "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  ASSERT_EQ(run.model->structural_output.history_solids.size(), 2u);
  const test::Csv csv = test::read_csv(run.dir / "elout.csv");
  ASSERT_EQ(csv.rows.size(), 7u * 2u) << "t = 0, 0.5, ..., 3: 7 states x 2 solids";
  const Mat3 expected = lambda * eps.trace() * Mat3::Identity() + 2 * mu * eps;
  const double scale = expected.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (std::size_t r = csv.rows.size() - 2; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.at(r, "type"), 2.0);
    EXPECT_EQ(csv.at(r, "element"), r % 2 == 0 ? 1.0 : 11.0);
    EXPECT_EQ(csv.at(r, "part"), r % 2 == 0 ? 1.0 : 2.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        // 1e-3: the stress is built on the deformed geometry (strains 1e-4).
        EXPECT_NEAR(csv.at(r, kStressColumns[i][j]), expected(i, j), 1e-3 * scale)
            << "element " << csv.at(r, "element") << " " << kStressColumns[i][j];
        worst = std::max(worst, std::abs(csv.at(r, kStressColumns[i][j]) - expected(i, j)) / scale);
      }
  }
  RecordProperty("elout_solid_max_error_over_max_stress", fmt::format("{:.3g}", worst));
  const std::string text = test::read_text(run.dir / "elout");
  const std::size_t at = text.rfind("\n       11        2     1 ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(text.substr(at + 1 + 25 + 3 * 12, 12)), expected(0, 1), 1e-3 * scale);  // sig-xy
}

// 4 x 4 x 1 unit hexahedra, x in [0, 4], y in [-2, 2], z in [-0.5, 0.5]; every node
// prescribed to the exact field of axial strain eps0 plus bending of curvature kappa about z
// (sigma_xx = E (eps0 - kappa y), all other stresses 0):
//   u_x = x (eps0 - kappa y), u_y = -nu eps0 y + kappa/2 (x^2 + nu (y^2 - z^2)),
//   u_z = -nu eps0 z + nu kappa y z.
TEST(Secforc, SolidBarAxialForceAndMomentAboutTheCentre) {
  const double E = 100.0, nu = 0.3, eps0 = 1e-4, kappa = 2e-5;
  const test::Box box{.nx = 4, .ny = 4, .nz = 1, .lx = 4, .ly = 4, .lz = 1, .x0 = 0, .y0 = -2, .z0 = -0.5};
  std::string motion = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n", fixed = "*BOUNDARY_SPC_NODE\n";
  for (int k = 0; k <= box.nz; ++k)
    for (int j = 0; j <= box.ny; ++j)
      for (int i = 0; i <= box.nx; ++i) {
        const double x = box.x0 + i, y = box.y0 + j, z = box.z0 + k;
        const double u[3] = {x * (eps0 - kappa * y), -nu * eps0 * y + 0.5 * kappa * (x * x + nu * (y * y - z * z)),
                             -nu * eps0 * z + nu * kappa * y * z};
        // SF = 0 means 1 (LS-DYNA's default): a zero component is an SPC instead.
        for (int c = 0; c < 3; ++c)
          if (u[c] != 0.0) motion += fmt::format("{},{},2,20,{:.17g}\n", box.node_id(i, j, k), c + 1, u[c]);
          else fixed += fmt::format("{},0,{},{},{}\n", box.node_id(i, j, k), int(c == 0), int(c == 1), int(c == 2));
      }
  std::vector<int> section_nodes;
  for (int k = 0; k <= box.nz; ++k)
    for (int j = 0; j <= box.ny; ++j) section_nodes.push_back(box.node_id(2, j, k));
  const std::string deck = "*KEYWORD\n" + test::box_mesh(box) + test::elastic_part(1) + motion + fixed +
                           ramp_hold(2.0, 3.0) +
                           // The plane x = 2.5 cuts the third column of elements.
                           "*DATABASE_CROSS_SECTION_PLANE_ID\n        11bar middle\n"
                           "0,2.5,0,0,3.5,0,0\n0,0,0,0,0\n" +
                           // The same cut as a set: the nodes at x = 2 and the elements of
                           // the third column (ids 3, 7, 11, 15; HSID is the solid set).
                           test::node_set(5, section_nodes) + "*SET_SOLID\n6\n3,7,11,15\n" +
                           "*DATABASE_CROSS_SECTION_SET_ID\n        12set\n5,6,0,0,0,0\n" +
                           test::one_real("DATABASE_SECFORC", 0.1) + test::kHalfStep +
                           test::one_real("CONTROL_TERMINATION", 3.0) + "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  ASSERT_EQ(run.model->structural_output.cross_sections.size(), 2u);
  EXPECT_EQ(run.model->structural_output.cross_sections[0].solids.size(), 4u);
  EXPECT_EQ(run.model->structural_output.cross_sections[1].solids.size(), 4u);
  const test::Csv all = test::read_csv(run.dir / "secforc.csv");
  const test::Csv csv = all.where("section", 11), set = all.where("section", 12);
  ASSERT_GE(csv.rows.size(), 30u);
  ASSERT_EQ(set.rows.size(), csv.rows.size());
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.at(last, "section"), 11.0);
  // Axial: sigma_xx integrated over the section, E eps0 A (the bending part cancels).
  const double area = 4.0, force = E * eps0 * area;
  // Moment about the centre (y = 0): one-point elements carry E (eps0 - kappa y_c) at their
  // centroids y_c = +-0.5, +-1.5, so M_z = -sum y_c sigma_c A_e = E kappa sum y_c^2 A_e.
  const double moment = E * kappa * (2 * (0.25 + 2.25)) * 1.0;
  // 1e-3: the stresses are built on the deformed geometry (strains 1e-4).
  EXPECT_NEAR(csv.at(last, "fx") / force, 1.0, 1e-3);
  EXPECT_NEAR(csv.at(last, "fy"), 0.0, 1e-3 * force);
  EXPECT_NEAR(csv.at(last, "fz"), 0.0, 1e-3 * force);
  EXPECT_NEAR(csv.at(last, "mz") / moment, 1.0, 1e-3);
  EXPECT_NEAR(csv.at(last, "mx"), 0.0, 1e-3 * moment);
  EXPECT_NEAR(csv.at(last, "my"), 0.0, 1e-3 * moment);
  EXPECT_NEAR(csv.at(last, "cx"), 2.5, 1e-12);
  // The section nodes (x = 2) moved by u_y: kappa/2 (x^2 + nu (<y^2> - <z^2>)), <y^2> = 2.
  EXPECT_NEAR(csv.at(last, "cy"), 0.5 * kappa * (4.0 + nu * (2.0 - 0.25)), 1e-9);
  // The set section holds the same elements and nodes: the same force; its centre is the
  // nodes' centroid (x = 2 + 2 eps0), and moving the centre by dc changes M by dc x F.
  EXPECT_NEAR(set.at(last, "fx"), csv.at(last, "fx"), 1e-9 * force);
  const double dcx = csv.at(last, "cx") - set.at(last, "cx");
  EXPECT_NEAR(set.at(last, "mz"), csv.at(last, "mz") + dcx * csv.at(last, "fy"), 1e-7 * moment);
  EXPECT_NEAR(set.at(last, "cx"), 2.0 + 2.0 * eps0, 1e-9);
  RecordProperty("secforc_fx_ratio", fmt::format("{:.9g}", csv.at(last, "fx") / force));
  RecordProperty("secforc_mz_ratio", fmt::format("{:.9g}", csv.at(last, "mz") / moment));
  const std::string ascii = test::read_text(run.dir / "secforc");
  EXPECT_NE(ascii.find("bar middle"), std::string::npos) << "legend";
  EXPECT_EQ(test::count_of(ascii, "section number"), static_cast<int>(all.rows.size()));
}

// Retractor at node 1 (fixed), belt to node 2 pulled along +x at 1 mm/ms; locks at t = 10
// (time sensor); after locking it pays out 0.1 kN per mm (curve 30). Webbing F = 100 eps.
TEST(Sbtout, BeltForceFollowsTheMaterialCurveAndRetractorItsPayoutCurve) {
  const std::string deck =
      "*KEYWORD\n*NODE\n1,0,0,0\n2,100,0,0\n*BOUNDARY_SPC_NODE\n1,0,1,1,1\n"
      "*PART\nbelt\n1,1,1\n*SECTION_SEATBELT\n1\n*MAT_SEATBELT\n1,1e-3,10,10,0.01\n*DEFINE_CURVE\n10\n0,0\n10,1000\n"
      "*ELEMENT_SEATBELT\n1,1,1,2\n*ELEMENT_SEATBELT_SENSOR\n1,3,0\n10.0\n"
      "*ELEMENT_SEATBELT_RETRACTOR\n4,1,1,1\n0,0,30\n*DEFINE_CURVE\n30\n0,0\n10,1\n100,10\n"
      "*BOUNDARY_PRESCRIBED_MOTION_NODE\n2,1,0,21,1.0\n*DEFINE_CURVE\n21\n0,1\n1e3,1\n" +
      test::one_real("DATABASE_SBTOUT", 0.1) +
      // A plane through the belt: secforc carries its tension.
      "*DATABASE_CROSS_SECTION_PLANE\n0,50,0,0,60,0,0\n0,0,0,0,0\n" + test::one_real("DATABASE_SECFORC", 0.1) +
      test::one_real("CONTROL_TERMINATION", 40.0) + "*END\n";
  const OutputRun run = compile_and_run(deck);
  ASSERT_TRUE(run.model);
  const test::Csv csv = test::read_csv(run.dir / "sbtout.csv");
  const test::Csv belt = csv.where("type", 0), retractor = csv.where("type", 1);
  ASSERT_GE(belt.rows.size(), 100u);
  ASSERT_EQ(retractor.rows.size(), belt.rows.size());
  // The retractor locks between the last unlocked row and the first locked one: its payout
  // at locking lies between theirs.
  double lock_lo = -1.0, lock_hi = -1.0;
  for (std::size_t r = 1; r < retractor.rows.size() && lock_hi < 0.0; ++r)
    if (retractor.at(r, "locked") == 1.0) {
      lock_lo = retractor.at(r - 1, "payout");
      lock_hi = retractor.at(r, "payout");
    }
  ASSERT_GT(lock_hi, 0.0) << "the retractor never locked";
  // Unlocked the spool runs at zero tension: the payout at locking is the 10 mm pulled.
  EXPECT_NEAR(0.5 * (lock_lo + lock_hi), 10.0, 0.5 * (lock_hi - lock_lo) + 1e-6);
  const double lock = 0.5 * (lock_lo + lock_hi), half_width = 0.5 * (lock_hi - lock_lo);
  double worst_belt = 0.0, worst_retractor = 0.0;
  for (std::size_t r = 0; r < belt.rows.size(); ++r) {
    const double strain = belt.at(r, "length") / belt.at(r, "unstretched_length") - 1.0;
    const double tension = std::max(0.0, 100.0 * strain);  // curve 10; belts carry no compression
    worst_belt = std::max(worst_belt, std::fabs(belt.at(r, "force") - tension));
    EXPECT_EQ(retractor.at(r, "id"), 4.0);
    EXPECT_EQ(retractor.at(r, "force"), belt.at(r, "force"));
    if (retractor.at(r, "time") > 20.0) {
      // Curve 30 after locking: 0.1 kN per mm paid out since; 1% as the belt tests, plus
      // what the unknown instant of locking within one step allows.
      const double expected = 0.1 * (retractor.at(r, "payout") - lock);
      const double error = std::fabs(retractor.at(r, "force") - expected);
      EXPECT_LE(error, 0.01 * expected + 0.1 * half_width) << "retractor force at t = " << retractor.at(r, "time");
      worst_retractor = std::max(worst_retractor, error / expected);
    }
  }
  EXPECT_LT(worst_belt, 1e-6) << "belt force vs the webbing curve at the reported strain";
  // A plane through the belt: secforc carries the belt tension (same rows, same states).
  const test::Csv sec = test::read_csv(run.dir / "secforc.csv");
  ASSERT_EQ(sec.rows.size(), belt.rows.size());
  for (std::size_t r = 0; r < sec.rows.size(); ++r) EXPECT_NEAR(sec.at(r, "fx"), belt.at(r, "force"), 1e-6);
  RecordProperty("sbtout_retractor_error", fmt::format("{:.3g}", worst_retractor));
  const std::string ascii = test::read_text(run.dir / "sbtout");
  EXPECT_EQ(test::count_of(ascii, "retractor number"), static_cast<int>(retractor.rows.size()));
}

}  // namespace
}  // namespace hbm
