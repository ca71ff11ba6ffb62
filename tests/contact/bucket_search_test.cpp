// Broad phase (contact/bucket_search.cpp): the candidates of the hashed grid are exactly the
// segments whose inflated box holds the node (checked against all pairs by brute force, on
// a curved and a flat surface), a single surface never lists a node's own segments, and the
// lists are the same for one and two threads; on a jittered, shuffled mesh also the same for
// one, two and three threads, down to the hashed table, and holding every segment a point
// of which lies within the search margin of the node.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "contact_test_support.hpp"
#include "hbm/contact/bucket_search.hpp"
#include "hbm/contact/surface.hpp"

namespace hbm {
namespace {

struct Fixture {
  model::Model m;
  contact::Surface top, bottom;
};

// Two plates of 36 x 36 x 1 elements (2738 surface nodes each: above the threshold of the
// parallel loops), the upper one bent and shifted so that the gap between the facing
// surfaces varies from touching to several elements.
Fixture make_fixture() {
  test::Box a{.nx = 36, .ny = 36, .nz = 1, .lx = 12, .ly = 12, .lz = 1, .part = 1};
  test::Box b{.nx = 36, .ny = 36, .nz = 1, .lx = 12, .ly = 12, .lz = 1, .x0 = 0.1, .y0 = -0.13, .z0 = 1.05, .part = 2,
              .first_node = 10001, .first_element = 10001};
  std::string mesh_b = test::box_mesh(b);
  auto m = test::compile_deck("*KEYWORD\n" + test::box_mesh(a) + mesh_b + test::elastic(1, 1e-6, 1.0, 0.3) +
                              test::elastic(2, 1e-6, 1.0, 0.3) + test::termination(1.0) + "*END\n");
  Fixture f{std::move(*m), {}, {}};
  // Bend the upper block: z += 0.02 (x - 6)^2.
  for (int n = 0; n < f.m.n_nodes; ++n)
    if (f.m.node_id[n] > 10000) f.m.node_x0[3 * n + 2] += 0.02 * std::pow(f.m.node_x0[3 * n] - 6.0, 2);
  contact::SurfaceOptions o;
  f.bottom = contact::build_surface(f.m, contact::exterior_faces(f.m, {1, 0}), {}, o);
  f.top = contact::build_surface(f.m, contact::exterior_faces(f.m, {0, 1}), {}, o);
  return f;
}

contact::PassState pass_for(const contact::Surface& slave) {
  contact::ContactModel cm;
  contact::Interface in;
  in.side[0] = slave;
  in.passes = {contact::Pass{0, 1, false}};
  cm.interfaces.push_back(in);
  return make_contact_state(cm).interfaces[0].pass[0];
}

// All (node, segment) pairs whose inflated box holds the node.
std::set<std::pair<int, int>> brute_force(const contact::Surface& slave, const contact::Surface& master,
                                          const double* x, double margin, bool self) {
  std::set<std::pair<int, int>> out;
  double offset = 0.0;
  for (double o : slave.node_offset) offset = std::max(offset, o);
  for (int j = 0; j < slave.n_nodes(); ++j) {
    const double* p = x + 3 * slave.node[j];
    for (int s = 0; s < master.n_segments(); ++s) {
      const contact::Segment& g = master.segment[s];
      if (self && std::find(g.begin(), g.end(), slave.node[j]) != g.end()) continue;
      const double inflate = margin + offset + master.segment_offset[s] + master.segment_depth_limit[s];
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        double lo = 1e300, hi = -1e300;
        for (NodeIndex n : g) {
          lo = std::min(lo, x[3 * n + k]);
          hi = std::max(hi, x[3 * n + k]);
        }
        inside = inside && p[k] >= lo - inflate && p[k] <= hi + inflate;
      }
      if (inside) out.insert({j, s});
    }
  }
  return out;
}

std::set<std::pair<int, int>> listed(const contact::PassState& ps, int n) {
  std::set<std::pair<int, int>> out;
  for (int j = 0; j < n; ++j)
    for (int c = ps.candidate_begin[j]; c < ps.candidate_begin[j + 1]; ++c) out.insert({j, ps.candidate_segment[c]});
  return out;
}

TEST(BucketSearch, CandidatesEqualBruteForce) {
  Fixture f = make_fixture();
  for (double margin : {0.05, 0.3, 1.5}) {
    contact::PassState ps = pass_for(f.top);
    const long n = contact::find_candidates(f.top, f.bottom, f.m.node_x0.data(), false, margin, ps);
    const auto expected = brute_force(f.top, f.bottom, f.m.node_x0.data(), margin, false);
    EXPECT_EQ(n, static_cast<long>(expected.size()));
    EXPECT_TRUE(listed(ps, f.top.n_nodes()) == expected) << "margin " << margin;
    EXPECT_GT(expected.size(), 0u);
  }
}

TEST(BucketSearch, SingleSurfaceSkipsOwnSegments) {
  Fixture f = make_fixture();
  contact::PassState ps = pass_for(f.bottom);
  contact::find_candidates(f.bottom, f.bottom, f.m.node_x0.data(), true, 0.25, ps);
  EXPECT_TRUE(listed(ps, f.bottom.n_nodes()) == brute_force(f.bottom, f.bottom, f.m.node_x0.data(), 0.25, true));
  for (int j = 0; j < f.bottom.n_nodes(); ++j)
    for (int c = ps.candidate_begin[j]; c < ps.candidate_begin[j + 1]; ++c) {
      const contact::Segment& g = f.bottom.segment[ps.candidate_segment[c]];
      EXPECT_EQ(std::find(g.begin(), g.end(), f.bottom.node[j]), g.end());
    }
}

TEST(BucketSearch, SameListsForOneAndTwoThreads) {
  Fixture f = make_fixture();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  contact::PassState one = pass_for(f.top);
  contact::find_candidates(f.top, f.bottom, f.m.node_x0.data(), false, 0.5, one);
  omp_set_num_threads(2);
  contact::PassState two = pass_for(f.top);
  contact::find_candidates(f.top, f.bottom, f.m.node_x0.data(), false, 0.5, two);
  omp_set_num_threads(saved);
  EXPECT_EQ(one.candidate_begin, two.candidate_begin);
  EXPECT_EQ(one.candidate_segment, two.candidate_segment);
}

// Two wavy sheets of n x n jittered quadrilaterals (every fifth split into two triangles),
// 0.8 apart with the waves out of phase (gaps from touching to about 1.5), facing each
// other: free segments made by build_surface, with the node numbers and the segment order
// shuffled so that neighbours in space are far apart in the arrays.
struct Shuffled {
  model::Model m;
  contact::Surface lower, upper, both;  // both: the two sheets as one single-surface side
};
Shuffled make_shuffled(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const int per_sheet = (n + 1) * (n + 1);
  Shuffled f;
  f.m.n_nodes = 2 * per_sheet;
  f.m.node_x0.resize(3 * static_cast<std::size_t>(f.m.n_nodes));
  std::vector<NodeIndex> number(static_cast<std::size_t>(f.m.n_nodes));
  std::iota(number.begin(), number.end(), 0);
  std::shuffle(number.begin(), number.end(), rng);
  std::vector<contact::Face> faces[2];
  for (int sheet = 0; sheet < 2; ++sheet) {
    auto id = [&](int i, int j) { return number[sheet * per_sheet + i + (n + 1) * j]; };
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        double* x = &f.m.node_x0[3 * static_cast<std::size_t>(id(i, j))];
        x[0] = i + jitter(rng);
        x[1] = j + jitter(rng);
        x[2] = 0.8 * sheet + 0.5 * std::sin(0.4 * x[0] + 1.5 * sheet) * std::cos(0.3 * x[1]) + 0.5 * jitter(rng);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        contact::Segment q = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        if (sheet == 1) std::swap(q[1], q[3]);
        if ((i + j) % 5 == 0) {
          faces[sheet].push_back({.nodes = {q[0], q[1], q[2], q[2]}});
          faces[sheet].push_back({.nodes = {q[0], q[2], q[3], q[3]}});
        } else {
          faces[sheet].push_back({.nodes = q});
        }
      }
    std::shuffle(faces[sheet].begin(), faces[sheet].end(), rng);
  }
  f.lower = contact::build_surface(f.m, faces[0], {}, {});
  f.upper = contact::build_surface(f.m, faces[1], {}, {});
  faces[0].insert(faces[0].end(), faces[1].begin(), faces[1].end());
  f.both = contact::build_surface(f.m, faces[0], {}, {});
  return f;
}

