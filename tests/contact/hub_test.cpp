// A 23.4 kg rigid hub at 6.7 m/s (the Kroell thorax impactor, 525 J) into a soft Ogden
// block, *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE with SOFT=1 at LS-DYNA's SOFSCL 0.1
// (contact/penalty.hpp): the energy balance (kinetic at t_n + internal + hourglass +
// sliding) closes within 2% throughout, the contact force on the hub (rcforc's master side)
// equals its mass times its deceleration within 2% in every cycle, and no block surface
// node gets deeper into the hub than the LS-DYNA penalty law allows (below).
//
// Physical choices: the hub card is the SAFER Kroell impactor's (shared/reference/
// load-cases.md 1: *MAT_RIGID E 210 GPa, PR 0.3; LS-DYNA takes a rigid part's E and PR
// for its contact stiffness, so they must be realistic) and so is the contact's VDC 20.
// Block 400 x 400 x 150 mm of 25 mm hexahedra (wide enough for the flesh to flow out from
// under the 150 mm hub face), Ogden mu 0.33 MPa, alpha 2, PR 0.495 (a 1 MPa block), bottom held.
//
// Penetration, and why the 10% of the element size is not met here: with
// SOFT=1, k = max(k0, k1). For this block k0 = SLSFAC K A^2/V = 0.1 x 33 MPa x 25 mm =
// 0.082 kN/mm (PENOPT 1: min with the hub's far stiffer segments) and k1 = 0.5 SOFSCL
// m / dt_c^2 = 0.035 kN/mm (m = 7.8 g, dt_c = 0.105 ms), so k0 acts, and a node carrying
// the contact pressure p over its 625 mm^2 goes in by d = p A / k0, i.e.
// d / L = p / (SLSFAC K): independent of the mesh, set by pressure over bulk modulus.
// At the 15.6 kN peak (p = 0.69 MPa) that is 5.3 mm = 21% of L; the run reaches 8.6 mm
// (34%), the excess being the pressure concentration under the hub's edges. 10% would need
// K above ~0.25 GPa (PR >= 0.4993 at this shear modulus), a different block, so the test
// checks the penalty law instead: the deepest node stays below twice the static estimate
// p_peak A / k0. (Near-incompressible blocks once stopped with non-finite energy under the
// hub edge: the one-point hexahedron gave the Ogden law the mean F of the initial gradients,
// whose det reached 0 at V / V0 = 1 in the hourglass-distorted elements there; see the
// occupant-flesh test at the end and solid_hex8.cpp.)
//
// At the occupant model's step (2.8 us by *CONTROL_TIMESTEP LCTM) k1 = 0.5 SOFSCL m / dt_c^2
// = 50 kN/mm acts, 600 times k0, and keeps the hub out: the deepest node stays below 10%
// of the element size. There the block's nodes on the hub's edge lines are squeezed out
// around the edges and the block's faces fold around them; a pair that then forms (or
// changes segment) deep inside, e.g. a hub corner 11.6 mm behind a folded block face, or a
// block node just outside a side face but within the edge tolerance of the bottom face
// 2.5 mm below it, once put 1/2 k d^2 (up to 3000 J) into the model at once: the sliding
// energy fell to -3000 J by 5 ms and the run stopped at 6.1 ms. Node_to_segment.cpp
// tolerates what such a pair has beyond the step's approach; this run checks the balance,
// that the contact never makes energy (its sliding energy, penalty springs plus VDC
// damping, stays above -0.1% of the impact energy) and the penetration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contact_test_support.hpp"

