// Global segments gathered into cell pairs (thesis §2.6.1): the reduction of the line
// casting's chunks, the same for any thread count.
#pragma once

#include <span>
#include <vector>

#include "complexity/global_lines.h"

namespace entropic {

// A global segment between cells i <= j and log2 of the point-to-point form factor between
// its ends.
struct Segment {
  int i = 0, j = 0;
  double log2_kernel = 0;
};

// The segments of chunks[0], chunks[1], ... (each in the order of its lines) as pairs sorted
// by (i, j) over `cells` cells. A pair's log2-kernel sum is added as a fixed binary tree over
// the chunks [lo, hi) would add it: each chunk's segments in order, then the halves [lo, mid)
// and [mid, hi), mid = lo + (hi - lo) / 2; so its rounding does not depend on how the chunks
// were spread over threads.
// Reorders each chunk's segments.
std::vector<CellPair> segment_pairs(std::span<const std::span<Segment>> chunks, size_t cells);

}  // namespace entropic
