// ELFORM 1 hexahedra with a law that takes F (*MAT_OGDEN_RUBBER), shaken hard: a 4 x 4 x 4
// block of 25 mm elements with random nodal velocities (every hourglass and distortion
// mode, amplitude up to 80 mm/ms), free, at the occupant model's 2.8 us step (LCTM). An
// elastic block conserves kinetic + internal + hourglass energy, and the internal energy
// (the work of the Ogden stress) is the stored energy W >= 0 of a stress-free start.
// With F the mean of the initial gradients (sum x b0 / V0) the distorted elements' F lost
// touch with their volume (det F 0.008 at V / V0 = 1): internal energy went negative (-79 J
// at PR 0.49998) or non-finite (at 0.64 ms for 80 mm/ms); with F integrated from the
// element's L (solid_hex8.cpp) both hold.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deck_fixture.hpp"
#include "hbm/model/state.hpp"
#include "hbm/solver/solver.hpp"

namespace hbm {
namespace {

struct Shake {
  double balance = 0.0, least_internal = 0.0, e0 = 0.0;
  bool ok = false;
};

Shake shake(double pr, double amplitude) {
  Shake out;
  test::Box block{.nx = 4, .ny = 4, .nz = 4, .lx = 100, .ly = 100, .lz = 100, .part = 1};
  std::string deck = "*KEYWORD\n" + test::box_mesh(block) +
                     "*PART\nblock\n         1         1         1         0         1\n*SECTION_SOLID\n         1         1\n"
                     "*HOURGLASS\n         1         4      0.05\n" +
                     fmt::format("*MAT_OGDEN_RUBBER\n         1    1.0E-6{:10.7g}\n    3.3E-4\n       2.0\n", pr) +
                     "*INITIAL_VELOCITY_NODE\n";
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 1; i <= block.n_nodes(); ++i)
    deck += fmt::format("{:10d}{:10.4g}{:10.4g}{:10.4g}\n", i, amplitude * u(rng), amplitude * u(rng), amplitude * u(rng));
  deck += "*CONTROL_TERMINATION\n      20.0\n*CONTROL_TIMESTEP\n         0       0.9                                       9\n"
          "*DEFINE_CURVE\n         9\n0.0,0.0028\n100.0,0.0028\n*END\n";
  auto m = test::compile_deck(deck);
  if (!m) return out;
  model::State s = model::make_state(*m);
  solver::Workspace w = solver::make_workspace(*m);
  solver::initialize(*m, s, w);
  double e0 = -1.0;
  while (s.time < 20.0) {
    const std::vector<double> v_before = s.v;
    if (!solver::step(*m, s, w)) {
      ADD_FAILURE() << s.stop.reason << " at t=" << s.time;
      return out;
    }
    double kinetic = 0.0;  // at t_n, from the mean of the half-step velocities
    for (int i = 0; i < m->n_nodes; ++i)
      for (int k = 0; k < 3; ++k) {
        const double v = 0.5 * (v_before[3 * i + k] + s.v[3 * i + k]);
        kinetic += 0.5 * s.mass[i] * v * v;
      }
    const double total = kinetic + s.energy.internal + s.energy.hourglass;
    if (e0 < 0.0) e0 = total;
    out.balance = std::max(out.balance, std::fabs(total - e0) / e0);
    out.least_internal = std::min(out.least_internal, s.energy.internal);
  }
  out.e0 = e0;
  out.ok = std::isfinite(out.balance);
  return out;
}

TEST(HyperelasticHex, ShakenOgdenBlockConservesEnergy) {
  // (PR, amplitude mm/ms, balance bound). Measured: 0.0036 at PR 0.495 / 80 mm/ms; 0.0165
  // at PR 0.49998 / 30 mm/ms, where the bulk wave (K 25000 G) sets the step below LCTM and
  // the explicit update's own error of a stiff breathing mode dominates (the old F: the same).
  for (auto [pr, amplitude, bound] : {std::tuple{0.495, 80.0, 0.01}, std::tuple{0.49998, 30.0, 0.03}}) {
    const Shake r = shake(pr, amplitude);
    ASSERT_TRUE(r.ok) << pr;
    EXPECT_LT(r.balance, bound) << "PR " << pr;
    EXPECT_GT(r.least_internal, -1e-3 * r.e0) << "PR " << pr << ": the Ogden stress did work it never stored (J)";
  }
}

// An element driven through itself (the top face of a 10 mm cube of the occupant model's
// flesh at 1000 mm/ms, 100 mm per step): the run stops at the step it inverts, naming the
// element, its part and the time (LS-DYNA's negative-volume error termination), with
// finite energies, instead of handing the law a det F <= 0.
TEST(HyperelasticHex, InvertedElementStopsTheRunNamingElementPartAndTime) {
  std::string deck = "*KEYWORD\n" + test::box_mesh({.lx = 10, .ly = 10, .lz = 10, .part = 3, .first_element = 42}) +
                     "*PART\nflesh\n         3         3         3\n*SECTION_SOLID\n         3         1\n"
                     "*HOURGLASS\n         3         5       0.1\n"
                     "*MAT_OGDEN_RUBBER\n         3    1.1E-6   0.49998\n    3.5E-8\n      20.0\n"
                     "*INITIAL_VELOCITY_NODE\n         5       0.0       0.0   -1000.0\n         6       0.0       0.0   -1000.0\n"
                     "         7       0.0       0.0   -1000.0\n         8       0.0       0.0   -1000.0\n"
                     "*CONTROL_TERMINATION\n       1.0\n*END\n";
  auto m = test::compile_deck(deck, /*allow_warnings=*/true);  // IHQ 5: a note
  ASSERT_TRUE(m);
  model::State s = model::make_state(*m);
  solver::Workspace w = solver::make_workspace(*m);
  solver::initialize(*m, s, w);
  int steps = 0;
  while (steps < 10 && solver::step(*m, s, w)) ++steps;
  ASSERT_TRUE(s.stop.stopped) << "the element did not invert in 10 steps";
  EXPECT_LT(steps, 3);
  EXPECT_NE(s.stop.reason.find("negative volume in solid element 42"), std::string::npos) << s.stop.reason;
  EXPECT_EQ(s.stop.element_id, 42);
  EXPECT_EQ(s.stop.part_id, 3);
  EXPECT_GT(s.stop.time, 0.0);
  EXPECT_EQ(s.stop.time, s.time);
  EXPECT_TRUE(std::isfinite(s.energy.internal) && std::isfinite(s.energy.kinetic));
}

}  // namespace
}  // namespace hbm