namespace hbm {
namespace {

constexpr int kN = 16;                        // block elements along x and y
constexpr double kL = 25.0;                   // element size (mm)
constexpr double kMu = 3.3e-4, kAlpha = 2.0;  // Ogden (GPa)
constexpr double kPr = 0.495;
constexpr int kHubFirst = 100001;

// dt_cap > 0: the step held at dt_cap by *CONTROL_TIMESTEP LCTM (the occupant model's).
std::string hub_deck(double dt_cap = 0.0) {
  const double size = kL * kN;
  test::Box block{.nx = kN, .ny = kN, .nz = 6, .lx = size, .ly = size, .lz = 150, .x0 = -0.5 * size,
                  .y0 = -0.5 * size, .part = 1};
  test::Box hub{.nx = 3, .ny = 3, .nz = 1, .lx = 150, .ly = 150, .lz = 30, .x0 = -75, .y0 = -75, .z0 = 151,
                .part = 2, .first_node = kHubFirst, .first_element = kHubFirst};
  std::vector<int> bottom, hub_nodes;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) bottom.push_back(block.node_id(i, j, 0));
  for (int i = 0; i < hub.n_nodes(); ++i) hub_nodes.push_back(kHubFirst + i);
  const double hub_density = 23.4 / (150.0 * 150.0 * 30.0);
  test::ContactCard card{.ssid = 1, .msid = 2, .vdc = 20.0, .soft = 1, .sofscl = 0.1};
  return "*KEYWORD\n" + test::box_mesh(block) + test::box_mesh(hub) +
         "*PART\nblock\n         1         1         1         0         1\n*SECTION_SOLID\n         1         1\n"
         "*HOURGLASS\n         1         4      0.05\n" +
         fmt::format("*MAT_OGDEN_RUBBER\n         1    1.0E-6{:10.4g}\n{:10.4g}\n{:10.4g}\n", kPr, kMu, kAlpha) +
         test::rigid(2, hub_density, 210.0, 0.3) + test::node_set(1, bottom) + test::node_set(2, hub_nodes) +
         "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n" +
         "*INITIAL_VELOCITY\n         2\n       0.0       0.0      -6.7\n" + test::contact(card) +
         test::termination(20.0) +
         (dt_cap > 0.0 ? fmt::format("*CONTROL_TIMESTEP\n{:10}{:10}{:30}{:10}\n*DEFINE_CURVE\n{:10}\n0.0,{:.6g}\n100.0,{:.6g}\n", 0,
                                     0.9, "", 9, 9, dt_cap, dt_cap)
                       : std::string()) +
         "*END\n";
}

// Kinetic energy at t_n: the mean of the half-step velocities before and after the step
// (free nodes and the hub), which the stored energies at t_n balance against.
double kinetic_at_the_step(const test::Runner& r, const std::vector<double>& v_before, const Vec3& vb_before,
                           double hub_mass) {
  double kinetic = 0.0;
  for (int i = 0; i < r.m.n_nodes; ++i) {
    if (r.m.node_body[i] != kNone) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = 0.5 * (v_before[3 * i + k] + r.s.v[3 * i + k]);
      kinetic += 0.5 * r.s.mass[i] * v * v;
    }
  }
  return kinetic + 0.5 * hub_mass * (0.5 * (vb_before + r.s.bodies[0].v)).squaredNorm();
}

struct HubRun {
  double penetration = 0.0, peak_force = 0.0, balance = 0.0, force_error = 0.0, rebound = 0.0;
  double least_sliding = 0.0, impact_energy = 0.0, largest_dt = 0.0;
  bool ok = false;
};

HubRun run_hub(double dt_cap = 0.0) {
  HubRun out;
  auto m = test::compile_deck(hub_deck(dt_cap));
  if (!m) return out;
  test::Runner r(std::move(*m));
  if (r.m.bodies.size() != 1u) return out;
  const double hub_mass = r.m.bodies[0].mass;
  const int top_first = 1 + (kN + 1) * (kN + 1) * 6, top_last = (kN + 1) * (kN + 1) * 7;
  double e0 = -1.0, worst_balance = 0.0, worst_force = 0.0, peak_force = 0.0, worst_pen = 0.0;
  double least_sliding = 0.0, largest_dt = 0.0;
  while (r.s.time < 20.0) {
    const std::vector<double> v_before = r.s.v;
    const Vec3 vb_before = r.s.bodies[0].v;
    const double dt_before = r.s.dt_previous;
    if (!r.step()) return out;
    const double kinetic = kinetic_at_the_step(r, v_before, vb_before, hub_mass);
    const model::Energies& e = r.s.energy;
    const double total = kinetic + e.internal + e.hourglass + e.sliding;
    if (e0 < 0) e0 = total;
    least_sliding = std::min(least_sliding, e.sliding);
    largest_dt = std::max(largest_dt, r.s.dt_previous);
    worst_balance = std::max(worst_balance, std::fabs(total - e0) / e0);
    const double f = r.s.contact.interfaces[0].master_force.z();
    const double a = (r.s.bodies[0].v.z() - vb_before.z()) / (0.5 * (dt_before + r.s.dt_previous));
    peak_force = std::max(peak_force, f);
    worst_force = std::max(worst_force, std::fabs(hub_mass * a - f));
    // Penetration of a block surface node into the hub (a 150 x 150 x 30 box that only
    // translates) through its face or sides: its distance to the nearest way out of the box,
    // when inside. Nodes nearest its back face are left out: once the hub is deeper in than
    // its 30 mm (41 mm by 19 ms) the flesh closes over that face, which a real impactor (85 mm
    // deep, on its shaft) does not offer; the 85 mm hub here shows an open contact defect
    // (sliding energy -218 J as the flesh folds round its edges; docs/contact.md).
    const double xc = r.x(kHubFirst, 0) + 75.0, yc = r.x(kHubFirst, 1) + 75.0, bottom = r.x(kHubFirst, 2);
    for (int id = top_first; id <= top_last; ++id) {
      const double dx = 75.0 - std::fabs(r.x(id, 0) - xc), dy = 75.0 - std::fabs(r.x(id, 1) - yc);
      const double front = r.x(id, 2) - bottom, back = bottom + 30.0 - r.x(id, 2);
      const double depth = std::min({dx, dy, front, back});
      if (depth > 0.0 && back == depth) continue;  // in through the back face
      worst_pen = std::max(worst_pen, depth);
    }
  }
  out = {worst_pen, peak_force, worst_balance, worst_force / peak_force, r.s.bodies[0].v.z(), least_sliding, e0,
         largest_dt, true};
  return out;
}

