#include "complexity/segment_pairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace entropic {
namespace {

// The definition: each chunk's segments sorted by pair (stably) and added in order, then the
// chunks' lists merged in the binary tree over [lo, hi) with mid = lo + (hi - lo) / 2.
std::vector<CellPair> tree_reference(const std::vector<std::vector<Segment>>& chunks, size_t lo,
                                     size_t hi) {
  std::vector<CellPair> out;
  auto add = [&](const CellPair& p) {
    if (out.empty() || out.back().i != p.i || out.back().j != p.j) out.push_back({p.i, p.j, 0, 0});
    out.back().segments += p.segments;
    out.back().sum_log2_kernel += p.sum_log2_kernel;
  };
  auto before = [](const CellPair& a, const CellPair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; };
  if (hi - lo == 1) {
    std::vector<CellPair> single;
    for (const Segment& s : chunks[lo]) single.push_back({s.i, s.j, 1, s.log2_kernel});
    std::stable_sort(single.begin(), single.end(), before);
    for (const CellPair& p : single) add(p);
    return out;
  }
  size_t mid = lo + (hi - lo) / 2;
  std::vector<CellPair> a = tree_reference(chunks, lo, mid), b = tree_reference(chunks, mid, hi);
  std::vector<CellPair> merged;
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(merged), before);
  for (const CellPair& p : merged) add(p);
  return out;
}

// Random chunks (some empty) over `cells` cells, with a few pairs far more frequent than
// the rest (as a room's walls are in a scene of small spheres).
std::vector<std::vector<Segment>> random_chunks(size_t count, size_t cells, uint64_t seed) {
  PCG32 rng(seed, 5);
  std::vector<std::vector<Segment>> chunks(count);
  for (std::vector<Segment>& c : chunks) {
    size_t n = rng.uniform() < 0.1f ? 0 : size_t(rng.uniform() * 400);
    for (size_t k = 0; k < n; ++k) {
      int a = int(rng.uniform() * float(cells)), b = int(rng.uniform() * float(cells));
      if (rng.uniform() < 0.3f) a = int(rng.uniform() * float(std::min(cells, size_t(3))));
      // log2 of a kernel: all 53 bits, so that the order of the additions shows.
      double kernel = 1e-6 + 10.0 * double(rng.uniform()) / (3.0 + double(rng.uniform()));
      c.push_back({std::min(a, b), std::max(a, b), std::log2(kernel)});
    }
  }
  return chunks;
}

// The same pairs, counts and (bitwise) sums as the merge tree, for many cells and for few.
TEST(SegmentPairs, SameAsTheChunkTree) {
  for (size_t cells : {size_t(1), size_t(3), size_t(40), size_t(5000)}) {
    std::vector<std::vector<Segment>> chunks = random_chunks(37, cells, cells);
    std::vector<CellPair> expected = tree_reference(chunks, 0, chunks.size());
    std::vector<std::span<Segment>> spans(chunks.begin(), chunks.end());
    std::vector<CellPair> pairs = segment_pairs(spans, cells);
    ASSERT_EQ(pairs.size(), expected.size()) << cells << " cells";
    for (size_t k = 0; k < pairs.size(); ++k) {
      EXPECT_EQ(pairs[k].i, expected[k].i);
      EXPECT_EQ(pairs[k].j, expected[k].j);
      EXPECT_EQ(pairs[k].segments, expected[k].segments);
      EXPECT_EQ(pairs[k].sum_log2_kernel, expected[k].sum_log2_kernel) << k;  // bitwise
    }
  }
  EXPECT_TRUE(segment_pairs({}, 10).empty());
}

}  // namespace
}  // namespace entropic
