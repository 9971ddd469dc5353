// Uniformly distributed global lines through a patch scene (thesis §2.6.1): random chords of
// the scene's bounding sphere, each followed through every surface it crosses. Every piece of
// a line between two consecutive surface hits is a global segment, a sample of the
// point-to-point form factor between its ends: segments fall on a pair of areas (x, y) with
// density F(x <-> y) / A_T, so that the share of segments between cells i and j estimates
// a_i F_ij (eq. 2.88's joint) without any weights.
#pragma once

#include <cstdint>
#include <vector>

#include "radiosity/element.h"
#include "radiosity/patches.h"

namespace entropic {

class PatchCrossings;
class ProgressReporter;

struct GlobalLineOptions {
  uint64_t lines = 1'000'000;
  uint64_t seed = 0;
};

// The segments between cells i <= j (leaf elements of the cell tree), and the sum over them of
// log2 F(x <-> y), the point-to-point form factor (eq. 2.23) between the segment's ends.
struct CellPair {
  int i = 0, j = 0;
  uint64_t segments = 0;
  double sum_log2_kernel = 0;
};

struct GlobalLineCounts {
  uint64_t lines = 0;          // cast
  uint64_t lines_hit = 0;      // that met some surface
  uint64_t segments = 0;
  uint64_t grazing = 0;        // segments whose cosines were clamped (see kMinCosine)
  std::vector<CellPair> pairs;  // sorted by (i, j), each pair once
  // Per cell of the tree: segment ends on it, and line ends that leave the scene from it (the
  // half-lines before a line's first hit and after its last one).
  std::vector<uint64_t> segment_ends, escapes;
  double bounding_radius = 0;
};

// A segment leaving a surface at a grazing angle has cos -> 0 and log F -> -inf; cosines are
// kept above this (and such segments counted).
inline constexpr float kMinCosine = 1e-6f;

// Casts the lines in parallel, in fixed chunks with their own seeds reduced in chunk order, so
// the result is the same for any thread count. `cells` subdivides the scene's patches (its
// leaves are the cells; a tree of roots only: the patches themselves). Moves `progress` by one
// per line when given.
GlobalLineCounts cast_global_lines(const PatchScene& scene, const ElementTree& cells,
                                   const GlobalLineOptions& options,
                                   ProgressReporter* progress = nullptr);
// The same through the crossings of the scene's patches built beforehand, inside `bounds`
// (PatchScene::bounds): `entropic complexity` times the casting alone.
GlobalLineCounts cast_global_lines(const PatchCrossings& crossings, const Bounds3& bounds,
                                   const ElementTree& cells, const GlobalLineOptions& options,
                                   ProgressReporter* progress = nullptr);

}  // namespace entropic
