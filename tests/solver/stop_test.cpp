// A run that goes unstable stops with the element, part, time and cycle, and still
// writes its last state and all histories (files complete, no .part left).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "deck_fixture.hpp"
#include "hbm/model/state.hpp"
#include "hbm/output/output_set.hpp"
#include "hbm/solver/run.hpp"
#include "hbm/solver/solver.hpp"

namespace hbm {
namespace {

TEST(Stop, UnstableRunNamesTheElementAndKeepsItsOutput) {
  // Node 1 is thrown through its element: the element turns inside out in one step.
  test::Box box{.nx = 3, .ny = 3, .nz = 3, .lx = 3.0, .ly = 3.0, .lz = 3.0, .part = 7, .first_element = 100};
  auto m = test::compile_deck("*KEYWORD\n" + test::box_mesh(box) +
                              "*PART\nblock\n         7         1         1\n*SECTION_SOLID\n         1         1\n"
                              "*MAT_ELASTIC\n         1    7.8e-6     210.0       0.3\n"
                              "*INITIAL_VELOCITY_NODE\n         1     1.0e7     1.0e7     1.0e7\n"
                              "*CONTROL_TERMINATION\n       1.0\n"
                              "*DATABASE_GLSTAT\n    0.0001\n*DATABASE_MATSUM\n    0.0001\n"
                              "*DATABASE_NODOUT\n    0.0001\n*DATABASE_HISTORY_NODE\n         1\n"
                              "*DATABASE_BINARY_D3PLOT\n       0.1\n*END\n");
  ASSERT_TRUE(m);
  const auto dir = std::filesystem::temp_directory_path() / "hbm_stop_test";
  std::filesystem::remove_all(dir);
  model::State s = model::make_state(*m);
  solver::RunSummary summary;
  {
    output::OutputSet out(*m, dir, {"stop test", "test.k"});
    summary = solver::run(*m, s, {}, &out);
  }
  ASSERT_TRUE(summary.stop.stopped);
  EXPECT_GT(summary.stop.cycle, 0);
  EXPECT_LT(summary.stop.time, 1.0);
  EXPECT_EQ(summary.stop.element_id, 100);  // the corner element holding node 1
  EXPECT_EQ(summary.stop.part_id, 7);
  EXPECT_NE(summary.stop.reason.find("negative volume in solid element 100"), std::string::npos) << summary.stop.reason;
  for (const char* name : {"glstat", "glstat.csv", "matsum.csv", "nodout.csv", "d3plot.pvd"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  // The last glstat row is the state at the stop.
  std::ifstream csv(dir / "glstat.csv");
  std::string line, last;
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  EXPECT_EQ(std::stoll(last.substr(last.find(',') + 1)), summary.stop.cycle);
  std::filesystem::remove_all(dir);
}

TEST(Stop, EnergyStopNamesTheElementThatMadeTheEnergy) {
  test::Box box{.nx = 2, .ny = 2, .nz = 2, .lx = 2.0, .ly = 2.0, .lz = 2.0, .part = 7, .first_element = 100};
  auto m = test::compile_deck("*KEYWORD\n" + test::box_mesh(box) +
                              "*PART\nblock\n         7         1         1\n*SECTION_SOLID\n         1         1\n"
                              "*MAT_ELASTIC\n         1    7.8e-6     210.0       0.3\n*CONTROL_TERMINATION\n       1.0\n*END\n");
  ASSERT_TRUE(m);
  model::State s = model::make_state(*m);
  s.stop = {true, "energy ratio 11 is outside [0.5, 2]", 0, 0, 0, 1.0, 10};
  solver::name_energy_source(*m, s);
  EXPECT_EQ(s.stop.element_id, 0) << "no element below zero: none named";
  // The lane of element 105 went below zero, another lane less so.
  const model::SolidBlock& block = m->solid_blocks[0];
  int lane = -1;
  for (int l = 0; l < block.n; ++l)
    if (m->solid_element_id[static_cast<std::size_t>(block.element_begin + l)] == 105) lane = l;
  ASSERT_GE(lane, 0);
  s.solid[0].internal_energy[static_cast<std::size_t>(lane)] = -43.0;
  s.solid[0].internal_energy[static_cast<std::size_t>(lane == 0 ? 1 : 0)] = -2.0;
  solver::name_energy_source(*m, s);
  EXPECT_EQ(s.stop.element_id, 105);
  EXPECT_EQ(s.stop.part_id, 7);
  EXPECT_NE(s.stop.reason.find("solid element 105, part 7, -43"), std::string::npos) << s.stop.reason;
}

}  // namespace
}  // namespace hbm
