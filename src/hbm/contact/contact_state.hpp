#pragma once
// What the time loop changes in the contacts (docs/contact.md): candidate lists found by
// the last search, per-node friction history, this cycle's touching pairs, resultants and
// energies. Part of the State. make_contact_state sizes everything but the candidate lists
// and the search grid, which grow at search cycles only.

#include <array>
#include <cstdint>
#include <vector>

#include "hbm/contact/contact_model.hpp"
#include "hbm/core/types.hpp"

namespace hbm::contact {

// Secondary nodes are handled in chunks of this many: a chunk is the unit of parallel work
// and owns a fixed range of the pair slots, so results never depend on the thread count.
inline constexpr int kNodeChunk = 256;

// The hashed uniform grid of one pass (bucket_search.hpp), rebuilt at search cycles.
struct BucketGrid {
  double cell = 1.0;                       // cell edge length
  double origin[3] = {0.0, 0.0, 0.0};
  std::uint32_t mask = 0;                  // table size - 1 (a power of two)
  std::vector<std::int32_t> bucket_begin;  // [table + 1] CSR into item (counted entries)
  std::vector<std::int32_t> bucket_end;    // [table] filled end (duplicates skipped)
  std::vector<std::int32_t> item;          // segment indices, bucket after bucket
  std::vector<double> box;                 // [6 n_segments] inflated bounding boxes (min xyz, max xyz)
  // Scratch of the parallel build (bucket_search.cpp), kept to avoid reallocation.
  std::vector<double> chunk_geometry;         // [4 n_chunks] lowest corner, summed extent
  std::vector<std::int32_t> chunk_offset;     // [n_chunks x bins] entry slots, then node-chunk bases
  std::vector<std::int32_t> bin_begin;        // [bins + 1] entries of each coarse bin
  std::vector<std::uint32_t> entry_hash;      // [entries] bucket of each (cell, segment) entry, by bin
  std::vector<std::int32_t> entry_segment;    // [entries] its segment
};

// One pass: the nodes of one side against the segments of the other (or the same) side.
struct PassState {
  // Candidates of the last search, CSR over the pass's secondary nodes.
  std::vector<std::int32_t> candidate_begin;    // [n_slave + 1]
  std::vector<std::int32_t> candidate_segment;  // main segment indices
  std::vector<std::vector<std::int32_t>> chunk_candidates;  // [n_chunks] search scratch
  BucketGrid grid;

  // Per secondary node, kept from cycle to cycle.
  std::vector<double> friction_force;       // [3 n_slave] tangential force of the last cycle
  std::vector<double> initial_penetration;  // [n_slave] penetration tolerated: IGNORE >= 1, or a pair
                                            // that formed deeper than its step's approach

