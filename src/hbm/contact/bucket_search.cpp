#include "hbm/contact/bucket_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <omp.h>

namespace hbm::contact {

namespace {

// Below this many segments or nodes a loop runs on the calling thread.
constexpr int kParallelItems = 2048;

// Segments per unit of work of the grid build; fixed, so the partial sums and the entry
// order do not depend on the thread count.
constexpr int kSegmentChunk = 512;

// The parallel table build sorts first by the top bits of the hash: 256 coarse bins.
constexpr int kBinBits = 8;

// Cell coordinates are kept in this range so that far-away nodes hash like any other.
constexpr double kCellLimit = 1e15;

std::int64_t cell_of(double coordinate, double origin, double inverse_cell) {
  double c = std::floor((coordinate - origin) * inverse_cell);
  c = c > kCellLimit ? kCellLimit : (c < -kCellLimit ? -kCellLimit : c);
  return static_cast<std::int64_t>(c);
}

// A 32-bit hash of a cell; a table of 2^b buckets takes its top b bits, so that the top
// kBinBits (the coarse bin of the table build) are known before the table size.
std::uint32_t hash_cell(std::int64_t i, std::int64_t j, std::int64_t k) {
  const std::uint64_t h = static_cast<std::uint64_t>(i) * 73856093u ^ static_cast<std::uint64_t>(j) * 19349663u ^
                          static_cast<std::uint64_t>(k) * 83492791u;
  return static_cast<std::uint32_t>((h * 0x9E3779B97F4A7C15ull) >> 32);
}

// Calls visit(hash) for every cell the box of segment s overlaps.
template <typename Visit>
void for_each_cell(const BucketGrid& g, double inverse_cell, int s, Visit&& visit) {
  const double* box = &g.box[6 * static_cast<std::size_t>(s)];
  const std::int64_t i0 = cell_of(box[0], g.origin[0], inverse_cell), i1 = cell_of(box[3], g.origin[0], inverse_cell);
  const std::int64_t j0 = cell_of(box[1], g.origin[1], inverse_cell), j1 = cell_of(box[4], g.origin[1], inverse_cell);
  const std::int64_t k0 = cell_of(box[2], g.origin[2], inverse_cell), k1 = cell_of(box[5], g.origin[2], inverse_cell);
  for (std::int64_t k = k0; k <= k1; ++k)
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) visit(hash_cell(i, j, k));
}

// Inflated boxes of the main segments, then the grid geometry: origin at the lowest box
// corner, cell edge the mean box extent (per-chunk sums added in chunk order).
void build_boxes(const Surface& master, const double* x, double inflation_common, BucketGrid& g) {
  const int n = master.n_segments();
  const int n_chunks = (n + kSegmentChunk - 1) / kSegmentChunk;
  g.box.resize(6 * static_cast<std::size_t>(n));
  g.chunk_geometry.resize(4 * static_cast<std::size_t>(n_chunks));
#pragma omp parallel for schedule(static) if (n > kParallelItems)
  for (int c = 0; c < n_chunks; ++c) {
    double lowest[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
    double extent = 0.0;
    for (int s = c * kSegmentChunk; s < std::min(n, (c + 1) * kSegmentChunk); ++s) {
      const Segment& seg = master.segment[static_cast<std::size_t>(s)];
      const double inflation = inflation_common + master.segment_offset[s] + master.segment_depth_limit[s];
      double* box = &g.box[6 * static_cast<std::size_t>(s)];
      for (int k = 0; k < 3; ++k) {
        double lo = x[3 * static_cast<std::size_t>(seg[0]) + k], hi = lo;
        for (int i = 1; i < 4; ++i) {
          const double v = x[3 * static_cast<std::size_t>(seg[i]) + k];
          lo = v < lo ? v : lo;
          hi = v > hi ? v : hi;
        }
        box[k] = lo - inflation;
        box[3 + k] = hi + inflation;
        lowest[k] = std::min(lowest[k], box[k]);
        extent += box[3 + k] - box[k];
      }
    }
    double* out = &g.chunk_geometry[4 * static_cast<std::size_t>(c)];
    out[0] = lowest[0], out[1] = lowest[1], out[2] = lowest[2], out[3] = extent;
  }
  double mean_extent = 0.0;
  for (int k = 0; k < 3; ++k) g.origin[k] = n_chunks > 0 ? g.chunk_geometry[static_cast<std::size_t>(k)] : 0.0;
  for (int c = 0; c < n_chunks; ++c) {
    const double* part = &g.chunk_geometry[4 * static_cast<std::size_t>(c)];
    for (int k = 0; k < 3; ++k) g.origin[k] = std::min(g.origin[k], part[k]);
    mean_extent += part[3];
  }
  if (n > 0) mean_extent /= 3.0 * n;
  g.cell = mean_extent > 0.0 ? mean_extent : 1.0;
}

// A table of at least kBinBits bits and about one bucket per entry (a segment has several
// entries and a cell several segments, so the occupied cells are far fewer than the
// buckets). Returns the shift that takes a hash to its bucket.
int size_table(long n_entries, BucketGrid& g) {
  int table_bits = kBinBits;
  while ((std::uint64_t{1} << table_bits) < static_cast<std::uint64_t>(n_entries) && table_bits < 30) ++table_bits;
  const std::uint32_t table = 1u << table_bits;
  g.mask = table - 1;
  g.bucket_begin.resize(static_cast<std::size_t>(table) + 1);
  g.bucket_end.resize(table);
  g.item.resize(static_cast<std::size_t>(n_entries));
  return 32 - table_bits;
}

// One thread: the plain counting sort of the (bucket, segment) entries, in segment order.
void fill_table_serial(int n, double inverse_cell, BucketGrid& g) {
  long n_entries = 0;
  for (int s = 0; s < n; ++s) {
    const double* box = &g.box[6 * static_cast<std::size_t>(s)];
    long cells = 1;
    for (int k = 0; k < 3; ++k)
      cells *= cell_of(box[3 + k], g.origin[k], inverse_cell) - cell_of(box[k], g.origin[k], inverse_cell) + 1;
    n_entries += cells;
  }
  const int shift = size_table(n_entries, g);
  const std::uint32_t table = g.mask + 1;
  std::fill(g.bucket_begin.begin(), g.bucket_begin.end(), 0);
  for (int s = 0; s < n; ++s)
    for_each_cell(g, inverse_cell, s, [&](std::uint32_t h) { ++g.bucket_begin[(h >> shift) + 1]; });
  for (std::uint32_t h = 0; h < table; ++h) g.bucket_begin[h + 1] += g.bucket_begin[h];
  std::copy(g.bucket_begin.begin(), g.bucket_begin.end() - 1, g.bucket_end.begin());
  // Two cells of one segment may share a bucket; the last entry tells such a repeat.
  for (int s = 0; s < n; ++s)
    for_each_cell(g, inverse_cell, s, [&](std::uint32_t h) {
      std::int32_t& end = g.bucket_end[h >> shift];
      if (end > g.bucket_begin[h >> shift] && g.item[static_cast<std::size_t>(end - 1)] == s) return;
      g.item[static_cast<std::size_t>(end++)] = s;
    });
}

// Several threads: the same sort in two levels so that both run in parallel. First by
// coarse bin (the top bits of the hash) with a histogram per segment chunk and a bin-major
// prefix sum; then each bin on its own by bucket. Both levels keep segment order, so the
// table is exactly the one of fill_table_serial.
void fill_table_parallel(int n, double inverse_cell, BucketGrid& g) {
  const int n_chunks = (n + kSegmentChunk - 1) / kSegmentChunk;
  constexpr int bins = 1 << kBinBits;
  g.chunk_offset.assign(static_cast<std::size_t>(n_chunks) * bins, 0);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n_chunks; ++c) {
    std::int32_t* count = &g.chunk_offset[static_cast<std::size_t>(c) * bins];
    for (int s = c * kSegmentChunk; s < std::min(n, (c + 1) * kSegmentChunk); ++s)
      for_each_cell(g, inverse_cell, s, [&](std::uint32_t h) { ++count[h >> (32 - kBinBits)]; });
  }
  g.bin_begin.resize(static_cast<std::size_t>(bins) + 1);
  std::int32_t running = 0;
  for (int b = 0; b < bins; ++b) {
    g.bin_begin[static_cast<std::size_t>(b)] = running;
    for (int c = 0; c < n_chunks; ++c) {
      std::int32_t& slot = g.chunk_offset[static_cast<std::size_t>(c) * bins + b];
      const std::int32_t count = slot;
      slot = running;
      running += count;
    }
  }
  g.bin_begin[static_cast<std::size_t>(bins)] = running;
  const int shift = size_table(running, g);
  const std::uint32_t table = g.mask + 1;
  g.entry_hash.resize(static_cast<std::size_t>(running));
  g.entry_segment.resize(static_cast<std::size_t>(running));
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n_chunks; ++c) {
    std::int32_t* next = &g.chunk_offset[static_cast<std::size_t>(c) * bins];
    for (int s = c * kSegmentChunk; s < std::min(n, (c + 1) * kSegmentChunk); ++s)
      for_each_cell(g, inverse_cell, s, [&](std::uint32_t h) {
        const std::size_t e = static_cast<std::size_t>(next[h >> (32 - kBinBits)]++);
        g.entry_hash[e] = h >> shift;
        g.entry_segment[e] = s;
      });
  }

