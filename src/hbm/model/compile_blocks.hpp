#pragma once
// What the compile passes of beams and discrete elements share (internal to model/): an
// element's entry in the "as read" arrays, and the packing of one part's elements into
// blocks of kBlockWidth lanes (docs/blocks.md).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hbm/model/model.hpp"

namespace hbm::model {

// Appends a two-node element to the "as read" arrays of `elements` (BeamElements,
// DiscreteElements), in no block yet; returns its index there.
template <class Elements>
std::int32_t add_two_node_element(Elements& elements, std::int64_t id, PartIndex part, NodeIndex n1, NodeIndex n2) {
  const auto index = static_cast<std::int32_t>(elements.id.size());
  elements.id.push_back(id);
  elements.part.push_back(part);
  elements.nodes.push_back(n1);
  elements.nodes.push_back(n2);
  elements.block_of.push_back(-1);
  elements.lane_of.push_back(-1);
  return index;
}

// Packs one part's pending elements (`Pending::element`: the index "as read") into blocks,
// each a copy of `prototype` (part, law, ...) holding up to kBlockWidth of them in order;
// the unused lanes repeat the block's first element. `fill_lane(block, l, pending)` writes
// lane l (block.n is set by then). Records each element's block and lane, and the block
// order in element_index.
template <class Block, class Pending, class Elements, class FillLane>
void pack_blocks(const Block& prototype, const std::vector<Pending>& pending, Elements& elements,
                 FillLane&& fill_lane) {
  for (std::size_t begin = 0; begin < pending.size(); begin += kBlockWidth) {
    Block block = prototype;
    block.n = static_cast<int>(std::min<std::size_t>(kBlockWidth, pending.size() - begin));
    block.element_begin = static_cast<int>(elements.element_index.size());
    const auto b = static_cast<std::int32_t>(elements.blocks.size());
    for (int l = 0; l < kBlockWidth; ++l) {
      const Pending& e = pending[begin + static_cast<std::size_t>(l < block.n ? l : 0)];
      fill_lane(block, l, e);
      if (l < block.n) {
        elements.element_index.push_back(e.element);
        elements.block_of[e.element] = b;
        elements.lane_of[e.element] = l;
      }
    }
    elements.blocks.push_back(block);
  }
}

}  // namespace hbm::model
