// Contact cost (issue 5). Two parts:
//  - BM_ContactSearch / BM_ContactForces: the bucket search and the penalty pass (pair
//    forces + assembly) of a symmetric two-pass surface-to-surface interface between two
//    flat sheets of quadrilateral segments (sides made by build_surface), the upper one
//    shifted by a third of a segment and pressed 1% of a segment into the lower one (every
//    node touches: the force pass's worst case). Sizes 10k, 100k and 1M segments in all (both sheets), 1 and 2 threads;
//    the cost per segment should stay flat (linear growth). Built directly on the contact
//    kernels (no deck), lazily per size, about 1 GB at 1M segments.
//  - BM_HubOnBlock: the hub test deck (tests/contact/hub_test.cpp: 23.4 kg rigid hub at
//    6.7 m/s into a 400 x 400 x 150 mm Ogden block, SOFT=1), whole explicit cycles; the
//    counter contact_share is the part of the cycle spent in the contact stage.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "hbm/contact/bucket_search.hpp"
#include "hbm/contact/contact_model.hpp"
#include "hbm/contact/contact_state.hpp"
#include "hbm/contact/node_to_segment.hpp"
#include "hbm/contact/surface.hpp"
#include "hbm/io/keyword/reader.hpp"
#include "hbm/model/compile.hpp"
#include "hbm/model/state.hpp"
#include "hbm/solver/solver.hpp"

namespace {

using hbm::NodeIndex;
namespace contact = hbm::contact;

// The segments of a flat n x n sheet of unit squares at height z, normal +z (up) or -z;
// its nodes are appended to x.
std::vector<contact::Face> sheet(int n, double dx, double z, bool up, std::vector<double>& x) {
  const NodeIndex first = static_cast<NodeIndex>(x.size() / 3);
  auto id = [&](int i, int j) { return first + static_cast<NodeIndex>(i + (n + 1) * j); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) x.insert(x.end(), {i + dx, j + dx, z});
  std::vector<contact::Face> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      contact::Face f;  // a free segment: no element behind it
      f.nodes = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      if (!up) std::swap(f.nodes[1], f.nodes[3]);
      faces.push_back(f);
    }
  return faces;
}

// A side made by the library's own build_surface (so it has every per-segment array), one
// sided, with unit stiffness: free segments carry none of their own.
contact::Surface side(const hbm::model::Model& m, const std::vector<contact::Face>& faces) {
  contact::SurfaceOptions o;
  o.free_two_sided = false;
  contact::Surface s = contact::build_surface(m, faces, {}, o);
  std::fill(s.segment_stiffness.begin(), s.segment_stiffness.end(), 1.0);
  std::fill(s.node_stiffness.begin(), s.node_stiffness.end(), 1.0);
  return s;
}

struct Sheets {
  contact::ContactModel model;
  contact::ContactState state;
  std::vector<double> x, v, mass, force;
  long segments = 0;
  explicit Sheets(int n) {
    contact::Interface in;
    in.kind = contact::Kind::SurfaceToSurface;
    const auto lower = sheet(n, 0.0, 0.0, true, x), upper = sheet(n, 1.0 / 3.0, -0.01, false, x);
    hbm::model::Model m;
    m.n_nodes = static_cast<int>(x.size() / 3);
    m.node_x0 = x;
    in.side[0] = side(m, lower);
    in.side[1] = side(m, upper);
    in.passes = {contact::Pass{0, 1, false}, contact::Pass{1, 0, false}};
    for (const contact::Surface& s : in.side) in.nodes.insert(in.nodes.end(), s.node.begin(), s.node.end());
    in.search_margin = 0.25;
    segments = in.side[0].n_segments() + in.side[1].n_segments();
    model.interfaces.push_back(std::move(in));
    state = contact::make_contact_state(model);
    // The lower sheet (side 0) moves up into the other at 10 mm/ms: the 0.01 overlap is
    // then within twice the step's approach, so every pair forms with its full force
    // (node_to_segment.cpp: deeper first hits are tolerated, not pushed).
    v.assign(x.size(), 0.0);
    for (NodeIndex n : model.interfaces[0].side[0].node) v[3 * static_cast<std::size_t>(n) + 2] = 10.0;
    mass.assign(x.size() / 3, 1.0);
    force.assign(x.size(), 0.0);
  }
  void search() {
    const contact::Interface& in = model.interfaces[0];
    for (std::size_t p = 0; p < in.passes.size(); ++p) {
      const contact::Pass& pass = in.passes[p];
      contact::find_candidates(in.side[pass.slave], in.side[pass.master], x.data(), false, in.search_margin,
                               state.interfaces[0].pass[p]);
    }
  }
  int forces() {
    const contact::Interface& in = model.interfaces[0];
    const contact::PassInput input{x.data(), v.data(), mass.data(), nullptr, 1e-3, 1e-3};
    int touching = 0;
    for (std::size_t p = 0; p < in.passes.size(); ++p)
      contact::compute_pair_forces(in, in.passes[p], input, state.interfaces[0].pass[p]);
    for (std::size_t p = 0; p < in.passes.size(); ++p)
      touching += contact::assemble_pair_forces(in, in.passes[p], input, state.interfaces[0].pass[p], force.data()).n_touching;
    return touching;
  }
};

Sheets& sheets(long segments) {
  static std::map<long, std::unique_ptr<Sheets>> cache;
  auto& slot = cache[segments];
  if (!slot) {
    cache.clear();  // one size at a time keeps the 1M case within memory
    auto& fresh = cache[segments];
    fresh = std::make_unique<Sheets>(static_cast<int>(std::lround(std::sqrt(segments / 2.0))));
    fresh->search();
    return *fresh;
  }
  return *slot;
}

