#include "complexity/segment_pairs.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <bit>

namespace entropic {

namespace {

// Ranges of the pair order gathered in parallel (see segment_pairs): enough for each to fit
// in cache at a few million segments.
constexpr size_t kRanges = 64;
// One segment out of this many picks the ranges' bounds.
constexpr size_t kSampleStride = 61;

// A segment of a range: its pair's key i * cells + j, its chunk and its log2 kernel.
struct Keyed {
  uint64_t key;
  uint32_t chunk;
  double log2_kernel;
};

// One pair's sum over its segments `s`, in chunk order, as the tree over chunks [lo, hi) adds
// it (see segment_pairs).
double tree_sum(std::span<const Keyed> s, uint64_t lo, uint64_t hi) {
  if (s.front().chunk == s.back().chunk) {  // one chunk: a leaf, or all of this subtree's
    double sum = 0;
    for (const Keyed& k : s) sum += k.log2_kernel;
    return sum;
  }
  uint64_t mid = lo + (hi - lo) / 2;
  auto split = std::partition_point(s.begin(), s.end(), [&](const Keyed& k) { return k.chunk < mid; });
  size_t n = size_t(split - s.begin());
  if (n == 0) return tree_sum(s, mid, hi);
  if (n == s.size()) return tree_sum(s, lo, mid);
  return tree_sum(s.first(n), lo, mid) + tree_sum(s.subspan(n), mid, hi);
}

// Sorts `a` by key, stably (an LSD radix sort on the key's bits above `lowest`, 12 at a
// time); `scratch` is as long as `a`. Returns the one of the two holding the result.
std::vector<Keyed>* radix_sort(std::vector<Keyed>* a, std::vector<Keyed>* scratch, uint64_t lowest) {
  uint64_t span = 0;
  for (const Keyed& k : *a) span = std::max(span, k.key - lowest);
  constexpr int kBits = 12;
  std::array<uint32_t, 1 << kBits> count;
  for (int shift = 0; shift < int(std::bit_width(span)); shift += kBits) {
    count.fill(0);
    auto digit = [&](const Keyed& k) { return ((k.key - lowest) >> shift) & ((1u << kBits) - 1); };
    for (const Keyed& k : *a) ++count[digit(k)];
    uint32_t next = 0;
    for (uint32_t& c : count) next += std::exchange(c, next);
    for (const Keyed& k : *a) (*scratch)[count[digit(k)]++] = k;
    std::swap(a, scratch);
  }
  return a;
}

}  // namespace

// The pairs are gathered in ranges of the pair order, in parallel: each chunk's segments are
// reordered by range, then each range's segments from all chunks (in chunk order) are sorted
// by pair with a stable radix sort in cache and summed. A merge tree of the chunks' sorted
// pair lists cost as much as sorting each chunk, and both more than the casting's hits and
// sines; one counting sort over all cells at once missed the cache at every write.
std::vector<CellPair> segment_pairs(std::span<const std::span<Segment>> chunks, size_t cells) {
  auto key = [&](const Segment& s) { return uint64_t(s.i) * cells + uint64_t(s.j); };
  // The ranges' bounds: quantiles of a sample of the keys (any bounds give the same pairs).
  std::vector<uint64_t> sample;
  for (std::span<const Segment> c : chunks)
    for (size_t k = 0; k < c.size(); k += kSampleStride) sample.push_back(key(c[k]));
  std::sort(sample.begin(), sample.end());
  std::array<uint64_t, kRanges + 1> bound;
  bound[0] = 0;
  for (size_t r = 1; r < kRanges; ++r) bound[r] = sample.empty() ? 0 : sample[sample.size() * r / kRanges];
  bound[kRanges] = uint64_t(cells) * cells;

  // A segment's range: the first one its cell i reaches, then on while its key is beyond.
  std::vector<uint8_t> first_range(cells);
  for (size_t i = 0, r = 0; i < cells; ++i) {
    while (bound[r + 1] <= uint64_t(i) * cells) ++r;
    first_range[i] = uint8_t(r);
  }
  auto range_of = [&](const Segment& s) {
    size_t r = first_range[size_t(s.i)];
    for (uint64_t k = key(s); bound[r + 1] <= k;) ++r;
    return r;
  };
  // Each chunk's segments reordered by range, stably; starts[c][r]: where range r begins.
  std::vector<std::array<uint32_t, kRanges + 1>> starts(chunks.size());
  tbb::parallel_for(size_t(0), chunks.size(), [&](size_t c) {
    thread_local std::vector<Segment> copy;
    thread_local std::vector<uint8_t> range;
    copy.assign(chunks[c].begin(), chunks[c].end());
    range.resize(copy.size());
    std::array<uint32_t, kRanges + 1>& start = starts[c];
    start.fill(0);
    for (size_t k = 0; k < copy.size(); ++k) ++start[(range[k] = uint8_t(range_of(copy[k]))) + 1];
    for (size_t r = 0; r < kRanges; ++r) start[r + 1] += start[r];
    std::array<uint32_t, kRanges + 1> next = start;
    for (size_t k = 0; k < copy.size(); ++k) chunks[c][next[range[k]]++] = copy[k];
  });

  std::vector<std::vector<CellPair>> ranges(kRanges);
  tbb::parallel_for(size_t(0), kRanges, [&](size_t r) {
    // Kept between ranges: new buffers each time were page faults.
    thread_local std::vector<Keyed> gathered, scratch;
    gathered.clear();
    size_t segments = 0;
    for (size_t c = 0; c < chunks.size(); ++c) segments += starts[c][r + 1] - starts[c][r];
    gathered.reserve(segments);
    ranges[r].reserve(segments);  // at most one pair a segment: no copies as it grows
    for (size_t c = 0; c < chunks.size(); ++c)
      for (uint32_t k = starts[c][r]; k < starts[c][r + 1]; ++k)
        gathered.push_back({key(chunks[c][k]), uint32_t(c), chunks[c][k].log2_kernel});
    scratch.resize(gathered.size());
    const std::vector<Keyed>& sorted = *radix_sort(&gathered, &scratch, bound[r]);
    for (size_t run = 0; run < sorted.size();) {
      size_t end = run + 1;
      while (end < sorted.size() && sorted[end].key == sorted[run].key) ++end;
      std::span<const Keyed> pair(sorted.data() + run, end - run);
      double sum = pair.size() == 1 ? pair[0].log2_kernel : tree_sum(pair, 0, chunks.size());
      ranges[r].push_back(
          CellPair{int(pair[0].key / cells), int(pair[0].key % cells), pair.size(), sum});
      run = end;
    }
  });
  size_t total = 0;
  for (const std::vector<CellPair>& r : ranges) total += r.size();
  std::vector<CellPair> pairs;
  pairs.reserve(total);
  for (const std::vector<CellPair>& r : ranges) pairs.insert(pairs.end(), r.begin(), r.end());
  return pairs;
}

}  // namespace entropic
