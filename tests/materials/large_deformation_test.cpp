// Single elements run by the solver to 80 % compression (bottom face held in z, top face
// pushed down at constant speed, lateral faces free): every law stays finite and the element
// keeps a positive volume, ELFORM 1 hexahedra and (for the F-based laws) ELFORM 10
// tetrahedra. Also: elements of a law that fails (plasticity FAIL) erode and stop pushing
// on their nodes, and foams with BVFLAG = 0 run without bulk viscosity.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "deck_fixture.hpp"
#include "hbm/io/keyword/reader.hpp"
#include "hbm/model/compile.hpp"
#include "hbm/model/state.hpp"
#include "hbm/solver/solver.hpp"

namespace hbm {
namespace {

struct Law {
  const char* name;
  std::string cards;
};

std::vector<Law> laws() {
  return {
      {"ogden_naseri", "*MAT_OGDEN_RUBBER\n         1    1.1E-6   0.49998\n    3.5E-8\n      20.0\n"
                       "    8.0E-7     0.006\n    1.8E-6      0.05\n    2.2E-6       0.6\n"},
      {"ogden_muscle", "*MAT_OGDEN_RUBBER\n         1    1.0E-6      0.49\n    8.0E-7\n       8.0\n"},
      {"low_density_foam",
       "*MAT_LOW_DENSITY_FOAM\n         1    1.0E-6       0.1         7    1.0E20       0.1       0.0       0.3\n"
       "       1.0\n*DEFINE_CURVE\n         7         0       1.0    1.0E-6\n                 0.0                 0.0\n"
       "                 0.3                6.39\n                 0.6                8.69\n"
       "                 0.8                80.3\n                 0.9               769.0\n"},
      {"fu_chang",
       "*MAT_FU_CHANG_FOAM\n         1    1.1E-6    1.0E-3       0.0    1.0E20       0.0      0.05        90\n"
       "       0.0       1.0\n\n\n*DEFINE_TABLE\n        90\n                 0.0\n                 1.0\n"
       "*DEFINE_CURVE\n        91\n                 0.0                 0.0\n                 0.5              1.0E-5\n"
       "                 0.9              1.0E-3\n*DEFINE_CURVE\n        92\n                 0.0                 0.0\n"
       "                 0.5              2.0E-5\n                 0.9              2.0E-3\n"},
      {"simplified_rubber",
       "*MAT_SIMPLIFIED_RUBBER/FOAM\n         1    1.0E-6       0.1       0.0\n       1.0       1.0       1.0        21\n"
       "*DEFINE_CURVE\n        21\n                -0.6            -0.01875\n                 0.0                 0.0\n"
       "              0.0814             0.00868\n               0.143              0.0199\n"
       "               0.246              0.0536\n               0.376               0.225\n"},
      {"viscoelastic_brain", "*MAT_VISCOELASTIC\n         1   1.04E-6      2.19    1.0E-5    2.0E-6      0.08\n"},
      {"plasticity_trabecular",
       "*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1  8.615E-7      0.04      0.45    0.0018     0.032\n\n\n\n"},
      // Null solids have no wave speed, so the step comes from LCTM (0.01 ms).
      {"null", "*MAT_NULL\n         1    1.0E-6       0.0    1.0E-6\n*CONTROL_TIMESTEP\n0,0.9,0,0,0,98\n"
               "*DEFINE_CURVE\n98\n0,0.01\n1e6,0.01\n"},
  };
}

struct Compression {
  model::Model model;
  model::State state;
  bool ok = true;
  std::string reason;
};

// A 10 mm cube (or the tetrahedron of its corners 1, 2, 4, 5) compressed to `strain` in T.
Compression compress(const Law& law, bool tet, double strain, double T, int ihq = 4) {
  std::string deck = "*KEYWORD\n" + test::box_mesh({1, 1, 1, 10, 10, 10});
  if (tet) {
    const std::size_t at = deck.find("*ELEMENT_SOLID");
    deck = deck.substr(0, at) +
           "*ELEMENT_SOLID\n       1       1       1       2       4       5       5       5       5       5\n";
  }
  // Bottom nodes 1-4 hold z (node 1 also x and y, node 2 y); top nodes 5-8 move down.
  deck += fmt::format(
      "*PART\nblock\n         1         1         1         0         1\n*SECTION_SOLID\n         1{:10d}\n"
      "*HOURGLASS\n         1{:10d}       0.1\n{}"
      "{}*BOUNDARY_SPC_SET\n        10         0         0         0         1\n"
      "*BOUNDARY_SPC_NODE\n         1         0         1         1         0\n"
      "         2         0         0         1         0\n"
      "{}*BOUNDARY_PRESCRIBED_MOTION_SET\n        11         3         0         9      -1.0\n"
      "*DEFINE_CURVE\n         9\n                 0.0{:20.10g}\n{:20.10g}{:20.10g}\n"
      "*CONTROL_TERMINATION\n{:10.6g}\n*END\n",
      tet ? 10 : 1, ihq, law.cards, test::node_set(10, {1, 2, 3, 4}), test::node_set(11, {5, 6, 7, 8}),
      10.0 * strain / T, 2.0 * T, 10.0 * strain / T, T);
  Compression c;
  auto m = test::compile_deck(deck, /*allow_warnings=*/true);
  if (!m) {
    c.ok = false;
    return c;
  }
  c.model = std::move(*m);
  c.state = model::make_state(c.model);
  solver::Workspace w = solver::make_workspace(c.model);
  solver::initialize(c.model, c.state, w);
  while (c.state.time < T && c.ok) {
    if (!solver::step(c.model, c.state, w)) {
      c.ok = false;
      c.reason = c.state.stop.reason;
    }
    if (c.state.cycle > 400000) {
      c.ok = false;
      c.reason = "too many cycles";
    }
  }
  return c;
}

TEST(LargeDeformation, EveryLawStaysFiniteAndPositiveTo80PercentCompression) {
  for (const Law& law : laws()) {
    for (const bool tet : {false, true}) {
      if (tet && (std::string(law.name) == "viscoelastic_brain" || std::string(law.name) == "null")) continue;
      SCOPED_TRACE(fmt::format("{} {}", law.name, tet ? "tetrahedron" : "hexahedron"));
      Compression c = compress(law, tet, 0.8, 1.0);
      ASSERT_TRUE(c.ok) << c.reason;
      const model::SolidBlockState& st = c.state.solid[0];
      EXPECT_GT(st.volume[0], 0.0);
      for (int k = 0; k < 6; ++k) EXPECT_TRUE(std::isfinite(st.stress[k * model::kBlockWidth])) << k;
      for (double x : c.state.x) EXPECT_TRUE(std::isfinite(x));
      // The top face moved down at the prescribed speed (the last step may pass T).
      EXPECT_NEAR(c.state.x[3 * c.model.find_node(8) + 2], 10.0 - 8.0 * c.state.time, 1e-6);
      EXPECT_LT(c.state.x[3 * c.model.find_node(8) + 2], 2.05);
      RecordProperty(fmt::format("{}_{}_cycles", law.name, tet ? "tet" : "hex"), std::to_string(c.state.cycle));
    }
  }
}

TEST(LargeDeformation, PlasticElementErodesAtFailAndStopsPushing) {
  // Two stacked elements pulled apart: the lower one (FAIL = 0.05) erodes, after which the
  // nodes it shares with nothing else feel no force; the upper elastic one carries on.
  test::Box box{1, 1, 2, 10, 10, 20};
  std::string deck = "*KEYWORD\n" + test::box_mesh(box);
  const std::size_t at = deck.find("*ELEMENT_SOLID");
  deck = deck.substr(0, at) +
         "*ELEMENT_SOLID\n       1       1       1       2       4       3       5       6       8       7\n"
         "       2       2       5       6       8       7       9      10      12      11\n";
  deck += "*PART\nbone\n         1         1         1\n*PART\nsoft\n         2         1         2\n"
          "*SECTION_SOLID\n         1         1\n"
          "*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1  8.615E-7      0.04      0.45    0.0018     0.032      0.05\n\n\n\n"
          "*MAT_ELASTIC\n         2    1.0E-6       1.0       0.3\n" +
          test::node_set(10, {1, 2, 3, 4}) + test::node_set(11, {9, 10, 11, 12}) +
          "*BOUNDARY_SPC_SET\n        10         0         1         1         1\n"
          "*BOUNDARY_PRESCRIBED_MOTION_SET\n        11         3         0         9       1.0\n"
          "*DEFINE_CURVE\n         9\n                 0.0                 4.0\n                 2.0                 4.0\n"
          "*CONTROL_TERMINATION\n       1.0\n*END\n";
  auto m = test::compile_deck(deck, true);
  ASSERT_TRUE(m);
  model::State s = model::make_state(*m);
  solver::Workspace w = solver::make_workspace(*m);
  solver::initialize(*m, s, w);
  bool eroded = false;
  while (s.time < 1.0) {
    ASSERT_TRUE(solver::step(*m, s, w)) << s.stop.reason;
    const int bone = m->solid_blocks[0].part == 0 ? 0 : 1;
    if (s.solid[bone].alive[0] == 0.0) eroded = true;
  }
  ASSERT_TRUE(eroded);
  // The bottom corner nodes 1-4 belong to the eroded element only: no force on them.
  for (int id = 1; id <= 4; ++id)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.force[3 * m->find_node(id) + k], 0.0);
}

TEST(LargeDeformation, FoamWithoutBulkViscosity) {
  auto m = test::compile_deck("*KEYWORD\n" + test::box_mesh({1, 1, 1, 10, 10, 10}) +
                              "*PART\nfoam\n         1         1         1\n*SECTION_SOLID\n         1         1\n" +
                              laws()[2].cards + "*CONTROL_TERMINATION\n       1.0\n*END\n");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->parts[0].bulk_viscosity.q1, 0.0);
  EXPECT_EQ(m->parts[0].bulk_viscosity.q2, 0.0);
  EXPECT_TRUE(m->materials[0].uses_deformation_gradient);
  // The one-point hexahedron integrates F in its state (solid_hex8.cpp), from I; only
  // tetrahedra keep the initial gradients b0 / V0.
  EXPECT_TRUE(m->solid_blocks[0].gradient0.empty());
  const model::State s = model::make_state(*m);
  ASSERT_EQ(s.solid[0].deformation.size(), 9u * model::kBlockWidth);
  for (int c = 0; c < 9; ++c)
    EXPECT_EQ(s.solid[0].deformation[static_cast<std::size_t>(c) * model::kBlockWidth], c % 4 == 0 ? 1.0 : 0.0);
}

TEST(LargeDeformation, HyperelasticLawsRefuseSelectivelyReducedHexahedra) {
  Diagnostics diag;
  const auto deck = keyword::read_deck_text("*KEYWORD\n" + test::box_mesh({1, 1, 1, 10, 10, 10}) +
                                                "*PART\nflesh\n         1         1         1\n*SECTION_SOLID\n"
                                                "         1         2\n" +
                                                laws()[0].cards + "*CONTROL_TERMINATION\n       1.0\n*END\n",
                                            "elform2.k", diag);
  EXPECT_FALSE(model::compile(deck, diag));
  EXPECT_TRUE(diag.contains("needs the deformation gradient, which ELFORM 2 does not provide")) << diag.format_all();
}

}  // namespace
}  // namespace hbm
