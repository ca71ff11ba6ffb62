#pragma once
// Broad phase of the contact search (docs/contact.md, "Search"): a hashed uniform grid of
// the main segments' bounding boxes, queried by every secondary node.
//
// Each segment box is inflated by the search margin, the largest secondary offset, its own
// offset and its penetration limit, and entered in every cell it overlaps; the cell edge is
// the mean segment size plus twice the mean inflation, so a segment sits in at most eight
// cells. Cells are hashed into a table of a power of two at least the number of entries
// (memory and time linear in the segments, whatever the extent of the model); a collision
// only adds segments that the box test then rejects. A node looks in the one
// cell it lies in and keeps the segments whose box holds it: the candidates. Everything
// runs in parallel over fixed chunks (of segments for the boxes and the table, a stable
// two-level counting sort; of nodes for the queries), and the candidates come out in node
// order then segment order, so the lists are the same for any thread count: exactly the
// segments whose box holds the node, whatever the cell size or hash collisions.

#include <vector>

#include "hbm/contact/contact_model.hpp"
#include "hbm/contact/contact_state.hpp"

namespace hbm::contact {

// Fills `pass.candidate_begin` / `pass.candidate_segment` for the nodes of `slave` against
// the segments of `master` at coordinates x[3n]. `self`: skip segments holding the node.
// `margin`: motion allowed before the next search. Returns the number of candidate pairs.
long find_candidates(const Surface& slave, const Surface& master, const double* x, bool self, double margin,
                     PassState& pass);

}  // namespace hbm::contact