  // Second level, bin by bin: bucket_end first counts, then is the fill position.
  const std::uint32_t per_bin = table >> kBinBits;
#pragma omp parallel for schedule(dynamic, 8)
  for (int b = 0; b < bins; ++b) {
    const std::uint32_t h0 = static_cast<std::uint32_t>(b) * per_bin;
    const std::int32_t first = g.bin_begin[static_cast<std::size_t>(b)];
    const std::int32_t last = g.bin_begin[static_cast<std::size_t>(b) + 1];
    std::int32_t* end = &g.bucket_end[h0];
    std::int32_t* begin = &g.bucket_begin[h0];
    std::fill(end, end + per_bin, 0);
    for (std::int32_t e = first; e < last; ++e) ++end[g.entry_hash[static_cast<std::size_t>(e)] - h0];
    std::int32_t at = first;
    for (std::uint32_t i = 0; i < per_bin; ++i) {
      const std::int32_t count = end[i];
      begin[i] = end[i] = at;
      at += count;
    }
    for (std::int32_t e = first; e < last; ++e) {
      const std::uint32_t i = g.entry_hash[static_cast<std::size_t>(e)] - h0;
      const std::int32_t s = g.entry_segment[static_cast<std::size_t>(e)];
      if (end[i] > begin[i] && g.item[static_cast<std::size_t>(end[i] - 1)] == s) continue;
      g.item[static_cast<std::size_t>(end[i]++)] = s;
    }
  }
  g.bucket_begin[table] = running;
}