  // This cycle's and the last cycle's touching pairs (two buffers, swapped every cycle).
  // Slot i belongs to secondary node i; pair_segment < 0: not touching.
  struct Pairs {
    std::vector<std::int32_t> segment;  // [n_slave] main segment, -1 when free
    std::vector<double> shape;          // [4 n_slave] shape functions of the contact point
    std::vector<std::int8_t> side;      // [n_slave] two-sided segments: the side touched (+1 normal's, -1 behind)
    std::vector<double> force;          // [3 n_slave] force on the secondary node
    std::vector<double> penetration;    // [n_slave] penetration the normal force was computed from
    std::vector<std::int32_t> active;   // [n_slave] touching nodes, chunk after chunk
    std::vector<std::int32_t> n_active; // [n_chunks] touching nodes of each chunk
  };
  std::array<Pairs, 2> pairs;
  int current = 0;  // index of this cycle's buffer
};

struct InterfaceState {
  std::vector<PassState> pass;          // one per Interface::passes
  std::vector<double> x_search;         // [3 n_nodes] Interface::nodes at the last search
  bool active = false;                  // between birth and death this cycle
  bool started = false;                 // has been active once (initial search done)
  double stiffness_step = 0.0;          // dt_c of the SOFT=1 stiffness
  std::int64_t n_searches = 0;
  std::int64_t last_search_cycle = -1;
  int n_touching = 0;                   // pairs in contact this cycle
  int n_moved = 0;                      // nodes moved out of an initial penetration (IGNORE=0)
  Vec3 slave_force = Vec3::Zero();      // resultant on the SSID side's nodes at t_n (rcforc)
  Vec3 master_force = Vec3::Zero();     // resultant on the MSID side's nodes at t_n
  double slave_energy = 0.0;            // accumulated work against the contact forces, SSID side
  double master_energy = 0.0;           // the same on the MSID side
  double friction_energy = 0.0;         // accumulated frictional dissipation (part of the above)
};

struct TieState {
  std::vector<double> force;            // [3n] penalty form: force on each tied node this cycle
  std::vector<double> force_previous;   // [3n] the same, last cycle (trapezoidal work)
  Vec3 slave_force = Vec3::Zero();      // resultant on the tied nodes
  Vec3 master_force = Vec3::Zero();     // resultant on the main segments' nodes
  double energy = 0.0;                  // accumulated work of the penalty ties
  double stiffness_step = 0.0;          // dt_c of a SOFT=1 penalty tie
};

struct InteriorState {
  std::vector<double> element_force;    // [24 n] force on each corner of each element this cycle
  std::vector<double> element_potential;  // [n] stored energy of each element's checks
  std::vector<std::uint8_t> element_active;  // [n] 1 when some check of the element acts
  double potential = 0.0;               // stored energy of all checks
  int n_active = 0;                     // elements with an acting check this cycle
};

struct ShellInSolidState {
  std::vector<double> force;            // [3n] spring force on each shell node this cycle
  std::vector<double> force_previous;   // [3n] the same, last cycle (trapezoidal work)
  double energy = 0.0;                  // accumulated work of the springs (stored + damped)
  double stiffness_step = 0.0;          // dt_c of the mass-based stiffness (raised, never lowered)
};

struct ContactState {
  std::vector<InterfaceState> interfaces;
  std::vector<TieState> ties;
  std::vector<InteriorState> interiors;
  std::vector<ShellInSolidState> shell_in_solids;
  double seconds = 0.0;                 // wall time spent in the contact stage (benchmarks)
};

// A ContactState for `model` with every fixed-size array sized.
inline ContactState make_contact_state(const ContactModel& model) {
  ContactState s;
  s.interfaces.resize(model.interfaces.size());
  for (std::size_t i = 0; i < model.interfaces.size(); ++i) {
    const Interface& in = model.interfaces[i];
    InterfaceState& st = s.interfaces[i];
    st.x_search.assign(3 * in.nodes.size(), 0.0);
    st.pass.resize(in.passes.size());
    for (std::size_t p = 0; p < in.passes.size(); ++p) {
      const std::size_t n = in.side[in.passes[p].slave].node.size();
      const std::size_t chunks = (n + kNodeChunk - 1) / kNodeChunk;
      PassState& ps = st.pass[p];
      ps.candidate_begin.assign(n + 1, 0);
      ps.chunk_candidates.resize(chunks);
      ps.friction_force.assign(3 * n, 0.0);
      ps.initial_penetration.assign(n, 0.0);
      for (PassState::Pairs& pairs : ps.pairs) {
        pairs.segment.assign(n, -1);
        pairs.shape.assign(4 * n, 0.0);
        pairs.side.assign(n, 1);
        pairs.force.assign(3 * n, 0.0);
        pairs.penetration.assign(n, 0.0);
        pairs.active.assign(n, 0);
        pairs.n_active.assign(chunks, 0);
      }
    }
  }
  s.ties.resize(model.ties.size());
  for (std::size_t t = 0; t < model.ties.size(); ++t) {
    s.ties[t].force.assign(3 * model.ties[t].node.size(), 0.0);
    s.ties[t].force_previous.assign(3 * model.ties[t].node.size(), 0.0);
  }
  s.shell_in_solids.resize(model.shell_in_solids.size());
  for (std::size_t i = 0; i < model.shell_in_solids.size(); ++i) {
    s.shell_in_solids[i].force.assign(3 * model.shell_in_solids[i].node.size(), 0.0);
    s.shell_in_solids[i].force_previous.assign(3 * model.shell_in_solids[i].node.size(), 0.0);
  }
  s.interiors.resize(model.interiors.size());
  for (std::size_t i = 0; i < model.interiors.size(); ++i) {
    const std::size_t n = model.interiors[i].element.size();
    s.interiors[i].element_force.assign(24 * n, 0.0);
    s.interiors[i].element_potential.assign(n, 0.0);
    s.interiors[i].element_active.assign(n, 0);
  }
  return s;
}

}  // namespace hbm::contact