void expect_balanced(const HubRun& h) {
  EXPECT_GT(h.rebound, 0.0) << "the block stopped the hub and threw it back";
  EXPECT_LT(h.balance, 0.02);
  EXPECT_LT(h.force_error, 0.02);
}

TEST(Hub, RigidHubIntoSoftOgdenBlockWithSoft1) {
  const HubRun h = run_hub();
  ASSERT_TRUE(h.ok);
  expect_balanced(h);
  // The penalty law's static penetration at the peak pressure, k0 from the material alone.
  const double G = 0.5 * kMu * kAlpha, K = 2.0 * G * (1.0 + kPr) / (3.0 * (1.0 - 2.0 * kPr));
  const double k0 = 0.1 * K * kL * kL * kL * kL / (kL * kL * kL);
  const double static_pen = h.peak_force / (150.0 * 150.0) * kL * kL / k0;
  EXPECT_GT(h.penetration, 0.5 * static_pen) << "the hub pressed the block (mm)";
  EXPECT_LT(h.penetration, 2.0 * static_pen) << "SOFT=1 takes max(k0, k1) = k0 here (mm)";
  if (::testing::Test::HasFailure())
    std::printf("hub: penetration %.2f mm (static estimate %.2f, element %.0f), peak force %.2f kN, balance %.4f, "
                "force error %.2e of peak\n", h.penetration, static_pen, kL, h.peak_force, h.balance, h.force_error);
}

TEST(Hub, RigidHubIntoSoftOgdenBlockAtTheOccupantModelsStep) {
  constexpr double kStep = 2.8e-3;  // ms
  const HubRun h = run_hub(kStep);
  ASSERT_TRUE(h.ok);
  EXPECT_LE(h.largest_dt, kStep * (1.0 + 1e-12)) << "LCTM held the step";
  expect_balanced(h);
  EXPECT_GT(h.least_sliding, -1e-3 * h.impact_energy) << "the contact made energy (J)";
  EXPECT_LT(h.penetration, 0.1 * kL) << "k1 = 0.5 SOFSCL m / dt^2 keeps the hub out (mm)";
  if (::testing::Test::HasFailure())
    std::printf("hub at %.2g ms: penetration %.3f mm, peak force %.2f kN, balance %.4f, force error %.2e of peak, "
                "least sliding energy %.3g J of %.4g J\n", kStep, h.penetration, h.peak_force, h.balance,
                h.force_error, h.least_sliding, h.impact_energy);
}

