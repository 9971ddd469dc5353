#include "complexity/global_lines.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "complexity/cells.h"
#include "complexity/patch_crossings.h"
#include "complexity/segment_pairs.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/sampling.h"

namespace entropic {

namespace {

// Lines per chunk: each chunk draws from its own generator, seeded by (seed, chunk index).
constexpr uint64_t kChunkLines = 4096;

struct ChunkResult {
  std::vector<Segment> segments;  // in the order of the chunk's lines
  std::vector<int> escapes;       // one cell per escaping line end
  uint64_t lines_hit = 0, grazing = 0;
};

// Where a line is along its way through the scene.
struct LineWalk {
  bool hit_before = false;
  // The side the line leaves its last hit from (a cell, -1 if that side does not exist), with
  // the hit's distance along the line and |cos| there.
  int leaving_cell = -1;
  float leaving_t = 0, leaving_cosine = 0;
  float next_t = 0;  // crossings before this are the last one again (see step_)
};

class LineCaster {
 public:
  LineCaster(const PatchCrossings& crossings, const ElementTree& cells, const Bounds3& bounds)
      : crossings_(crossings), cells_(cells) {
    centre_ = (bounds.min + bounds.max) * 0.5f;
    // A little larger than the box's circumsphere, so that no surface touches the sphere.
    radius_ = std::max(1e-6f, 0.5f * length(bounds.max - bounds.min)) * 1.01f;
    // Beyond a hit, the next one is looked for from here on: surfaces closer together than
    // this along a line count as one (shared edges, where two triangles report one crossing).
    step_ = 1e-5f * radius_;
  }
  float radius() const { return radius_; }

  ChunkResult run(uint64_t seed, uint64_t chunk, uint64_t lines) const {
    PCG32 rng(hash_values({seed, chunk}), 0x2d5b0a6bd1f3c9e7ULL);
    ChunkResult result;
    result.segments.reserve(lines + lines / 4);
    thread_local std::vector<Crossing> crossings;  // kept between chunks
    for (uint64_t k = 0; k < lines; ++k) {
      // One traversal finds every crossing: a closest-hit query restarted after each hit
      // walked Embree's tree from the root again for every segment.
      crossings_.crossings(random_chord(rng), &crossings);
      follow(crossings, &result.segments, &result);
    }
    return result;
  }

 private:
  // A uniformly distributed line meeting the sphere: a uniform direction and a uniform point
  // of the disk through the centre across it (the invariant measure of lines), started
  // outside the sphere.
  PacketRay random_chord(PCG32& rng) const {
    float u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    Vec3 d = sample_uniform_sphere({u0, u1});
    Vec3 s, t;
    coordinate_system(d, &s, &t);
    float r = radius_ * std::sqrt(u2), phi = 2 * kPi * u3;
    Point3 o = centre_ + s * (r * std::cos(phi)) + t * (r * std::sin(phi)) - d * radius_;
    return PacketRay{o, d, 0, 2 * radius_};
  }

  // The segments of a line from its crossings in order along it.
  void follow(const std::vector<Crossing>& crossings, std::vector<Segment>* segments,
              ChunkResult* result) const {
    LineWalk walk;
    for (const Crossing& c : crossings)
      if (c.t >= walk.next_t) arrive(walk, c, segments, result);
    // The half-line after the last hit leaves the scene.
    if (walk.hit_before && walk.leaving_cell >= 0) result->escapes.push_back(walk.leaving_cell);
  }

  void arrive(LineWalk& walk, const Crossing& c, std::vector<Segment>* segments,
              ChunkResult* result) const {
    int arrival_cell = cell_at(cells_, c.arrival, c.p);
    if (!walk.hit_before) {
      ++result->lines_hit;
      result->escapes.push_back(arrival_cell);  // the half-line before the first hit
    } else if (walk.leaving_cell >= 0) {
      float cx = walk.leaving_cosine, cy = c.cosine;
      if (cx < kMinCosine || cy < kMinCosine) ++result->grazing;
      cx = std::max(cx, kMinCosine);
      cy = std::max(cy, kMinCosine);
      double r = std::max(double(c.t) - walk.leaving_t, double(step_));
      // Eq. 2.23: F(x <-> y) = cos(theta_x) cos(theta_y) / (pi r^2), V = 1 along a segment.
      double kernel = double(cx) * cy / (kPi * r * r);
      int i = std::min(walk.leaving_cell, arrival_cell), j = std::max(walk.leaving_cell, arrival_cell);
      segments->push_back({i, j, std::log2(kernel)});
    }
    walk.hit_before = true;
    walk.leaving_cell = c.leaving >= 0 ? cell_at(cells_, c.leaving, c.p) : -1;
    walk.leaving_t = c.t;
    walk.leaving_cosine = c.cosine;
    walk.next_t = c.t + step_;
  }

  const PatchCrossings& crossings_;
  const ElementTree& cells_;
  Point3 centre_;
  float radius_ = 1, step_ = 0;
};

}  // namespace

GlobalLineCounts cast_global_lines(const PatchScene& scene, const ElementTree& cells,
                                   const GlobalLineOptions& options, ProgressReporter* progress) {
  return cast_global_lines(PatchCrossings(scene.patches()), scene.bounds(), cells, options,
                           progress);
}

GlobalLineCounts cast_global_lines(const PatchCrossings& crossings, const Bounds3& bounds,
                                   const ElementTree& cells, const GlobalLineOptions& options,
                                   ProgressReporter* progress) {
  LineCaster caster(crossings, cells, bounds);
  uint64_t chunks = (options.lines + kChunkLines - 1) / kChunkLines;
  std::vector<ChunkResult> results(chunks);
  tbb::parallel_for(uint64_t(0), chunks, [&](uint64_t c) {
    uint64_t lines = std::min(kChunkLines, options.lines - c * kChunkLines);
    results[c] = caster.run(options.seed, c, lines);
    if (progress) progress->update((long long)lines);
  });

  GlobalLineCounts counts;
  counts.lines = options.lines;
  counts.bounding_radius = caster.radius();
  counts.segment_ends.assign(cells.size(), 0);
  counts.escapes.assign(cells.size(), 0);
  std::vector<std::span<Segment>> chunk_segments;
  for (ChunkResult& r : results) {
    chunk_segments.push_back(r.segments);
    counts.lines_hit += r.lines_hit;
    counts.segments += r.segments.size();
    counts.grazing += r.grazing;
    for (int cell : r.escapes) ++counts.escapes[cell];
  }
  counts.pairs = segment_pairs(chunk_segments, cells.size());
  for (const CellPair& p : counts.pairs) {
    counts.segment_ends[p.i] += p.segments;
    counts.segment_ends[p.j] += p.segments;
  }
  return counts;
}

}  // namespace entropic