void BM_ContactSearch(benchmark::State& bench) {
  Sheets& s = sheets(bench.range(0));
  omp_set_num_threads(static_cast<int>(bench.range(1)));
  for (auto _ : bench) s.search();
  bench.counters["segments"] = static_cast<double>(s.segments);
  bench.counters["ns_per_segment"] = benchmark::Counter(static_cast<double>(s.segments) * 1e-9,
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
}

void BM_ContactForces(benchmark::State& bench) {
  Sheets& s = sheets(bench.range(0));
  omp_set_num_threads(static_cast<int>(bench.range(1)));
  int touching = 0;
  for (auto _ : bench) touching = s.forces();
  if (touching < s.segments / 2) bench.SkipWithError("the sheets do not touch everywhere");
  bench.counters["segments"] = static_cast<double>(s.segments);
  bench.counters["pairs"] = touching;
  bench.counters["ns_per_segment"] = benchmark::Counter(static_cast<double>(s.segments) * 1e-9,
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
}

// The hub deck of tests/contact/hub_test.cpp, block elements refined by `refine`.
std::string hub_deck(int refine) {
  const int n = 16 * refine, nz = 6 * refine;
  const double size = 400.0;
  std::string deck = "*KEYWORD\n*NODE\n";
  auto id = [&](int i, int j, int k) { return 1 + i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        deck += fmt::format("{:8d}{:16.9g}{:16.9g}{:16.9g}\n", id(i, j, k), -200.0 + size * i / n, -200.0 + size * j / n,
                            150.0 * k / nz);
  auto hid = [&](int i, int j, int k) { return 10000001 + i + 4 * (j + 4 * k); };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i)
        deck += fmt::format("{:8d}{:16.9g}{:16.9g}{:16.9g}\n", hid(i, j, k), -75.0 + 50.0 * i, -75.0 + 50.0 * j, 151.0 + 30.0 * k);
  deck += "*ELEMENT_SOLID\n";
  int e = 1;
  auto hex = [&](int part, int a, int b, int c, int d, int a2, int b2, int c2, int d2) {
    deck += fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", e++, part, a, b, c, d, a2, b2, c2, d2);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        hex(1, id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
            id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      hex(2, hid(i, j, 0), hid(i + 1, j, 0), hid(i + 1, j + 1, 0), hid(i, j + 1, 0), hid(i, j, 1), hid(i + 1, j, 1),
          hid(i + 1, j + 1, 1), hid(i, j + 1, 1));
  deck += fmt::format(
      "*PART\nblock\n         1         1         1         0         1\n*SECTION_SOLID\n         1         1\n"
      "*HOURGLASS\n         1         4      0.05\n*MAT_OGDEN_RUBBER\n         1    1.0E-6     0.495\n   3.3E-4\n"
      "       2.0\n*PART\nhub\n         2         2         2\n*SECTION_SOLID\n         2         1\n*MAT_RIGID\n"
      "         2{:10.4g}     210.0       0.3\n",
      23.4 / (150.0 * 150.0 * 30.0));
  deck += "*SET_NODE_LIST\n         1\n";
  for (int j = 0, c = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i, ++c) deck += fmt::format("{:10d}{}", id(i, j, 0), c % 8 == 7 ? "\n" : "");
  deck += "\n*SET_NODE_LIST\n         2\n";
  for (int c = 0; c < 32; ++c) deck += fmt::format("{:10d}{}", 10000001 + c, c % 8 == 7 ? "\n" : "");
  deck +=
      "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n"
      "*INITIAL_VELOCITY\n         2\n       0.0       0.0      -6.7\n"
      "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n         1         2         3         3\n"
      "       0.0       0.0       0.0       0.0      20.0         0       0.0     1e+20\n"
      "       1.0       1.0       0.0       0.0\n         1       0.1\n"
      "*CONTROL_TERMINATION\n      20.0\n*END\n";
  return deck;
}

void BM_HubOnBlock(benchmark::State& bench) {
  const int refine = static_cast<int>(bench.range(0));
  static std::map<int, std::unique_ptr<hbm::model::Model>> models;
  auto& model = models[refine];
  if (!model) {
    hbm::Diagnostics diag;
    auto deck = hbm::keyword::read_deck_text(hub_deck(refine), "hub.k", diag);
    auto compiled = hbm::model::compile(deck, diag);
    if (!compiled) {
      bench.SkipWithError("the hub deck does not compile");
      return;
    }
    model = std::make_unique<hbm::model::Model>(std::move(*compiled));
  }
  omp_set_num_threads(static_cast<int>(bench.range(1)));
  hbm::model::State s = hbm::model::make_state(*model);
  hbm::solver::Workspace w = hbm::solver::make_workspace(*model);
  hbm::solver::initialize(*model, s, w);
  // Run into the impact (2 ms: the hub is in contact from 0.15 ms on) before timing.
  while (s.time < 2.0)
    if (!hbm::solver::step(*model, s, w)) break;
  const double contact_before = s.contact.seconds;
  double wall = 0.0;
  for (auto _ : bench) {
    const auto start = std::chrono::steady_clock::now();
    if (!hbm::solver::step(*model, s, w)) bench.SkipWithError(s.stop.reason.c_str());
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  bench.counters["contact_share"] = wall > 0.0 ? (s.contact.seconds - contact_before) / wall : 0.0;
  bench.counters["block_elements"] = 16.0 * 16.0 * 6.0 * refine * refine * refine;
  bench.counters["touching"] = s.contact.interfaces.empty() ? 0 : s.contact.interfaces[0].n_touching;
}

BENCHMARK(BM_ContactSearch)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK(BM_ContactForces)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK(BM_HubOnBlock)->ArgsProduct({{1, 2}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
