// The patch sides a global line passes through (thesis §2.6.1), in order along it.
#pragma once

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
  explicit PatchCrossings(const std::vector<Patch>& patches);

  // Every polygon the ray crosses with t in [tnear, tfar], replacing `crossings`, ordered by t
  // and then arrival side; the backs of one-sided polygons are left out.
  void crossings(const PacketRay& ray, std::vector<Crossing>* crossings) const;

 private:
  // Per polygon: its normal, its front patch and that patch's twin, side by side (read at
  // every crossing, where the ~100-byte patches would cost a cache miss each).
  struct Sides {
    Normal3 normal;
    int front = -1, back = -1;
  };
  std::vector<Sides> sides_;
  std::unique_ptr<PolygonCrossings> polygons_;
};

}  // namespace entropic