// Pairs (node, segment) with a point of the segment within `margin` of the node, the
// segment sampled on an 11 x 11 grid of its bilinear map (triangles: N4 = N3).
std::set<std::pair<int, int>> within(const contact::Surface& slave, const contact::Surface& master, const double* x,
                                     double margin, bool self) {
  std::set<std::pair<int, int>> out;
  for (int j = 0; j < slave.n_nodes(); ++j) {
    const double* p = x + 3 * slave.node[j];
    for (int s = 0; s < master.n_segments(); ++s) {
      const contact::Segment& g = master.segment[s];
      if (self && std::find(g.begin(), g.end(), slave.node[j]) != g.end()) continue;
      const double* c[4] = {x + 3 * g[0], x + 3 * g[1], x + 3 * g[2], x + 3 * g[3]};
      if (std::abs(c[0][0] - p[0]) > 3.0 || std::abs(c[0][1] - p[1]) > 3.0) continue;  // segments are below 2 wide
      bool near = false;
      for (int a = 0; a <= 10 && !near; ++a)
        for (int b = 0; b <= 10 && !near; ++b) {
          const double u = 0.1 * a, v = 0.1 * b, w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
          double d2 = 0.0;
          for (int k = 0; k < 3; ++k) {
            const double q = w[0] * c[0][k] + w[1] * c[1][k] + w[2] * c[2][k] + w[3] * c[3][k];
            d2 += (q - p[k]) * (q - p[k]);
          }
          near = d2 <= margin * margin;
        }
      if (near) out.insert({j, s});
    }
  }
  return out;
}