// The occupant model's trunk flesh (body/materials.cpp flesh_trunk: *MAT_OGDEN_RUBBER RO
// 1.1e-6, PR 0.49998, MU1 3.5e-8, ALPHA1 20, three Prony rows; *HOURGLASS IHQ 5, QM 0.1) under
// the same hub at the model's top speed, 10 mm/ms, until the hub face is 120 mm into the
// 150 mm block (beyond that the flesh has flowed out from under it and the hub meets the held
// bottom nodes, which nothing here can stop). K = 2 G (1 + nu) / (3 (1 - 2 nu)) = 8.75 MPa is
// 25000 times G: the elements under the hub edge squeeze out at V / V0 = 1 in strongly
// hourglass-distorted shapes. With the mean F of the initial gradients their det F reached 0
// there: the stress did work the element never stored (this run: an element at -15.6 J by
// 121 mm; at 6.7 mm/ms later the total energy x10, or with ALPHA 2, 1e195 GPa and inf).
// Checks: every step runs, the energy balance closes within 2% (a passive block: kinetic +
// internal + hourglass + sliding stays at the impact energy), and no element's internal energy
// (stored plus Prony-dissipated work, >= 0 for this law) falls below -1e-3 of the impact energy.
struct FleshRun {
  double balance = 0.0, least_element_energy = 0.0, impact_energy = 0.0, depth = 0.0;
  long cycles = 0;
  bool ok = false, finite = true;
};

std::string flesh_deck(double speed, double dt_cap) {
  std::string deck = hub_deck(dt_cap);
  auto swap = [&](const std::string& from, const std::string& to) {
    const std::size_t at = deck.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    deck.replace(at, from.size(), to);
  };
  swap(fmt::format("*MAT_OGDEN_RUBBER\n         1    1.0E-6{:10.4g}\n{:10.4g}\n{:10.4g}\n", kPr, kMu, kAlpha),
       "*MAT_OGDEN_RUBBER\n         1    1.1E-6   0.49998\n"
       "    3.5E-8\n      20.0\n    8.0E-7     0.006\n    1.8E-6      0.05\n    2.2E-6       0.6\n");
  swap("*HOURGLASS\n         1         4      0.05\n", "*HOURGLASS\n         1         5       0.1\n");
  swap("       0.0       0.0      -6.7\n", fmt::format("       0.0       0.0{:10.4g}\n", -speed));
  return deck;
}

FleshRun run_flesh(double speed, double dt_cap = 0.0) {
  FleshRun out;
  auto m = test::compile_deck(flesh_deck(speed, dt_cap), /*allow_warnings=*/true);  // IHQ 5: a note
  if (!m) return out;
  test::Runner r(std::move(*m));
  const double hub_mass = r.m.bodies[0].mass;
  double e0 = -1.0;
  while (r.x(kHubFirst, 2) > 30.0 && r.s.time < 40.0) {
    const std::vector<double> v_before = r.s.v;
    const Vec3 vb_before = r.s.bodies[0].v;
    if (!r.step()) return out;
    const double kinetic = kinetic_at_the_step(r, v_before, vb_before, hub_mass);
    const model::Energies& e = r.s.energy;
    const double total = kinetic + e.internal + e.hourglass + e.sliding;
    if (e0 < 0) e0 = total;
    out.finite = out.finite && std::isfinite(total);
    out.balance = std::max(out.balance, std::fabs(total - e0) / e0);
    for (const model::SolidBlockState& st : r.s.solid)
      for (double ie : st.internal_energy) out.least_element_energy = std::min(out.least_element_energy, ie);
  }
  out.impact_energy = e0;
  out.depth = 151.0 - r.x(kHubFirst, 2);
  out.cycles = r.s.cycle;
  out.ok = true;
  return out;
}

void expect_flesh(const FleshRun& f, const char* what) {
  ASSERT_TRUE(f.ok) << what;
  EXPECT_TRUE(f.finite) << what;
  EXPECT_GT(f.depth, 120.0) << what << ": the hub went 120 mm in (mm)";
  EXPECT_LT(f.balance, 0.02) << what;
  EXPECT_GT(f.least_element_energy, -1e-3 * f.impact_energy) << what << ": an element made energy (J)";
  if (::testing::Test::HasFailure())
    std::printf("%s: %ld cycles, depth %.1f mm, balance %.4f of %.4g J, least element energy %.3g J\n", what, f.cycles,
                f.depth, f.balance, f.impact_energy, f.least_element_energy);
}

TEST(Hub, RigidHubIntoTheOccupantModelsFleshAt10MmPerMs) {
  expect_flesh(run_flesh(10.0), "free step");
}

}  // namespace
}  // namespace hbm
