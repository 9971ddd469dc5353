#include "complexity/patch_crossings.h"

#include <algorithm>
#include <cmath>

namespace entropic {

PatchCrossings::PatchCrossings(const std::vector<Patch>& patches) {
  std::vector<PolygonCrossings::Polygon> polygons;
  for (int i = 0; i < int(patches.size()); ++i) {
    const Patch& p = patches[i];
    if (p.twin >= 0 && p.twin < i) continue;  // a back twin: its front stands for the polygon
    polygons.push_back({p.corners, p.corner_count});
    sides_.push_back({p.normal, i, p.twin});
  }
  polygons_ = std::make_unique<PolygonCrossings>(polygons);
}

void PatchCrossings::crossings(const PacketRay& ray, std::vector<Crossing>* crossings) const {
  thread_local std::vector<PolygonHit> found;  // kept between calls: one allocation a thread
  found.clear();
  polygons_->intersect_every(ray, &found);
  crossings->clear();
  for (const PolygonHit& h : found) {
    const Sides& sides = sides_[h.polygon];
    float cosine = dot(ray.d, sides.normal);
    Crossing c{h.t, ray.o + ray.d * h.t, sides.front, sides.back, std::abs(cosine)};
    if (cosine > 0) std::swap(c.arrival, c.leaving);
    if (c.arrival >= 0) crossings->push_back(c);  // not the back of a one-sided polygon
  }
  std::sort(crossings->begin(), crossings->end(), [](const Crossing& a, const Crossing& b) {
    return a.t != b.t ? a.t < b.t : a.arrival < b.arrival;
  });
}

}  // namespace entropic