TEST(BucketSearch, ShuffledMeshSameForAnyThreadCountAndComplete) {
  const Shuffled f = make_shuffled(48, 20261212);
  // Above the 2048 items from which the grid build and the queries run in parallel.
  ASSERT_GT(f.lower.n_segments(), 2048);
  ASSERT_GT(f.upper.n_nodes(), 2048);
  const int saved = omp_get_max_threads();
  for (const bool self : {false, true}) {
    const contact::Surface& slave = self ? f.both : f.upper;
    const contact::Surface& master = self ? f.both : f.lower;
    for (const double margin : {0.3, 1.0}) {
      SCOPED_TRACE(testing::Message() << "self " << self << " margin " << margin);
      std::vector<contact::PassState> runs;
      for (const int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        runs.push_back(pass_for(slave));
        contact::find_candidates(slave, master, f.m.node_x0.data(), self, margin, runs.back());
      }
      omp_set_num_threads(saved);
      for (std::size_t r = 1; r < runs.size(); ++r) {
        EXPECT_EQ(runs[0].candidate_begin, runs[r].candidate_begin);
        EXPECT_EQ(runs[0].candidate_segment, runs[r].candidate_segment);
        EXPECT_EQ(runs[0].grid.bucket_begin, runs[r].grid.bucket_begin);
        EXPECT_EQ(runs[0].grid.bucket_end, runs[r].grid.bucket_end);
        EXPECT_EQ(runs[0].grid.item, runs[r].grid.item);
      }
      // Each node's list increasing (node order, then segment order) and the box brute force.
      const contact::PassState& ps = runs[0];
      for (int j = 0; j < slave.n_nodes(); ++j)
        for (int c = ps.candidate_begin[j] + 1; c < ps.candidate_begin[j + 1]; ++c)
          ASSERT_LT(ps.candidate_segment[c - 1], ps.candidate_segment[c]) << "node " << j;
      const auto boxes = brute_force(slave, master, f.m.node_x0.data(), margin, self);
      EXPECT_TRUE(listed(ps, slave.n_nodes()) == boxes);
      // Every segment within the margin is a candidate (the boxes hold more).
      const auto near = within(slave, master, f.m.node_x0.data(), margin, self);
      const auto found = listed(ps, slave.n_nodes());
      EXPECT_GT(near.size(), static_cast<std::size_t>(slave.n_nodes()) / 4) << near.size() << " of " << boxes.size();
      for (const auto& pair : near)
        ASSERT_TRUE(found.count(pair)) << "node " << pair.first << " segment " << pair.second;
    }
  }
}

}  // namespace
}  // namespace hbm
