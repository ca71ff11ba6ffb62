// The default (9 mm) M50 deck compiles as `hbm check --strict` compiles it (read_deck, then
// model::compile with runnable = false, warnings counted as errors): no error, no warning.
// And its one tied contact, ribcage_tied_to_flesh, ties every node of its secondary set
// (the compile leaves out untied, rigid, main-surface and twice-tied nodes, so equal counts
// mean none of those is listed), each on its segment (the generator seats them there), the
// flesh on the ribs, cartilages and sternum and the end of every costal cartilage 1-10 on
// the sternum (1-7) or the cartilage above (8-10).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "hbm/body/generate.hpp"
#include "hbm/contact/projection.hpp"
#include "hbm/io/keyword/reader.hpp"
#include "hbm/model/compile.hpp"

namespace hbm::body {
namespace {

struct Compiled {
  BodyModel model{9.0};
  Diagnostics diagnostics;
  std::optional<model::Model> compiled;
  std::vector<std::string> node_part;  // a part of each node (by element), "" for none
};

const Compiled& compiled() {
  static const Compiled* c = [] {
    auto* r = new Compiled;
    GenerateOptions options;  // the default mesh size, 9 mm
    GenerateReport report;
    r->model = generate_m50(options, &report);
    const auto dir = std::filesystem::temp_directory_path() / ("hbm_deck_compiles_" + std::to_string(::getpid()));
    write_m50(r->model, options, report, dir);
    r->diagnostics.set_strict(true);
    const keyword::Deck deck = keyword::read_deck(dir / "main.k", r->diagnostics);
    if (!r->diagnostics.has_errors())
      r->compiled = model::compile(deck, r->diagnostics, model::CompileOptions{.runnable = false});
    std::filesystem::remove_all(dir);
    const Mesh& mesh = r->model.mesh;
    r->node_part.assign(mesh.nodes.size(), "");
    for (const Shell& s : mesh.shells)
      for (int n : s.n) r->node_part[n] = mesh.parts[s.part].name;
    return r;
  }();
  return *c;
}

const contact::Tie* rib_tie(const model::Model& m) {
  for (const contact::Tie& t : m.contact.ties)
    if (t.title == "ribcage_tied_to_flesh") return &t;
  return nullptr;
}

TEST(M50DeckCompiles, StrictCheckHasNoErrorsAndNoWarnings) {
  const Compiled& c = compiled();
  ASSERT_TRUE(c.compiled.has_value()) << c.diagnostics.format_all();
  EXPECT_EQ(c.diagnostics.n_errors(), 0) << c.diagnostics.format_all();
  EXPECT_EQ(c.diagnostics.n_warnings(), 0) << c.diagnostics.format_all();
}

TEST(M50DeckCompiles, EveryRibTieSecondaryNodeIsTiedOnItsSegment) {
  const Compiled& c = compiled();
  ASSERT_TRUE(c.compiled.has_value());
  const model::Model& m = *c.compiled;
  const contact::Tie* tie = rib_tie(m);
  ASSERT_NE(tie, nullptr);
  const std::vector<int>& listed = c.model.node_sets.at("tie_slave");
  // Every listed node is tied (the deck lists no node twice).
  EXPECT_EQ(std::set<int>(listed.begin(), listed.end()).size(), listed.size());
  EXPECT_EQ(tie->node.size(), listed.size());
  // On its segment: the generator brings each node within half the tie distance (5 % of the
  // square root of the segment's area) of the flesh and onto the sternum or cartilage it is
  // tied to (rib_ties.hpp), measured here with the solver's projection as the normal gap
  // (gap0, the offset to the clamped point, also holds up to 2 % of a segment's size along it
  // for a node on the seam of two segments, contact/projection.hpp).
  auto x = [&](NodeIndex n) { return Vec3(m.node_x0[3 * n], m.node_x0[3 * n + 1], m.node_x0[3 * n + 2]); };
  double flesh_excess = -1e30, joint_gap = 0.0;
  for (std::size_t j = 0; j < tie->node.size(); ++j) {
    const contact::Segment& q = tie->master[j];
    contact::Projection pr;
    ASSERT_TRUE(contact::project_segment(&m.node_x0[3 * static_cast<std::size_t>(tie->node[j])], m.node_x0.data(),
                                         q[0], q[1], q[2], q[3], pr));
    EXPECT_TRUE(pr.inside) << "node " << m.node_id[tie->node[j]];
    const bool onto_flesh = c.node_part[static_cast<std::size_t>(m.node_id[q[0]] - 1)].empty();
    if (onto_flesh) {
      const double area = 0.5 * (x(q[2]) - x(q[0])).cross(x(q[3]) - x(q[1])).norm();
      flesh_excess = std::max(flesh_excess, std::fabs(pr.gap) - 0.5 * 0.05 * std::sqrt(area));
    } else {
      joint_gap = std::max(joint_gap, std::fabs(pr.gap));
    }
  }
  EXPECT_LE(flesh_excess, 1e-9);
  EXPECT_LT(joint_gap, 1e-6);
}

TEST(M50DeckCompiles, CartilageEndsAreTiedToTheSternumOrTheCartilageAbove) {
  const Compiled& c = compiled();
  ASSERT_TRUE(c.compiled.has_value());
  const model::Model& m = *c.compiled;
  const contact::Tie* tie = rib_tie(m);
  ASSERT_NE(tie, nullptr);
  // Deck node ids are mesh indices + 1 (deck_assembly.hpp).
  auto part_of = [&](NodeIndex n) { return c.node_part[static_cast<std::size_t>(m.node_id[n] - 1)]; };
  std::map<std::string, std::set<std::string>> partners;  // junction part -> parts it is tied onto
  int onto_flesh = 0;
  for (std::size_t j = 0; j < tie->node.size(); ++j) {
    const std::string& slave = part_of(tie->node[j]);
    const std::string master = part_of(tie->master[j][0]);
    if (master.empty()) ++onto_flesh;  // flesh faces have no shell
    if (slave.rfind("junction_", 0) == 0 && !master.empty()) partners[slave].insert(master);
  }
  EXPECT_GT(onto_flesh, 500);  // the ribs' and sternum's outer edge (about 640 nodes at 9 mm)
  for (int k = 1; k <= 10; ++k)
    for (const char* side : {"left", "right"}) {
      const std::string junction = "junction_" + std::to_string(k) + "_" + side;
      const std::string above = "_" + std::to_string(k - 1) + "_" + side;
      bool ok = false;
      for (const std::string& p : partners[junction])
        ok = ok || (k <= 7 ? p == "sternum" : p == "cartilage" + above || p == "junction" + above);
      EXPECT_TRUE(ok) << junction << " is not tied to " << (k <= 7 ? "the sternum" : "cartilage" + above);
    }
}

}  // namespace
}  // namespace hbm::body
