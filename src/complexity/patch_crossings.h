// The patch sides a global line passes through (thesis §2.6.1), in order along it.
#pragma once

#include <utility>
#include <vector>

#include "radiosity/patches.h"
#include "scene/polygon_crossings.h"

namespace entropic {

// A polygon a line crosses: the patch side facing where the line comes from (`arrival`), the
// side it leaves from (its twin, -1 for a one-sided polygon), and |cos| between the line and
// the polygon's normal.
struct Crossing {
  float t = 0;
  Point3 p;
  int arrival = -1, leaving = -1;
  float cosine = 0;
};

class PatchCrossings {
 public:
  // An Embree scene of the patches' polygons (each front patch with its twin, if any, once).
  // A front's twin must follow it, as PatchScene lays them out (std::invalid_argument).
  explicit PatchCrossings(const std::vector<Patch>& patches);

  // Every polygon the ray crosses with t in [tnear, tfar], replacing `crossings`, ordered by t
  // and then arrival side; the backs of one-sided polygons are left out.
  void crossings(const PacketRay& ray, std::vector<Crossing>* crossings) const;

 private:
  // Per polygon: its front patch f if it has a back (the patch f + 1), else ~f. Left empty
  // when every polygon has a back (scene complexity's all-two-sided patches): polygon k's
  // front is then patch 2k. The normal comes with Embree's hit: a table read at every
  // crossing (even of 4 bytes a polygon) was a cache miss at most of them.
  std::vector<int> front_;
  // The polygon's front patch and its back (-1 if none).
  std::pair<int, int> sides(int polygon) const {
    if (front_.empty()) return {2 * polygon, 2 * polygon + 1};
    int f = front_[size_t(polygon)];
    return f >= 0 ? std::pair{f, f + 1} : std::pair{~f, -1};
  }
  std::unique_ptr<PolygonCrossings> polygons_;
};

}  // namespace entropic