// The hashed table. Either way every bucket lists its segments increasing, repeats skipped.
void build_table(int n, BucketGrid& g) {
  if (n > kParallelItems && omp_get_max_threads() > 1)
    fill_table_parallel(n, 1.0 / g.cell, g);
  else
    fill_table_serial(n, 1.0 / g.cell, g);
}

}  // namespace

long find_candidates(const Surface& slave, const Surface& master, const double* x, bool self, double margin,
                     PassState& pass) {
  BucketGrid& g = pass.grid;
  const int n_seg = master.n_segments();
  const int n_node = slave.n_nodes();
  const int n_chunks = static_cast<int>(pass.chunk_candidates.size());
  double slave_offset = 0.0;
  for (double o : slave.node_offset) slave_offset = std::max(slave_offset, o);  // too cheap to share
  build_boxes(master, x, margin + slave_offset, g);
  build_table(n_seg, g);
  const double inverse_cell = 1.0 / g.cell;
  const int shift = 32 - std::popcount(g.mask);

  // Queries, chunk by chunk: the segments of the node's cell whose box holds the node.
  // candidate_begin[j + 1] first holds the count up to node j within its chunk.
#pragma omp parallel for schedule(dynamic, 4) if (n_node > kParallelItems)
  for (int c = 0; c < n_chunks; ++c) {
    std::vector<std::int32_t>& out = pass.chunk_candidates[static_cast<std::size_t>(c)];
    out.clear();
    const int first = c * kNodeChunk, last = std::min(n_node, first + kNodeChunk);
    for (int j = first; j < last; ++j) {
      const NodeIndex node = slave.node[static_cast<std::size_t>(j)];
      const double* p = x + 3 * static_cast<std::size_t>(node);
      if (n_seg > 0) {
        const std::uint32_t h = hash_cell(cell_of(p[0], g.origin[0], inverse_cell),
                                          cell_of(p[1], g.origin[1], inverse_cell),
                                          cell_of(p[2], g.origin[2], inverse_cell)) >> shift;
        for (std::int32_t e = g.bucket_begin[h]; e < g.bucket_end[h]; ++e) {
          const std::int32_t s = g.item[static_cast<std::size_t>(e)];
          const double* box = &g.box[6 * static_cast<std::size_t>(s)];
          if (p[0] < box[0] || p[0] > box[3] || p[1] < box[1] || p[1] > box[4] || p[2] < box[2] || p[2] > box[5])
            continue;
          if (self) {
            const Segment& seg = master.segment[static_cast<std::size_t>(s)];
            if (seg[0] == node || seg[1] == node || seg[2] == node || seg[3] == node) continue;
          }
          out.push_back(s);
        }
      }
      pass.candidate_begin[static_cast<std::size_t>(j) + 1] = static_cast<std::int32_t>(out.size());
    }
  }
  // Chunk bases in chunk order, then every chunk shifts its counts and copies its list.
  std::vector<std::int32_t>& base = g.chunk_offset;
  base.resize(static_cast<std::size_t>(n_chunks) + 1);
  base[0] = 0;
  for (std::size_t c = 0; c < static_cast<std::size_t>(n_chunks); ++c)
    base[c + 1] = base[c] + static_cast<std::int32_t>(pass.chunk_candidates[c].size());
  const long total = base[static_cast<std::size_t>(n_chunks)];
  pass.candidate_begin[0] = 0;
  pass.candidate_segment.resize(static_cast<std::size_t>(total));
#pragma omp parallel for schedule(static) if (n_node > kParallelItems)
  for (int c = 0; c < n_chunks; ++c) {
    const std::int32_t offset = base[static_cast<std::size_t>(c)];
    const int first = c * kNodeChunk, last = std::min(n_node, first + kNodeChunk);
    for (int j = first; j < last; ++j) pass.candidate_begin[static_cast<std::size_t>(j) + 1] += offset;
    const std::vector<std::int32_t>& in = pass.chunk_candidates[static_cast<std::size_t>(c)];
    std::copy(in.begin(), in.end(), pass.candidate_segment.begin() + offset);
  }
  return total;
}

}  // namespace hbm::contact
